#include "edenet_localization/localize/localizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "edenet_localization/localize/compatibility.hpp"
#include "edenet_localization/map/map_file.hpp"

namespace edenet {
namespace {

// The map's index with the search-time parameters of the configuration.
IndexConfig searchIndexConfig(const DescriptorMap& map, const SearchConfig& search) {
  IndexConfig c = map.meta.index;
  if (search.checks > 0) c.checks = search.checks;
  return c;
}

// The index the map file came with (loaded while the map was verified) when the search
// asks for the stored parameters; otherwise one built for them from the stored bytes.
std::shared_ptr<const DescriptorIndex> makeIndex(const DescriptorMap& map, const SearchConfig& search) {
  const IndexConfig c = searchIndexConfig(map, search);
  if (map.index && c.checks == map.meta.index.checks) return map.index;
  if (c.type == "linear" || map.index_blob.empty()) {
    return std::make_shared<const DescriptorIndex>(map.descriptorData(), map.size(), map.dim, c);
  }
  return std::make_shared<const DescriptorIndex>(map.descriptorData(), map.size(), map.dim, c, map.index_blob);
}


}  // namespace

LocalizerModel loadLocalizerModel(const LocalizerConfig& config) {
  if (config.weights.empty()) throw std::runtime_error("parameter weights is empty: name an EDENet weights file");
  if (config.map.empty()) throw std::runtime_error("parameter map is empty: name a map file built by build_map");
  LocalizerModel m;
  m.weights = readWeightsFile(config.weights);
  // Throws unless the weights fit the configuration (window spacing).
  const int dim = PlaceDescriber::dimFor(m.weights, engineRequest(config, m.weights), config.descriptor);
  const MapMetadata settings = mapSettings(config, m.weights);
  MapExpectations expect;
  expect.settings_check = [&](const MapMetadata& meta, int map_dim) {
    return mapMismatch(meta, map_dim, settings, dim, "the localizer");
  };
  expect.load_index = true;
  m.map = readMapFile(config.map, expect);
  if (m.map.size() == 0) throw std::runtime_error(config.map + ": the map has no entries");
  return m;
}

namespace {
std::vector<double> shiftBins(const LocalizerConfig& config) {
  std::vector<double> bins;
  for (const double shift_ns : config.search.depth_shifts_ns) bins.push_back(shift_ns / config.preprocess.binNs());
  if (bins.empty()) throw std::invalid_argument("search_depth_shifts_ns lists no shift");
  return bins;
}
}  // namespace

Localizer::Localizer(const LocalizerConfig& config, const WeightsFile& weights, DescriptorMap map)
    : config_(config),
      map_(std::move(map)),
      index_(makeIndex(map_, config.search)),
      track_(map_),
      filter_(track_, config.filter),
      describer_(weights, engineRequest(config, weights), config.descriptor, shiftBins(config),
                 config.search.channel_shifts),
      pipeline_(config.preprocess, config.window) {
  if (map_.dim != describer_.dim()) {
    throw std::invalid_argument("map descriptors have dimension " + std::to_string(map_.dim) + ", the engine produces " +
                                std::to_string(describer_.dim()));
  }
  descriptors_.resize(describer_.views() * static_cast<size_t>(map_.dim));
  const size_t sample = std::min(map_.size(), static_cast<size_t>(config_.filter.gap_sample_entries));
  for (size_t k = 0; k < sample; ++k) gap_sample_.push_back(static_cast<uint32_t>(k * map_.size() / sample));
  forgetWinner();
}

void Localizer::resetEngines() { describer_.reset(); }

void Localizer::reset() {
  pipeline_.reset();
  resetEngines();
  filter_.reset();
  forgetWinner();
  have_update_distance_ = false;
  since_global_ = 0;
  last_status_ = FilterStatus::kInitializing;
}

void Localizer::globalLocalization() {
  filter_.reset();
  forgetWinner();
  since_global_ = 0;
  last_status_ = FilterStatus::kInitializing;
}

std::string Localizer::setInitialPose(double easting, double northing, double yaw, double sigma_m,
                                      double distance_m) {
  double sigma = sigma_m >= 0 ? std::max(sigma_m, kMinInitialPoseSigmaM) : sigma_m;  // NaN, < 0: refused
  PlanarPose array{0.0, easting, northing, std::isfinite(yaw) ? yaw : 0.0};
  if (std::isfinite(yaw)) {
    array = sensorPose(array, mounting_);
  } else {
    sigma = std::hypot(sigma, mounting_.offset());  // the array is somewhere on a circle around the vehicle
  }
  const std::string refused = filter_.seedAround(array.x, array.y, sigma, std::isfinite(yaw) ? array.yaw : NAN);
  if (!refused.empty()) return refused;
  since_global_ = 0;
  forgetWinner();
  if (sigma <= config_.filter.cluster_radius_m) {
    // The operator pins one place (amcl's convention: trusted until the evidence moves the
    // estimate away, which resets the held travel in judge()).
    held_.pin(array.x, array.y, kHeldCapM);
  }
  last_status_ = FilterStatus::kInitializing;  // not lost: the next search stays near the seed
  if (pipeline_.distanceMode() && std::isfinite(distance_m)) {
    distance_at_update_ = distance_m;  // the seed stands for the place at that distance
    have_update_distance_ = true;
  }
  return "";
}

PushResult Localizer::push(const Sweep& sweep, double distance_m, LocalizerOutput* out, bool* produced) {
  *produced = false;
  const int channels = describer_.channels();
  if (sweep.channels != channels && validateSweep(sweep).ok()) {
    // A valid sweep of another array: the model cannot describe it; the window keeps
    // the good sweeps and resumes when the array's own shape returns.
    PushResult rejected;
    rejected.fault = SweepFault::kModelChannels;
    rejected.message = "sweep has " + std::to_string(sweep.channels) + " channels, the weights expect " +
                       std::to_string(channels);
    return rejected;
  }
  const PushResult result = pipeline_.push(sweep, distance_m);
  if (!result.accepted) return result;
  switch (result.reset) {
    case ResetReason::kNone:
      break;
    case ResetReason::kTimeGap:
    case ResetReason::kDistanceJump:
      // The same drive continues: keep the hypotheses, move them by the odometry later.
      resetEngines();
      break;
    default:
      // A looped bag, an odometry restart, a new sensor: the past says nothing any more.
      resetEngines();
      filter_.reset();
      forgetWinner();
      have_update_distance_ = false;
      last_status_ = FilterStatus::kInitializing;
      break;
  }
  const RollingWindow& w = pipeline_.window();
  // Only the newest window is searched: a sweep that adds several columns (a fast vehicle)
  // describes one window, not one per column.
  for (int k = result.columns_added; k > 0; --k) describer_.push(w.column(w.size() - k));
  if (result.columns_added == 0 || !describer_.ready() || !pipeline_.ready()) return result;
  describer_.describe(descriptors_.data());

  // Motion since the last update: the travelled distance in distance mode; without
  // odometry the filter only diffuses.
  // Evidence: consecutive windows share all but a few columns, so a window counts as the
  // fraction moved / evidence_length_m of an independent observation (time mode: the
  // fraction of the window that is new).
  double evidence = static_cast<double>(result.columns_added) / config_.window.length;
  double travel = evidence * config_.filter.evidence_length_m;  // time mode: the window's new fraction
  if (pipeline_.distanceMode() && std::isfinite(distance_m)) {
    const double moved = have_update_distance_ ? std::max(0.0, distance_m - distance_at_update_) : 0.0;
    if (have_update_distance_) filter_.predict(moved);
    distance_at_update_ = distance_m;
    have_update_distance_ = true;
    evidence = moved / config_.filter.evidence_length_m;
    travel = moved;
  } else {
    filter_.predict(0.0);
  }
  evidence = std::clamp(evidence, 1e-3, 1.0);
  search(out);
  const double now = w.stamp(w.size() - 1);
  if (config_.gps_prior.enabled && have_fix_ && std::fabs(now - fix_stamp_) <= config_.gps_prior.max_age_s) {
    filter_.applyPrior(fix_easting_, fix_northing_, std::max(fix_sigma_, config_.gps_prior.sigma_m), evidence);
  }
  filter_.update(descriptors_.data(), describer_.views(), neighbors_, evidence);


  out->stamp = w.stamp(w.size() - 1);
  out->estimate = filter_.estimate();
  const float* matched = map_.descriptor(out->estimate.entry);
  const double matched_sq = closestSquaredDistance(descriptors_.data(), describer_.views(), matched, map_.dim);
  out->descriptor_distance = static_cast<float>(std::sqrt(matched_sq));
  judge(travel, out);
  last_status_ = out->estimate.status;
  toBaseFrame(&out->estimate);
  out->candidates.clear();
  for (const Neighbor& n : neighbors_) {
    LocalizerCandidate c;
    c.entry = n.index;
    c.distance = n.distance;
    c.score = static_cast<float>(
        filter_.massNear(map_.easting[n.index], map_.northing[n.index], config_.filter.cluster_radius_m));
    out->candidates.push_back(c);
  }
  *produced = true;
  return result;
}

void Localizer::judge(double moved, LocalizerOutput* out) {
  FilterEstimate* e = &out->estimate;
  const double held_m =
      held_.update(moved, e->easting, e->northing, config_.filter.cluster_radius_m, config_.filter.hold_baseline_m);
  matches_.add(moved, out->descriptor_distance);
  const double alternative = gapAlternative(e->easting, e->northing);
  if (std::isfinite(alternative)) gaps_.add(moved, alternative - out->descriptor_distance);
  ConfidenceFeatures& f = out->confidence_features;
  f.base_confidence = e->confidence;
  f.match_mean = matches_.mean();
  f.match_gap = gaps_.mean();
  f.held_m = held_m;
  if (!config_.filter.confidence_model.empty()) {
    e->confidence = applyConfidenceModel(config_.filter.confidence_model, f);
    e->status = statusOfConfidence(config_.filter, e->confidence);
  }
  if (e->status == FilterStatus::kTracking && held_m < config_.filter.verify_length_m) {
    e->status = FilterStatus::kRelocalizing;  // confident, but not yet borne out by the drive
  }
}

double Localizer::gapAlternative(double x, double y) const {
  const double radius = config_.filter.null_alternative_radius_m;
  if (gap_sample_.empty()) {
    return neighbors_.empty() ? NAN : alternativeDistance(map_, neighbors_, x, y, radius);
  }
  double best = INFINITY;
  for (const uint32_t i : gap_sample_) {
    if (std::hypot(map_.easting[i] - x, map_.northing[i] - y) <= radius) continue;
    best = std::min(best, closestSquaredDistance(descriptors_.data(), describer_.views(), map_.descriptor(i), map_.dim));
  }
  return std::isfinite(best) ? std::sqrt(best) : NAN;
}

void Localizer::toBaseFrame(FilterEstimate* e) const {
  if (mounting_.identity()) return;
  if (!e->heading_valid) {
    // Without a heading the vehicle is somewhere on a circle of the mounting's offset
    // around the array's place: its spread grows by that circle's (offset^2 / 2 per axis).
    e->stddev_m = std::sqrt(e->stddev_m * e->stddev_m + 0.5 * mounting_.offset() * mounting_.offset());
    return;
  }
  const PlanarPose base = basePose({0.0, e->easting, e->northing, e->heading}, mounting_);
  e->easting = base.x;
  e->northing = base.y;
  e->heading = base.yaw;
}

void Localizer::particlePoses(std::vector<PlaceFilter::ParticlePose>* out) const {
  filter_.particlePoses(out);
  if (mounting_.identity()) return;
  for (PlaceFilter::ParticlePose& p : *out) {
    if (!std::isfinite(p.heading)) continue;  // a run without headings: the array's place is the best there is
    const PlanarPose base = basePose({0.0, p.easting, p.northing, p.heading}, mounting_);
    p.easting = base.x;
    p.northing = base.y;
    p.heading = base.yaw;
  }
}

void Localizer::setGpsFix(double stamp, double easting, double northing, double sigma_m) {
  have_fix_ = true;
  fix_stamp_ = stamp;
  fix_easting_ = easting;
  fix_northing_ = northing;
  fix_sigma_ = sigma_m;
}

void Localizer::search(LocalizerOutput* out) {
  // Whole map: before the first fix, when lost, and every global_interval-th update so a
  // vehicle moved elsewhere is seen. Otherwise only the neighbourhood of the hypotheses
  // (exact search over those entries: cheaper and never misses the true neighbour there).
  const bool tracking = filter_.initialized() && last_status_ != FilterStatus::kLost;
  const bool global = !tracking || ++since_global_ >= static_cast<uint64_t>(config_.search.global_interval);
  out->global_search = global;
  neighbors_.clear();
  if (!global) {
    filter_.entriesNear(config_.search.prior_radius_m, &near_);
    index_->knnAmong(descriptor(0), config_.search.k, near_, &neighbors_, describer_.views());
    return;
  }
  since_global_ = 0;
  ++global_searches_;
  for (size_t s = 0; s < static_cast<size_t>(describer_.views()); ++s) {
    std::vector<Neighbor>* found = s == 0 ? &neighbors_ : &shift_neighbors_;
    index_->knn(descriptor(s), config_.search.k, found);
    if (s == 0) continue;
    // Merge: an entry found at several shifts keeps its closest distance.
    for (const Neighbor& n : shift_neighbors_) {
      auto same = std::find_if(neighbors_.begin(), neighbors_.end(), [&](const Neighbor& m) { return m.index == n.index; });
      if (same == neighbors_.end()) {
        neighbors_.push_back(n);
      } else {
        same->distance = std::min(same->distance, n.distance);
      }
    }
  }
  if (describer_.views() > 1) {
    std::sort(neighbors_.begin(), neighbors_.end(), [](const Neighbor& a, const Neighbor& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.index < b.index);
    });
    if (neighbors_.size() > static_cast<size_t>(config_.search.k)) neighbors_.resize(config_.search.k);
  }
}

}  // namespace edenet
