// The filter on a synthetic map whose descriptors vary smoothly along a 1 km road:
// convergence, robustness to one wrong window, recovery after a kidnap.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "edenet_localization/localize/disc_mass.hpp"
#include "edenet_localization/localize/place_filter.hpp"

using namespace edenet;

namespace {

constexpr int kDim = 32;
constexpr double kSpacing = 0.5;   // m between map entries
constexpr double kLength = 1000.0; // m of road

// A smooth random unit descriptor field along the road: each dimension a sum of
// sinusoids with wavelengths of 3-20 m, so windows ~1 m apart look alike and windows
// tens of metres apart do not.
class Field {
 public:
  explicit Field(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> wave(2 * M_PI / 20.0, 2 * M_PI / 3.0), phase(0, 2 * M_PI);
    for (int j = 0; j < kDim; ++j)
      for (int k = 0; k < 4; ++k) terms_.push_back({wave(rng), phase(rng)});
  }
  std::vector<float> at(double s, double noise = 0.0, std::mt19937* rng = nullptr) const {
    std::vector<float> d(kDim);
    std::normal_distribution<double> g(0.0, noise > 0 ? noise : 1.0);
    double norm = 0.0;
    for (int j = 0; j < kDim; ++j) {
      double v = 0.0;
      for (int k = 0; k < 4; ++k) v += std::cos(terms_[j * 4 + k].first * s + terms_[j * 4 + k].second);
      if (noise > 0) v += g(*rng);
      d[j] = static_cast<float>(v);
      norm += v * v;
    }
    for (float& v : d) v = static_cast<float>(v / std::sqrt(norm));
    return d;
  }

 private:
  std::vector<std::pair<double, double>> terms_;
};

struct Scene {
  Field field{5};
  DescriptorMap map;
  std::unique_ptr<MapTrack> track;
  std::unique_ptr<DescriptorIndex> index;
  Scene() {
    map.dim = kDim;
    map.meta.utm_zone = 19;
    map.meta.runs = {"mapping"};
    // The road runs east then bends north-east: arc length != easting.
    for (double s = 0; s <= kLength; s += kSpacing) {
      const double e = s < 500 ? s : 500 + (s - 500) * std::cos(M_PI / 4);
      const double n = s < 500 ? 0 : (s - 500) * std::sin(M_PI / 4);
      map.add(field.at(s).data(), 300000.0 + e, 4700000.0 + n, s < 500 ? 0.0f : static_cast<float>(M_PI / 4), 0, s);
    }
    track = std::make_unique<MapTrack>(map);
    IndexConfig linear;
    linear.type = "linear";
    index = std::make_unique<DescriptorIndex>(map.descriptorData(), map.size(), kDim, linear);
  }
  void truthAt(double s, double* e, double* n) const { track->positionAt(0, s, e, n); }
};

// One filter step: drive `step` metres (odometry says `odom`), observe the ground at `s`.
FilterEstimate step(const Scene& scene, PlaceFilter& filter, double odom, double observe_s, std::mt19937& rng,
                    double noise = 0.35) {
  filter.predict(odom);
  const std::vector<float> q = scene.field.at(observe_s, noise, &rng);
  std::vector<Neighbor> nn;
  scene.index->knn(q.data(), 10, &nn);
  filter.update(q.data(), nn);
  return filter.estimate();
}

double errorTo(const Scene& scene, const FilterEstimate& e, double s) {
  double x, y;
  scene.truthAt(s, &x, &y);
  return std::hypot(e.easting - x, e.northing - y);
}

}  // namespace

