// edenet::Localizer itself, on a simulated road with the shipped weights and config: when
// it searches the whole map and when only near its hypotheses, which resets keep the
// filter and which forget it, what reset() and globalLocalization() keep, and the
// vehicle's pose under the array's mounting.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "edenet_localization/localize/localizer.hpp"
#include "edenet_localization/localize/localizer_input.hpp"
#include "edenet_localization/offline/survey_bag.hpp"

namespace {

using edenet::FilterStatus;
using edenet::LocalizerOutput;

// One message of the query bag, in bag order.
struct Event {
  bool is_sweep = false;
  edenet::Sweep sweep;
  edenet::PlanarPose odom;
};

struct Output {
  LocalizerOutput out;
  edenet::ResetReason reset;  // of the sweep that produced it, or of an earlier one since the last output
};

class LocalizerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = "/tmp/edenet_localizer_" + std::to_string(getpid());
    ASSERT_EQ(std::system(("mkdir -p " + dir_).c_str()), 0);
    const std::string sim = std::string(EDENET_GPR_SIMULATE) + " --world-seed 3 --sensor grounded --quiet";
    ASSERT_EQ(std::system((sim + " --run-seed 1 --start 50 --length 150 --out " + dir_ + "/map.bag").c_str()), 0);
    ASSERT_EQ(std::system((sim + " --run-seed 9 --start 70 --length 100 --out " + dir_ + "/query.bag").c_str()), 0);
    ASSERT_EQ(std::system((std::string(EDENET_BUILD_MAP) + " --bag " + dir_ + "/map.bag --weights " + weights() +
                           " --config " + EDENET_SOURCE_DIR + "/config/localizer.yaml --utm-zone 19N --quiet --out " +
                           dir_ + "/map.h5 > /dev/null")
                              .c_str()),
              0);
    const edenet::offline::SurveyBag bag(dir_ + "/query.bag", edenet::offline::SurveyTopics{});
    edenet::offline::SurveyVisitor visit;
    visit.sweep = [](const edenet::Sweep& s) { events_.push_back({true, s, {}}); };
    visit.odometry = [](const edenet::PlanarPose& p) { events_.push_back({false, {}, p}); };
    bag.forEachMessage(visit);
  }
  static void TearDownTestSuite() { (void)std::system(("rm -rf " + dir_).c_str()); }
  static std::string weights() { return std::string(EDENET_SOURCE_DIR) + "/config/weights/edenet_grounded_v2.edenet"; }

  LocalizerTest() : model_(load()), localizer_(config(), model_.weights, model_.map), input_(&localizer_) {}

  static edenet::LocalizerConfig config() {
    edenet::LocalizerConfig c;  // the shipped config (its defaults are config/localizer.yaml)
    c.weights = weights();
    c.map = dir_ + "/map.h5";
    return c;
  }
  static edenet::LocalizerModel load() { return edenet::loadLocalizerModel(config()); }

  // Feeds events [begin, end), each sweep with `time_shift` s added to its stamp (and the
  // odometry's), collecting every estimate.
  void feed(size_t begin, size_t end, double time_shift = 0.0) {
    const edenet::LocalizerInput::Sink sink = [this](const edenet::LocalizerInput::Pushed& p) {
      if (p.result.reset != edenet::ResetReason::kNone) pending_reset_ = p.result.reset;
      if (!p.output) return;
      outputs_.push_back({*p.output, pending_reset_});
      pending_reset_ = edenet::ResetReason::kNone;
    };
    for (size_t i = begin; i < end && i < events_.size(); ++i) {
      Event e = events_[i];
      if (e.is_sweep) {
        e.sweep.stamp += time_shift;
        input_.addSweep(e.sweep, sink);
      } else {
        e.odom.stamp += time_shift;
        input_.addOdometry(e.odom, sink);
      }
    }
    input_.flush(sink);
  }
  // Index of the first event at or after `fraction` of the bag that is a sweep.
  static size_t sweepAt(double fraction) {
    size_t i = static_cast<size_t>(fraction * events_.size());
    while (i < events_.size() && !events_[i].is_sweep) ++i;
    return i;
  }
  // Odometry distance driven over events [begin, end) (m).
  static double driven(size_t begin, size_t end) {
    double d = 0.0;
    const edenet::PlanarPose* last = nullptr;
    for (size_t i = begin; i < end && i < events_.size(); ++i) {
      if (events_[i].is_sweep) continue;
      if (last) d += std::hypot(events_[i].odom.x - last->x, events_[i].odom.y - last->y);
      last = &events_[i].odom;
    }
    return d;
  }

  static std::string dir_;
  static std::vector<Event> events_;
  edenet::LocalizerModel model_;
  edenet::Localizer localizer_;
  edenet::LocalizerInput input_;
  std::vector<Output> outputs_;
  edenet::ResetReason pending_reset_ = edenet::ResetReason::kNone;
};
std::string LocalizerTest::dir_;
std::vector<Event> LocalizerTest::events_;