TEST(MapTrack, OrdersRunsByTimeAndMeasuresArcLength) {
  DescriptorMap m;
  m.dim = 1;
  m.meta.runs = {"a", "b"};
  const float d = 0;
  // Run 1 added out of time order; run 0 is a 3-4-5 triangle leg.
  m.add(&d, 3, 4, 0, 0, 1.0);
  m.add(&d, 10, 0, 0, 1, 7.0);
  m.add(&d, 0, 0, 0, 0, 0.0);
  m.add(&d, 0, 0, 0, 1, 5.0);
  m.add(&d, 5, 0, 0, 1, 6.0);
  MapTrack t(m);
  EXPECT_EQ(t.runs(), 2);
  EXPECT_DOUBLE_EQ(t.length(0), 5.0);
  EXPECT_DOUBLE_EQ(t.length(1), 10.0);
  EXPECT_EQ(t.entryAt(1, 2.0), 3u);   // nearest to s = 2 is the entry at s = 0
  EXPECT_EQ(t.entryAt(1, 3.0), 4u);   // ... and to s = 3 the one at s = 5
  EXPECT_EQ(t.entryAt(1, 99.0), 1u);  // clamped to the end
  double e, n;
  t.positionAt(0, 2.5, &e, &n);
  EXPECT_DOUBLE_EQ(e, 1.5);
  EXPECT_DOUBLE_EQ(n, 2.0);
  EXPECT_EQ(t.runOf(4), 1);
  EXPECT_DOUBLE_EQ(t.arcOf(1), 10.0);
}

TEST(PlaceFilter, ConvergesAndTracksWithOdometryScaleError) {
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  EXPECT_EQ(filter.estimate().status, FilterStatus::kInitializing);
  std::mt19937 rng(1);
  double s = 100.0;
  FilterEstimate e;
  for (int i = 0; i < 80; ++i) {
    s += 1.0;
    e = step(scene, filter, 1.03, s, rng);  // odometry over-reads by 3 %
    if (i >= 10) {
      EXPECT_LT(errorTo(scene, e, s), 1.5) << "update " << i;
      EXPECT_EQ(e.status, FilterStatus::kTracking) << "update " << i << " confidence " << e.confidence;
    }
  }
  EXPECT_GT(e.confidence, 0.5);
  EXPECT_LT(e.stddev_m, 2.0);
  EXPECT_TRUE(e.heading_valid);
  EXPECT_NEAR(e.heading, 0.0, 1e-6);  // still on the eastward leg at s = 180
}

TEST(PlaceFilter, OneWrongWindowDoesNotMoveThePose) {
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  std::mt19937 rng(2);
  double s = 300.0;
  for (int i = 0; i < 20; ++i) step(scene, filter, 1.0, s += 1.0, rng);
  // A window that looks exactly like a place 400 m away (a full observation's weight):
  // the pose stays put. The contradiction costs confidence — the off-map hypothesis
  // explains it better than any place, by ~40x — and consistent windows restore it: each
  // true match here (distance ~0.24 against null_distance 0.32) wins back ~1.5x, so about
  // ten observations.
  const FilterEstimate after = step(scene, filter, 1.0, s + 400.0, rng, 0.0);
  s += 1.0;
  EXPECT_LT(errorTo(scene, after, s), 1.5);
  int tracking_again = -1;
  for (int i = 0; i < 15; ++i) {
    const FilterEstimate next = step(scene, filter, 1.0, s += 1.0, rng);
    EXPECT_LT(errorTo(scene, next, s), 1.5) << "window " << i;
    if (tracking_again < 0 && next.status == FilterStatus::kTracking) tracking_again = i;
  }
  EXPECT_GE(tracking_again, 0) << "never tracking again";
  EXPECT_LE(tracking_again, 12);
}

TEST(PlaceFilter, GroundTheMapNeverSawIsReportedLost) {
  // Queries from another field (another road): every match is poor, so the off-map
  // hypothesis wins instead of the least-bad place.
  Scene scene;
  const Field elsewhere(99);
  // 30 windows of that other road, 1 m apart, the same for each filter.
  const auto drive_elsewhere = [&](PlaceFilter* f) {
    std::mt19937 rng(5);
    for (int i = 0; i < 30; ++i) {
      f->predict(1.0);
      const std::vector<float> q = elsewhere.at(10.0 * i, 0.35, &rng);
      std::vector<Neighbor> nn;
      scene.index->knn(q.data(), 10, &nn);
      f->update(q.data(), nn);
    }
  };
  PlaceFilter filter(*scene.track, FilterConfig());
  drive_elsewhere(&filter);
  const FilterEstimate e = filter.estimate();
  EXPECT_EQ(e.status, FilterStatus::kLost) << "confidence " << e.confidence;
  EXPECT_GT(e.off_map, 0.5);
  // Without the off-map hypothesis the same evidence never grows off-map mass: the filter
  // can only name some place.
  FilterConfig none;
  none.null_distance = 0.0;
  PlaceFilter plain(*scene.track, none);
  drive_elsewhere(&plain);
  EXPECT_EQ(plain.offMapProbability(), 0.0);
  EXPECT_EQ(plain.estimate().off_map, 0.0);
  EXPECT_TRUE(plain.initialized());
}

TEST(PlaceFilter, OffTheMapIsSeenAgainstTheGroundElsewhereWithoutAHandSetDistance) {
  // The fixed off-map distance (0.32) fits one noise level: a noisier sensor's true
  // matches are farther than that, and the filter calls the mapped road off the map. With
  // the off-map distance taken from the best retrieval away from the leading place, a
  // place must match better than the ground elsewhere does, at any noise: the mapped road
  // is tracked, and a road the map never drove whose every window looks like some mapped
  // place, a different one each metre (the unmapped lane's look-alikes), is off the map.
  Scene scene;
  FilterConfig fixed;  // the scales this scene's noise levels were chosen for (grounded_v1's)
  fixed.likelihood_sigma = 0.25;
  fixed.outlier_distance = 0.75;
  fixed.null_distance = 0.32;
  fixed.null_alternative_weight = 0.0;
  FilterConfig alternative = fixed;
  alternative.null_alternative_weight = 1.0;
  std::mt19937 places(11);
  std::uniform_real_distribution<double> anywhere(0.0, kLength);
  std::vector<double> jumble;
  for (int i = 0; i < 40; ++i) jumble.push_back(anywhere(places));
  const auto drive = [&](const FilterConfig& c, bool on_map, double noise) {
    PlaceFilter f(*scene.track, c);
    std::mt19937 rng(5);
    FilterEstimate e;
    for (int i = 0; i < 40; ++i) {
      f.predict(1.0);
      const std::vector<float> q = scene.field.at(on_map ? 300.0 + i : jumble[i], noise, &rng);
      std::vector<Neighbor> nn;
      scene.index->knn(q.data(), 10, &nn);
      f.update(q.data(), nn);
      e = f.estimate();
    }
    return e;
  };
  for (double noise : {0.35, 0.5, 0.7}) {
    const FilterEstimate on = drive(alternative, true, noise), off = drive(alternative, false, noise);
    EXPECT_EQ(on.status, FilterStatus::kTracking) << "noise " << noise << " confidence " << on.confidence;
    EXPECT_LT(errorTo(scene, on, 339.0), 1.5) << "noise " << noise;
    EXPECT_LT(on.off_map, 0.1) << "noise " << noise;
    EXPECT_EQ(off.status, FilterStatus::kLost) << "noise " << noise << " confidence " << off.confidence;
    EXPECT_GT(off.off_map, 0.9) << "noise " << noise;
  }
  // The fixed distance: right at the noise it was set for, the mapped road lost at 0.5.
  EXPECT_EQ(drive(fixed, true, 0.35).status, FilterStatus::kTracking);
  EXPECT_EQ(drive(fixed, false, 0.35).status, FilterStatus::kLost);
  const FilterEstimate noisy = drive(fixed, true, 0.5);
  EXPECT_EQ(noisy.status, FilterStatus::kLost);
  EXPECT_GT(noisy.off_map, 0.5);
}