TEST_F(LocalizerTest, WhileTrackingEveryGlobalIntervalthUpdateSearchesTheWholeMap) {
  feed(0, events_.size());
  ASSERT_GT(outputs_.size(), 500u);
  EXPECT_TRUE(outputs_.front().out.global_search);  // nothing known yet: the whole map
  const int interval = config().search.global_interval;
  // In every stretch where the previous update was not LOST, whole-map searches are
  // exactly `interval` updates apart.
  std::vector<int> gaps;
  int last_global = -1;
  for (size_t i = 1; i < outputs_.size(); ++i) {
    if (outputs_[i - 1].out.estimate.status == FilterStatus::kLost) {
      last_global = -1;  // a lost filter searches globally every time; the count restarts
      continue;
    }
    if (!outputs_[i].out.global_search) continue;
    if (last_global >= 0) gaps.push_back(static_cast<int>(i) - last_global);
    last_global = static_cast<int>(i);
  }
  ASSERT_GE(gaps.size(), 10u);
  for (int g : gaps) EXPECT_EQ(g, interval);
  EXPECT_EQ(localizer_.globalSearches(),
            static_cast<uint64_t>(std::count_if(outputs_.begin(), outputs_.end(),
                                                [](const Output& o) { return o.out.global_search; })));
}

TEST_F(LocalizerTest, AGapInTheSweepsKeepsTheHypothesesALoopedBagForgetsThem) {
  const size_t mid = sweepAt(0.7);  // the default weights track there (at 0.6 they doubt for a moment)
  feed(0, mid);
  ASSERT_EQ(outputs_.back().out.estimate.status, FilterStatus::kTracking);
  const double place_e = outputs_.back().out.estimate.easting, place_n = outputs_.back().out.estimate.northing;

  // A second of sweeps lost (the odometry goes on): the window empties, the hypotheses stay.
  size_t resume = mid;
  while (resume < events_.size() && !(events_[resume].is_sweep && events_[resume].sweep.stamp > events_[mid].sweep.stamp + 1.0)) {
    if (!events_[resume].is_sweep) feed(resume, resume + 1);
    ++resume;
  }
  const size_t before = outputs_.size();
  feed(resume, events_.size());
  ASSERT_GT(outputs_.size(), before);
  EXPECT_EQ(outputs_[before].reset, edenet::ResetReason::kTimeGap);
  EXPECT_EQ(outputs_[before].out.estimate.status, FilterStatus::kTracking);
  // ... moved on by the odometry: the first estimate after the gap is ahead of the last one.
  EXPECT_GT(std::hypot(outputs_[before].out.estimate.easting - place_e, outputs_[before].out.estimate.northing - place_n),
            8.0);

  // The bag again from the start (stamps go back): the past says nothing any more.
  const size_t looped = outputs_.size();
  feed(0, events_.size());
  ASSERT_GT(outputs_.size(), looped);
  EXPECT_EQ(outputs_[looped].reset, edenet::ResetReason::kBackwardsStamp);
  EXPECT_NE(outputs_[looped].out.estimate.status, FilterStatus::kTracking);
  EXPECT_TRUE(outputs_[looped].out.global_search);
}