TEST(PlaceFilter, TheConfidenceGivenTheMapLeavesTheOffMapShareOut) {
  // A sensor noisier than the off-map distance was set for (the real grids' situation): on
  // the mapped road the off-map hypothesis takes most of the posterior although the
  // particles sit on the right place. Given the map, the raw confidence is their mass near
  // the estimate as a share of the particles' mass; the filter itself is the same.
  Scene scene;
  FilterConfig plain;
  plain.likelihood_sigma = 0.25;
  plain.outlier_distance = 0.75;
  plain.null_distance = 0.32;
  plain.null_alternative_weight = 0.0;
  plain.calibration.clear();  // the raw confidence published as it is
  FilterConfig given = plain;
  given.confidence_given_on_map = true;
  const auto drive = [&](const FilterConfig& c) {
    PlaceFilter f(*scene.track, c);
    std::mt19937 rng(5);
    FilterEstimate e;
    for (int i = 0; i < 40; ++i) e = step(scene, f, 1.0, 300.0 + i, rng, 0.5);
    return e;
  };
  const FilterEstimate a = drive(plain), b = drive(given);
  EXPECT_LT(errorTo(scene, a, 339.0), 1.5);
  EXPECT_EQ(a.easting, b.easting);  // the same particles, the same estimate
  EXPECT_EQ(a.off_map, b.off_map);
  ASSERT_GT(a.off_map, 0.5);
  EXPECT_EQ(a.status, FilterStatus::kLost) << "confidence " << a.confidence;
  EXPECT_NEAR(b.raw_confidence, std::min(1.0, a.raw_confidence / (1.0 - a.off_map)), 1e-9);
  EXPECT_GT(b.raw_confidence, 0.6);
  EXPECT_EQ(b.status, FilterStatus::kTracking) << "confidence " << b.confidence;
}

TEST(PlaceFilter, EvidenceTemperingSlowsConvergence) {
  // The same single window weighed as a full observation and as 1/20 of one: tempered,
  // the posterior stays broader (lower confidence) after one update.
  Scene scene;
  std::mt19937 rng(6);
  const std::vector<float> q = scene.field.at(123.0, 0.2, &rng);
  std::vector<Neighbor> nn;
  scene.index->knn(q.data(), 10, &nn);
  PlaceFilter full(*scene.track, FilterConfig()), tempered(*scene.track, FilterConfig());
  full.update(q.data(), nn, 1.0);
  tempered.update(q.data(), nn, 0.05);
  EXPECT_GT(full.estimate().raw_confidence, tempered.estimate().raw_confidence);
}

TEST(ConfidenceCalibration, ParsesKnotsAndInterpolates) {
  const auto knots = parseCalibration("0.5:0.4 0.9:0.8");
  ASSERT_EQ(knots.size(), 2u);
  EXPECT_DOUBLE_EQ(calibrate(knots, 0.25), 0.2);   // from (0, 0) to the first knot
  EXPECT_DOUBLE_EQ(calibrate(knots, 0.7), 0.6);
  EXPECT_DOUBLE_EQ(calibrate(knots, 0.95), 0.8);   // flat after the last knot
  EXPECT_DOUBLE_EQ(calibrate({}, 0.37), 0.37);     // no knots: raw
  EXPECT_TRUE(parseCalibration("").empty());
  EXPECT_THROW(parseCalibration("0.5-0.4"), std::invalid_argument);
  EXPECT_THROW(parseCalibration("0.5:0.4 0.4:0.6"), std::invalid_argument);  // raw must increase
  EXPECT_THROW(parseCalibration("0.5:0.6 0.7:0.5"), std::invalid_argument);  // calibrated must not fall
  EXPECT_THROW(parseCalibration("1.5:0.5"), std::invalid_argument);
}

TEST(PlaceFilter, RecoversAfterAKidnap) {
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  std::mt19937 rng(3);
  double s = 200.0;
  for (int i = 0; i < 20; ++i) step(scene, filter, 1.0, s += 1.0, rng);
  ASSERT_EQ(filter.estimate().status, FilterStatus::kTracking);
  // The vehicle is carried 450 m along the road (onto the bent leg) without odometry.
  s += 450.0;
  bool noticed = false;
  int recovered_after = -1;
  for (int i = 0; i < 30; ++i) {
    const FilterEstimate e = step(scene, filter, 1.0, s += 1.0, rng);
    if (e.status != FilterStatus::kTracking || errorTo(scene, e, s) > 5.0) noticed = true;
    if (recovered_after < 0 && e.status == FilterStatus::kTracking && errorTo(scene, e, s) < 1.5) {
      recovered_after = i;
    }
  }
  EXPECT_TRUE(noticed);
  ASSERT_GE(recovered_after, 0) << "never re-localized";
  EXPECT_LE(recovered_after, 10) << "re-localized only after " << recovered_after << " m";
}

TEST(PlaceFilter, EntriesNearCoverTheHypotheses) {
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  std::mt19937 rng(4);
  double s = 50.0;
  for (int i = 0; i < 15; ++i) step(scene, filter, 1.0, s += 1.0, rng);
  std::vector<uint32_t> near;
  filter.entriesNear(5.0, &near);
  const uint32_t truth = scene.track->entryAt(0, s);
  EXPECT_TRUE(std::binary_search(near.begin(), near.end(), truth));
  // Neighbourhoods of the tracked place and of the few re-seeded retrievals, not the
  // whole 2001-entry map.
  EXPECT_LT(near.size(), 300u);
}

TEST(FilterConfig, ValidateNamesTheParameter) {
  {
    FilterConfig c;
    c.null_alternative_weight = 1.5;
    EXPECT_NE(c.validate().find("filter_null_alternative_weight = 1.5"), std::string::npos) << c.validate();
    c.null_alternative_weight = 0.5;
    c.null_alternative_radius_m = 0.0;
    EXPECT_NE(c.validate().find("filter_null_alternative_radius_m = 0"), std::string::npos) << c.validate();
  }
  FilterConfig c;
  EXPECT_EQ(c.validate(), "");
  c.particles = 3;
  EXPECT_NE(c.validate().find("filter_particles = 3"), std::string::npos);
  c = FilterConfig();
  c.lost_confidence = 0.9;
  EXPECT_NE(c.validate().find("filter_lost_confidence"), std::string::npos);
  c = FilterConfig();
  c.match_prior_m = -1.0;
  EXPECT_NE(c.validate().find("filter_match_prior_m = -1"), std::string::npos) << c.validate();
  c = FilterConfig();
  c.hold_baseline_m = NAN;
  EXPECT_NE(c.validate().find("filter_hold_baseline_m = nan"), std::string::npos) << c.validate();
  c = FilterConfig();
  c.gap_sample_entries = -1;
  EXPECT_NE(c.validate().find("filter_gap_sample_entries = -1"), std::string::npos) << c.validate();
}

TEST(PlaceFilter, GpsPriorPicksTheRightOneOfTwoIdenticalRoads) {
  // Two runs with the same ground (identical descriptors) on roads 200 m apart: the GPR
  // alone cannot tell them apart; a fix 6 m off road B (sigma 10 m) can.
  const Field field(11);
  DescriptorMap map;
  map.dim = kDim;
  map.meta.utm_zone = 19;
  map.meta.runs = {"road A", "road B"};
  for (uint16_t run = 0; run < 2; ++run) {
    for (double s = 0; s <= 300.0; s += kSpacing) {
      map.add(field.at(s).data(), 300000.0 + s, 4700000.0 + 200.0 * run, 0.0f, run, run * 1000.0 + s);
    }
  }
  MapTrack track(map);
  IndexConfig linear;
  linear.type = "linear";
  DescriptorIndex index(map.descriptorData(), map.size(), kDim, linear);
  PlaceFilter filter(track, FilterConfig());
  std::mt19937 rng(12);
  FilterEstimate e;
  for (int i = 0; i < 40; ++i) {
    const double s = 100.0 + i;
    filter.predict(1.0);
    const std::vector<float> q = field.at(s, 0.3, &rng);
    std::vector<Neighbor> nn;
    index.knn(q.data(), 10, &nn);
    filter.applyPrior(300000.0 + s + 3.0, 4700000.0 + 200.0 - 5.0, 10.0, 1.0);
    filter.update(q.data(), nn);
    e = filter.estimate();
  }
  EXPECT_NEAR(e.northing, 4700200.0, 1.0);  // road B
  EXPECT_NEAR(e.easting, 300139.0, 1.5);
  EXPECT_EQ(e.status, FilterStatus::kTracking);
}