TEST_F(LocalizerTest, GlobalLocalizationKeepsTheWindowResetEmptiesIt) {
  const size_t mid = sweepAt(0.7);  // the default weights track there (at 0.6 they doubt for a moment)
  feed(0, mid);
  ASSERT_EQ(outputs_.back().out.estimate.status, FilterStatus::kTracking);

  localizer_.globalLocalization();
  size_t before = outputs_.size();
  size_t next = mid;
  while (outputs_.size() == before && next < events_.size()) feed(next, next + 1), ++next;
  ASSERT_GT(outputs_.size(), before);
  EXPECT_LE(next - mid, 10u);  // the window was kept: the next new column gives an estimate
  EXPECT_TRUE(outputs_[before].out.global_search);
  EXPECT_NE(outputs_[before].out.estimate.status, FilterStatus::kTracking);

  localizer_.reset();
  before = outputs_.size();
  const size_t from = next;
  while (outputs_.size() == before && next < events_.size()) feed(next, next + 1), ++next;
  ASSERT_GT(outputs_.size(), before);
  // Emptied: a whole window of travel (length x spacing) before the next estimate.
  const edenet::WindowConfig w = config().window;
  EXPECT_NEAR(driven(from, next), (w.length - 1) * w.spacing_m, 0.3);
}

TEST_F(LocalizerTest, TheOutputIsTheVehiclesPoseUnderTheMounting) {
  feed(0, events_.size());
  const std::vector<Output> centred = outputs_;
  edenet::Localizer mounted(config(), model_.weights, model_.map);
  const edenet::Mounting mount{1.0, 0.2, 0.0};
  mounted.setMounting(mount);
  edenet::LocalizerInput input(&mounted);
  std::vector<LocalizerOutput> shifted;
  const edenet::LocalizerInput::Sink sink = [&](const edenet::LocalizerInput::Pushed& p) {
    if (p.output) shifted.push_back(*p.output);
  };
  for (const Event& e : events_) {
    if (e.is_sweep) input.addSweep(e.sweep, sink);
    else input.addOdometry(e.odom, sink);
  }
  input.flush(sink);
  ASSERT_EQ(shifted.size(), centred.size());
  size_t compared = 0;
  for (size_t i = 0; i < shifted.size(); ++i) {
    const edenet::FilterEstimate& a = centred[i].out.estimate;
    const edenet::FilterEstimate& b = shifted[i].estimate;
    ASSERT_EQ(a.status, b.status);  // the filter sees the array's places either way
    if (!a.heading_valid) continue;
    // The array is 1 m ahead and 0.2 m left: the vehicle is that far behind and right.
    const double c = std::cos(a.heading), s = std::sin(a.heading);
    EXPECT_NEAR(b.easting, a.easting - (c * mount.x - s * mount.y), 1e-9);
    EXPECT_NEAR(b.northing, a.northing - (s * mount.x + c * mount.y), 1e-9);
    EXPECT_NEAR(b.heading, a.heading, 1e-12);
    ++compared;
  }
  EXPECT_GT(compared, shifted.size() / 2);
}

}  // namespace

// The first `count` outputs of `localizer` fed `events` from the start (fewer if the bag ends).
std::vector<LocalizerOutput> firstOutputs(edenet::Localizer* localizer, const std::vector<Event>& events,
                                          size_t count) {
  edenet::LocalizerInput input(localizer);
  std::vector<LocalizerOutput> outputs;
  const edenet::LocalizerInput::Sink sink = [&](const edenet::LocalizerInput::Pushed& p) {
    if (p.output) outputs.push_back(*p.output);
  };
  for (size_t i = 0; i < events.size() && outputs.size() < count; ++i) {
    if (events[i].is_sweep) {
      input.addSweep(events[i].sweep, sink);
    } else {
      input.addOdometry(events[i].odom, sink);
    }
  }
  if (outputs.size() > count) outputs.resize(count);
  return outputs;
}

// The first output of a localizer with the given depth shifts (search_depth_shifts_ns).
LocalizerOutput firstOutputWithShifts(const std::vector<double>& shifts, const std::vector<Event>& events,
                                      const edenet::LocalizerModel& model, edenet::LocalizerConfig config) {
  config.search.depth_shifts_ns = shifts;
  edenet::Localizer localizer(config, model.weights, model.map);
  const std::vector<LocalizerOutput> outputs = firstOutputs(&localizer, events, 1);
  return outputs.empty() ? LocalizerOutput{} : outputs.front();
}

TEST_F(LocalizerTest, EveryDepthShiftSearchesAndEachEntryKeepsItsClosestDistance) {
  // The merged top-k of two shifts is the top-k of the union of each shift's own top-k,
  // every entry at its closer distance; it holds no entry twice, never ranks farther than
  // the unshifted window's own list, and does not depend on the order of the shifts.
  const LocalizerOutput plain = firstOutputWithShifts({0.0}, events_, model_, config());
  const LocalizerOutput later = firstOutputWithShifts({0.5}, events_, model_, config());
  const LocalizerOutput both = firstOutputWithShifts({0.0, 0.5}, events_, model_, config());
  const LocalizerOutput swapped = firstOutputWithShifts({0.5, 0.0}, events_, model_, config());
  const size_t k = static_cast<size_t>(config().search.k);
  for (const LocalizerOutput* o : {&plain, &later, &both, &swapped}) ASSERT_EQ(o->candidates.size(), k);
  std::map<uint32_t, float> closest;
  for (const LocalizerOutput* o : {&plain, &later}) {
    for (const edenet::LocalizerCandidate& c : o->candidates) {
      auto it = closest.find(c.entry);
      closest[c.entry] = it == closest.end() ? c.distance : std::min(it->second, c.distance);
    }
  }
  std::vector<std::pair<float, uint32_t>> want;
  for (const auto& [entry, distance] : closest) want.push_back({distance, entry});
  std::sort(want.begin(), want.end());
  for (size_t r = 0; r < k; ++r) {
    EXPECT_EQ(both.candidates[r].entry, want[r].second) << "rank " << r;
    EXPECT_EQ(both.candidates[r].distance, want[r].first) << "rank " << r;
    EXPECT_LE(both.candidates[r].distance, plain.candidates[r].distance) << "rank " << r;
    EXPECT_EQ(swapped.candidates[r].entry, both.candidates[r].entry) << "rank " << r;
    EXPECT_EQ(swapped.candidates[r].distance, both.candidates[r].distance) << "rank " << r;
  }
  // The shifted window is its own search, not the unshifted one again.
  bool differs = false;
  for (size_t r = 0; r < k; ++r) differs = differs || later.candidates[r].distance != plain.candidates[r].distance;
  EXPECT_TRUE(differs);
}

TEST_F(LocalizerTest, AFusedMapHoldsEachEntrysEdenetPartAndNeedsTheFusedDescriptor) {
  // build_map with descriptor_dec_weight: each entry is the plain map's descriptor scaled
  // by sqrt(1 - w) followed by unit DEC curves scaled by sqrt(w); a localizer configured
  // without the fusion refuses the map by name, one configured with it localizes on it.
  const double w = 0.36;
  ASSERT_EQ(std::system((std::string(EDENET_BUILD_MAP) + " --bag " + dir_ + "/map.bag --weights " + weights() +
                         " --config " + EDENET_SOURCE_DIR + "/config/localizer.yaml --set descriptor_dec_weight=0.36" +
                         " --utm-zone 19N --quiet --out " + dir_ + "/fused.h5 > /dev/null")
                            .c_str()),
            0);
  edenet::LocalizerConfig fused = config();
  fused.map = dir_ + "/fused.h5";
  try {
    edenet::loadLocalizerModel(fused);
    FAIL() << "a fused map loaded without descriptor_dec_weight";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("descriptor: the map has 'edenet*dec(weight=0.36,bands=8,segments=25)', "
                                         "the localizer 'edenet'"),
              std::string::npos)
        << e.what();
  }
  fused.descriptor.dec_weight = w;
  const edenet::LocalizerModel model = edenet::loadLocalizerModel(fused);
  const int d = model_.map.dim, dec = model.map.dim - d;
  ASSERT_EQ(dec, 8 * 25);
  ASSERT_EQ(model.map.size(), model_.map.size());
  double worst = 0.0;
  for (size_t i = 0; i < model.map.size(); ++i) {
    const float* f = model.map.descriptor(i);
    const float* e = model_.map.descriptor(i);
    double dec_norm = 0.0;
    for (int k = 0; k < d; ++k) worst = std::max(worst, std::fabs(f[k] - std::sqrt(1.0 - w) * e[k]));
    for (int k = d; k < d + dec; ++k) dec_norm += f[k] * f[k];
    ASSERT_NEAR(dec_norm, w, 1e-4) << "entry " << i;
  }
  EXPECT_LT(worst, 1e-6);
  edenet::Localizer localizer(fused, model.weights, model.map);
  const std::vector<LocalizerOutput> outputs = firstOutputs(&localizer, events_, 1000);
  ASSERT_GT(outputs.size(), 10u);
  for (const LocalizerOutput& o : outputs) {
    ASSERT_FALSE(o.candidates.empty());
    for (const edenet::LocalizerCandidate& c : o.candidates) ASSERT_TRUE(c.distance >= 0.0f && c.distance <= 2.0f);
  }
  // The same drive over the same ground: both descriptors end at the same place.
  edenet::Localizer plain(config(), model_.weights, model_.map);
  const std::vector<LocalizerOutput> reference = firstOutputs(&plain, events_, 1000);
  ASSERT_EQ(reference.size(), outputs.size());
  const edenet::FilterEstimate& a = outputs.back().estimate;
  const edenet::FilterEstimate& b = reference.back().estimate;
  EXPECT_LT(std::hypot(a.easting - b.easting, a.northing - b.northing), 3.0);
}