TEST(MapTrack, HeadingFallsBackToTheRunsDirection) {
  DescriptorMap m;
  m.dim = 1;
  m.meta.runs = {"a"};
  const float d = 0;
  m.add(&d, 0, 0, NAN, 0, 0.0);
  m.add(&d, 3, 4, NAN, 0, 1.0);
  m.add(&d, 6, 8, 1.0f, 0, 2.0);
  MapTrack t(m);
  EXPECT_DOUBLE_EQ(t.headingAt(0, 0.0), std::atan2(4.0, 3.0));  // unknown: along the run
  EXPECT_DOUBLE_EQ(t.headingAt(0, 10.0), 1.0);                   // known: the map's
}

TEST(PlaceFilter, SeedPutsTheHypothesesAroundTheGivenPlace) {
  // An initial pose 1 m beside the road at s = 300 (sigma 1 m): every particle on the road
  // within 3 m of it, and after one window of that ground the estimate is there.
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  double x, y;
  scene.truthAt(300.0, &x, &y);
  ASSERT_EQ(filter.seedAround(x + 0.4, y + 1.0, 1.0), "");
  EXPECT_TRUE(filter.initialized());
  std::vector<PlaceFilter::ParticlePose> poses;
  filter.particlePoses(&poses);
  ASSERT_EQ(poses.size(), 400u);
  double mean_e = 0.0, total = filter.offMapProbability();
  for (const auto& p : poses) {
    EXPECT_LE(std::hypot(p.easting - x - 0.4, p.northing - y - 1.0), 3.0 + 1e-9);
    EXPECT_DOUBLE_EQ(p.heading, 0.0);  // the eastward leg
    mean_e += p.easting / poses.size();
    total += p.weight;
  }
  EXPECT_NEAR(mean_e, x + 0.4, 0.3);
  EXPECT_NEAR(total, 1.0, 1e-9);
  const uint32_t seeded = filter.estimate().entry;
  EXPECT_NEAR(scene.track->arcOf(seeded), 300.4, 1.0);

  std::mt19937 rng(7);
  const FilterEstimate e = step(scene, filter, 0.0, 300.0, rng);
  EXPECT_NE(e.status, FilterStatus::kInitializing);
  EXPECT_EQ(scene.track->entryAt(0, 300.0), scene.track->entryAt(0, scene.track->arcOf(e.entry)));
  EXPECT_NEAR(scene.track->arcOf(e.entry), 300.0, 0.5);
  EXPECT_LT(errorTo(scene, e, 300.0), 1.0);
}

TEST(PlaceFilter, SeedSpreadFollowsSigma) {
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  ASSERT_EQ(filter.seedAround(300200.0, 4700000.0, 10.0), "");
  std::vector<PlaceFilter::ParticlePose> poses;
  filter.particlePoses(&poses);
  double sum = 0.0, sum2 = 0.0;
  for (const auto& p : poses) {
    EXPECT_LE(std::fabs(p.easting - 300200.0), 30.0 + 1e-9);
    sum += p.easting - 300200.0;
    sum2 += (p.easting - 300200.0) * (p.easting - 300200.0);
  }
  const double n = static_cast<double>(poses.size());
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 10.0 * 0.986, 1.5);  // a Gaussian cut at 3 sigma
}

TEST(PlaceFilter, SeedAwayFromTheMapIsRefusedAndChangesNothing) {
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  const std::string far = filter.seedAround(300500.0, 4699000.0, 5.0);  // 1 km south of the road
  EXPECT_NE(far.find("no map entry within 3 sigma (15.00 m); the nearest is 1000.00 m away"), std::string::npos)
      << far;
  EXPECT_FALSE(filter.initialized());
  EXPECT_NE(filter.seedAround(NAN, 4700000.0, 5.0).find("finite"), std::string::npos);
  EXPECT_NE(filter.seedAround(300100.0, 4700000.0, INFINITY).find("finite"), std::string::npos);
  EXPECT_NE(filter.seedAround(300100.0, 4700000.0, 0.0).find("sigma > 0"), std::string::npos);
  EXPECT_FALSE(filter.initialized());

  // While tracking, a refused seed leaves the hypotheses where they were.
  std::mt19937 rng(8);
  double s = 100.0;
  for (int i = 0; i < 15; ++i) step(scene, filter, 1.0, s += 1.0, rng);
  const FilterEstimate before = filter.estimate();
  EXPECT_NE(filter.seedAround(0.0, 0.0, 1.0), "");
  const FilterEstimate after = filter.estimate();
  EXPECT_EQ(before.entry, after.entry);
  EXPECT_DOUBLE_EQ(before.confidence, after.confidence);
}

TEST(PlaceFilter, WrongSeedIsCorrectedByTheEvidence) {
  // An operator's click 200 m off along the road: the retrievals re-seed the true place
  // and the evidence moves the mass there.
  Scene scene;
  PlaceFilter filter(*scene.track, FilterConfig());
  double x, y;
  scene.truthAt(400.0, &x, &y);
  ASSERT_EQ(filter.seedAround(x, y, 2.0), "");
  std::mt19937 rng(9);
  double s = 200.0;
  int recovered_after = -1;
  for (int i = 0; i < 30 && recovered_after < 0; ++i) {
    const FilterEstimate e = step(scene, filter, 1.0, s += 1.0, rng);
    if (e.status == FilterStatus::kTracking && errorTo(scene, e, s) < 1.5) recovered_after = i;
  }
  ASSERT_GE(recovered_after, 0) << "never found the true place";
  EXPECT_LE(recovered_after, 15);
}

TEST(PlaceFilter, SeedWithAYawTakesTheRunDrivenThatWay) {
  // A road mapped both ways (build_map --both-directions): run 0 heads east, run 1 is the
  // same places heading west. A pose with a yaw seeds only the run driven that way; without
  // one, both; a yaw neither run has (north) falls back to both.
  DescriptorMap m;
  m.dim = 1;
  m.meta.runs = {"east", "east reversed"};
  const float d = 0;
  for (int i = 0; i <= 100; ++i) m.add(&d, 300000.0 + i, 4700000.0, 0.0f, 0, i);
  for (int i = 0; i <= 100; ++i) m.add(&d, 300100.0 - i, 4700000.0, static_cast<float>(M_PI), 1, i);
  MapTrack track(m);
  PlaceFilter filter(track, FilterConfig());
  const auto runsSeeded = [&](double yaw) {
    EXPECT_EQ(filter.seedAround(300050.0, 4700000.0, 2.0, yaw), "");
    std::vector<PlaceFilter::ParticlePose> poses;
    filter.particlePoses(&poses);
    int east = 0, west = 0;
    for (const auto& p : poses) (std::cos(p.heading) > 0 ? east : west)++;
    return std::make_pair(east, west);
  };
  EXPECT_EQ(runsSeeded(0.3), std::make_pair(400, 0));
  EXPECT_EQ(runsSeeded(M_PI - 0.3), std::make_pair(0, 400));
  const auto both = runsSeeded(NAN);
  EXPECT_GT(both.first, 120);
  EXPECT_GT(both.second, 120);
  const auto north = runsSeeded(M_PI / 2 + 0.01);  // a hair west of north: the westbound run
  EXPECT_EQ(north.first, 0);
  // A one-way map driven against its direction: the seed still lands (on the only run).
  DescriptorMap one;
  one.dim = 1;
  one.meta.runs = {"east"};
  for (int i = 0; i <= 100; ++i) one.add(&d, 300000.0 + i, 4700000.0, 0.0f, 0, i);
  MapTrack one_track(one);
  PlaceFilter one_filter(one_track, FilterConfig());
  EXPECT_EQ(one_filter.seedAround(300050.0, 4700000.0, 2.0, M_PI), "");
  EXPECT_TRUE(one_filter.initialized());
}