TEST_F(LocalizerTest, ThePublishedConfidenceIsTheModelOverTheFiltersAndTheStatusFollowsIt) {
  // Every output: the filter's calibrated confidence (its knots over the raw mass) is the
  // model's base, the published confidence is the model over the recorded features, and the
  // status is the thresholds' on it, TRACKING only once the place has held verify_length_m.
  const edenet::FilterConfig& f = config().filter;
  ASSERT_FALSE(f.confidence_model.empty()) << "the shipped config has a confidence model";
  feed(0, events_.size());
  ASSERT_GT(outputs_.size(), 100u);
  int tracking = 0, lost = 0;
  double first_match = NAN;
  for (const Output& o : outputs_) {
    const edenet::FilterEstimate& e = o.out.estimate;
    const edenet::ConfidenceFeatures& x = o.out.confidence_features;
    EXPECT_DOUBLE_EQ(x.base_confidence, edenet::calibrate(f.calibration, e.raw_confidence));
    EXPECT_DOUBLE_EQ(e.confidence, edenet::applyConfidenceModel(f.confidence_model, x));
    edenet::FilterStatus want = edenet::statusOfConfidence(f, e.confidence);
    if (want == FilterStatus::kTracking && x.held_m < f.verify_length_m) want = FilterStatus::kRelocalizing;
    EXPECT_EQ(e.status, want);
    if (std::isnan(first_match)) first_match = x.match_mean;
    tracking += e.status == FilterStatus::kTracking;
    lost += e.status == FilterStatus::kLost;
  }
  // The first output comes before any travel: its match history is still the prior, a
  // match no better than the off-map hypothesis (its own match is better).
  EXPECT_FLOAT_EQ(first_match, f.null_distance);
  EXPECT_LT(outputs_.front().out.descriptor_distance, f.null_distance);
  // Without the prior the first output's history is its own match.
  edenet::LocalizerConfig no_prior = config();
  no_prior.filter.match_prior_m = 0.0;
  edenet::Localizer plain(no_prior, model_.weights, model_.map);
  const std::vector<LocalizerOutput> first = firstOutputs(&plain, events_, 1);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_FLOAT_EQ(first[0].confidence_features.match_mean, first[0].descriptor_distance);
  // The match gap starts at the first update's own: the best retrieval farther than
  // null_alternative_radius_m from the estimate, less the estimate's distance.
  const LocalizerOutput& o = outputs_.front().out;
  double alternative = o.candidates.back().distance;
  for (const edenet::LocalizerCandidate& c : o.candidates) {
    if (std::hypot(model_.map.easting[c.entry] - o.estimate.easting, model_.map.northing[c.entry] - o.estimate.northing) >
        f.null_alternative_radius_m) {
      alternative = c.distance;
      break;
    }
  }
  EXPECT_FLOAT_EQ(o.confidence_features.match_gap, alternative - o.descriptor_distance);
  EXPECT_GT(tracking, 0);
  // A model that says "never": no output is TRACKING, every one LOST, the base unchanged.
  edenet::LocalizerConfig never = config();
  never.filter.confidence_model = {-30.0, 0.0, 0.0, 0.0};
  edenet::Localizer doubting(never, model_.weights, model_.map);
  const std::vector<LocalizerOutput> outs = firstOutputs(&doubting, events_, 200);
  ASSERT_EQ(outs.size(), 200u);
  for (const LocalizerOutput& o : outs) {
    EXPECT_EQ(o.estimate.status, FilterStatus::kLost);
    EXPECT_LT(o.estimate.confidence, 1e-12);
  }
  EXPECT_DOUBLE_EQ(outs.front().confidence_features.base_confidence, outputs_.front().out.confidence_features.base_confidence);
}