TEST(PlaceFilter, SeveralDescriptorsOfOneWindowCountAtTheClosest) {
  // The localizer describes a window at several depth shifts; each hypothesis is weighed
  // by the closest of them. A second descriptor farther from every entry than the first
  // (100 x a unit descriptor against unit entries) changes nothing, in either order, and
  // alone it would leave the filter lost.
  Scene scene;
  FilterConfig c;
  PlaceFilter one(*scene.track, c), first(*scene.track, c), second(*scene.track, c), far_only(*scene.track, c);
  std::mt19937 rng(3);
  double s = 200.0;
  for (int i = 0; i < 30; ++i) {
    s += 1.0;
    const std::vector<float> q = scene.field.at(s, 0.35, &rng);
    std::vector<float> pair(2 * kDim), reversed(2 * kDim), far(kDim);
    for (int j = 0; j < kDim; ++j) {
      far[j] = 100.0f * q[j];
      pair[j] = q[j], pair[kDim + j] = far[j];
      reversed[j] = far[j], reversed[kDim + j] = q[j];
    }
    std::vector<Neighbor> nn;
    scene.index->knn(q.data(), 10, &nn);
    for (PlaceFilter* f : {&one, &first, &second, &far_only}) f->predict(1.0);
    one.update(q.data(), nn);
    first.update(pair.data(), 2, nn, 1.0);
    second.update(reversed.data(), 2, nn, 1.0);
    far_only.update(far.data(), nn);
  }
  const FilterEstimate e = one.estimate();
  ASSERT_EQ(e.status, FilterStatus::kTracking);
  EXPECT_LT(errorTo(scene, e, s), 1.5);
  for (const PlaceFilter* f : {&first, &second}) {
    EXPECT_EQ(f->estimate().easting, e.easting);
    EXPECT_EQ(f->estimate().northing, e.northing);
    EXPECT_EQ(f->estimate().raw_confidence, e.raw_confidence);
  }
  EXPECT_EQ(far_only.estimate().status, FilterStatus::kLost);
}

namespace {
// The pairwise definition DiscMass must reproduce.
std::vector<double> pairwiseMass(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& w, double r) {
  std::vector<double> m(x.size(), 0.0);
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = 0; j < x.size(); ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx * dx + dy * dy <= r * r) m[i] += w[j];
    }
  return m;
}
}  // namespace

TEST(DiscMass, KnownMassesOnAGridWithPointsExactlyOnTheCircle) {
  // A 5 x 5 grid 1 m apart, radius 1: a corner has itself and 2 neighbours, an edge point
  // 4, an inner point 5 (the diagonals are sqrt(2) away); the neighbours lie exactly on
  // the circle and count.
  std::vector<double> x, y, w;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      x.push_back(500000.0 + i);  // UTM-sized coordinates
      y.push_back(4000000.0 + j);
      w.push_back(1.0);
    }
  DiscMass disc;
  const std::vector<double>& m = disc.compute(x, y, w, 1.0);
  EXPECT_EQ(m[0], 3.0);       // corner (0, 0)
  EXPECT_EQ(m[2], 4.0);       // edge (0, 2)
  EXPECT_EQ(m[12], 5.0);      // centre
  EXPECT_EQ(disc.compute(x, y, w, 1.5)[12], 9.0);  // the diagonals join
  EXPECT_TRUE(disc.compute({}, {}, {}, 1.0).empty());
}

TEST(DiscMass, EqualsThePairwiseSumsOnClusteredAndSpreadParticles) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double spread : {0.5, 3.0, 40.0, 2000.0}) {  // one tight cluster ... scattered over a map
    std::vector<double> x, y, w;
    for (int i = 0; i < 400; ++i) {
      const double c = i % 3 == 0 ? 100.0 : 0.0;  // two places 100 m apart
      x.push_back(324000.0 + c + spread * g(rng));
      y.push_back(4678000.0 + 0.3 * spread * g(rng));
      w.push_back(u(rng) / 400.0);
    }
    x.push_back(x[5]);  // a duplicate place
    y.push_back(y[5]);
    w.push_back(0.001);
    const std::vector<double> expected = pairwiseMass(x, y, w, 3.0);
    DiscMass disc;
    const std::vector<double>& m = disc.compute(x, y, w, 3.0);
    ASSERT_EQ(m.size(), expected.size());
    for (size_t i = 0; i < m.size(); ++i) EXPECT_NEAR(m[i], expected[i], 1e-12) << "spread " << spread << " point " << i;
  }
}