TEST_F(LocalizerTest, WithAGapSampleTheGapsAlternativeIsTheBestSampledEntryAwayFromTheEstimate) {
  // filter_gap_sample_entries N: the first output's match gap is the best of the sampled
  // entries (every size/N-th; all of them when N >= size) more than
  // null_alternative_radius_m from the estimate, over every depth shift, less the
  // estimate's own distance: brute force over the map's descriptors.
  const double radius = config().filter.null_alternative_radius_m;
  const size_t size = model_.map.size();
  ASSERT_GT(size, 100u);
  for (const int sample : {1000000, 7}) {
    edenet::LocalizerConfig c = config();
    c.filter.gap_sample_entries = sample;
    edenet::Localizer localizer(c, model_.weights, model_.map);
    const std::vector<LocalizerOutput> outs = firstOutputs(&localizer, events_, 1);
    ASSERT_EQ(outs.size(), 1u);
    const LocalizerOutput& o = outs.front();
    const size_t n = std::min(size, static_cast<size_t>(sample));
    double best = INFINITY;
    int far = 0;
    for (size_t k = 0; k < n; ++k) {
      const size_t i = k * size / n;
      if (std::hypot(model_.map.easting[i] - o.estimate.easting, model_.map.northing[i] - o.estimate.northing) <= radius)
        continue;
      ++far;
      for (size_t s = 0; s < c.search.depth_shifts_ns.size(); ++s) {
        double d2 = 0.0;
        for (int j = 0; j < model_.map.dim; ++j) {
          const double d = localizer.descriptor(s)[j] - model_.map.descriptor(i)[j];
          d2 += d * d;
        }
        best = std::min(best, d2);
      }
    }
    ASSERT_GT(far, 0) << "sample " << sample;
    EXPECT_NEAR(o.confidence_features.match_gap, std::sqrt(best) - o.descriptor_distance, 1e-5) << "sample " << sample;
  }
}

TEST_F(LocalizerTest, ATightInitialPoseCountsAsAHeldPlaceALooseOneDoesNot) {
  // Seeded where the unseeded localizer's first estimate is: with sigma 1 m (within the
  // 3 m cluster radius) the first output's place is the seed's and has held over the cap;
  // with sigma 5 m it starts from nothing, as without a seed.
  feed(0, events_.size());
  ASSERT_FALSE(outputs_.empty());
  const edenet::FilterEstimate first = outputs_.front().out.estimate;
  EXPECT_EQ(outputs_.front().out.confidence_features.held_m, 0.0);
  for (const double sigma : {1.0, 5.0}) {
    edenet::Localizer seeded(config(), model_.weights, model_.map);
    ASSERT_EQ(seeded.setInitialPose(first.easting, first.northing, NAN, sigma, NAN), "");
    const std::vector<LocalizerOutput> outs = firstOutputs(&seeded, events_, 1);
    ASSERT_EQ(outs.size(), 1u);
    const LocalizerOutput& o = outs.front();
    if (sigma == 1.0) {
      EXPECT_LT(std::hypot(o.estimate.easting - first.easting, o.estimate.northing - first.northing), 3.0);
      EXPECT_GE(o.confidence_features.held_m, edenet::kHeldCapM);
    } else {
      EXPECT_EQ(o.confidence_features.held_m, 0.0);
    }
  }
}
