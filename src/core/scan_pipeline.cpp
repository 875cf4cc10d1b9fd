#include "edenet_localization/core/scan_pipeline.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace edenet {

std::string WindowConfig::validate() const {
  std::ostringstream s;
  if (length < 2 || length > 100000) {
    s << "window_length = " << length << ": must be in [2, 100000]";
  } else if (!std::isfinite(spacing_m) || spacing_m < 0 || spacing_m > 10) {
    s << "window_spacing_m = " << spacing_m << ": must be in [0, 10] (0 = one column per sweep)";
  } else if (sweep_stride < 1 || sweep_stride > 1000) {
    s << "window_sweep_stride = " << sweep_stride << ": must be in [1, 1000]";
  } else if (!std::isfinite(max_gap_s) || max_gap_s <= 0) {
    s << "window_max_gap_s = " << max_gap_s << ": must be > 0";
  } else if (!std::isfinite(max_distance_jump_m) || max_distance_jump_m <= spacing_m) {
    s << "window_max_distance_jump_m = " << max_distance_jump_m
      << ": must be > window_spacing_m (" << spacing_m << ")";
  }
  return s.str();
}

const char* resetReasonName(ResetReason reason) {
  switch (reason) {
    case ResetReason::kNone: return "none";
    case ResetReason::kShapeChange: return "shape_change";
    case ResetReason::kBackwardsStamp: return "backwards_stamp";
    case ResetReason::kTimeGap: return "time_gap";
    case ResetReason::kDistanceBackwards: return "distance_backwards";
    case ResetReason::kDistanceJump: return "distance_jump";
    case ResetReason::kCount: break;
  }
  return "unknown";
}

namespace {
const PreprocessConfig& checked(const PreprocessConfig& p, const WindowConfig& w) {
  const std::string error = w.validate();
  if (!error.empty()) throw std::invalid_argument("window parameter " + error);
  return p;
}
}  // namespace

ScanPipeline::ScanPipeline(const PreprocessConfig& preprocess, const WindowConfig& window)
    : preprocess_(checked(preprocess, window)),
      config_(window),
      background_(preprocess_.config().background_window) {}

void ScanPipeline::reset() {
  window_.clear();
  background_.reset();
  have_previous_ = false;
}

ResetReason ScanPipeline::checkContinuity(const Sweep& s, double distance_m,
                                          std::string* why) const {
  if (!have_previous_) return ResetReason::kNone;
  const bool shape_changed = s.channels != channels_ || s.samples != samples_ ||
                             s.sample_interval_ns != sample_interval_ns_ ||
                             s.channel_spacing_m != channel_spacing_m_;
  const double dt = s.stamp - previous_stamp_;
  const double ds = distance_m - previous_distance_;
  if (!shape_changed && dt > 0 && dt <= config_.max_gap_s &&
      (!distanceMode() || (ds >= 0 && ds <= config_.max_distance_jump_m))) {
    return ResetReason::kNone;  // the common case: no message to build
  }
  std::ostringstream msg;
  ResetReason reason = ResetReason::kNone;
  if (s.channels != channels_ || s.samples != samples_ ||
      s.sample_interval_ns != sample_interval_ns_ || s.channel_spacing_m != channel_spacing_m_) {
    msg << "sweep shape changed from " << channels_ << "x" << samples_ << " @ "
        << sample_interval_ns_ << " ns, " << channel_spacing_m_ << " m to " << s.channels << "x"
        << s.samples << " @ " << s.sample_interval_ns << " ns, " << s.channel_spacing_m << " m";
    reason = ResetReason::kShapeChange;
  } else if (s.stamp <= previous_stamp_) {
    msg.precision(15);
    msg << "stamp " << s.stamp << " s is not after the previous sweep's " << previous_stamp_
        << " s";
    reason = ResetReason::kBackwardsStamp;
  } else if (s.stamp - previous_stamp_ > config_.max_gap_s) {
    msg << "gap of " << s.stamp - previous_stamp_ << " s since the previous sweep (limit "
        << config_.max_gap_s << " s)";
    reason = ResetReason::kTimeGap;
  } else if (distanceMode() && distance_m < previous_distance_) {
    msg << "travelled distance went back from " << previous_distance_ << " m to " << distance_m
        << " m";
    reason = ResetReason::kDistanceBackwards;
  } else if (distanceMode() && distance_m - previous_distance_ > config_.max_distance_jump_m) {
    msg << "travelled distance jumped " << distance_m - previous_distance_
        << " m in one sweep (limit " << config_.max_distance_jump_m << " m)";
    reason = ResetReason::kDistanceJump;
  }
  *why = msg.str();
  return reason;
}

PushResult ScanPipeline::push(const Sweep& sweep, double distance_m) {
  PushResult result;
  const SweepCheck check = validateSweep(sweep);
  if (!check.ok()) {
    result.fault = check.fault;
    result.message = check.message;
    return result;
  }
  if (distanceMode() && !std::isfinite(distance_m)) {
    result.fault = SweepFault::kMissingDistance;
    result.message = "window_spacing_m > 0 resamples by travelled distance, but this sweep "
                     "came without one (is odometry arriving?)";
    return result;
  }
  // A million kilometres is no journey: such a distance is a caller's bug, and it would
  // overflow the column grid index.
  if (distanceMode() && std::fabs(distance_m) > kMaxTravelledDistanceM) {
    result.fault = SweepFault::kMissingDistance;
    result.message = "travelled distance " + std::to_string(distance_m) + " m is outside +-1e9 m";
    return result;
  }
  result.accepted = true;
  result.reset = checkContinuity(sweep, distance_m, &result.message);
  if (result.reset != ResetReason::kNone) reset();

  const int depth_bins = preprocess_.depthBins();
  if (window_.channels() != sweep.channels || window_.length() != config_.length) {
    window_.reset(config_.length, sweep.channels, depth_bins);
    const size_t column = static_cast<size_t>(sweep.channels) * depth_bins;
    current_.resize(column);
    previous_.resize(column);
    blend_.resize(column);
  }
  preprocess_.apply(sweep, current_.data());
  result.columns_added = addColumns(sweep, distance_m);

  have_previous_ = true;
  channels_ = sweep.channels;
  samples_ = sweep.samples;
  sample_interval_ns_ = sweep.sample_interval_ns;
  channel_spacing_m_ = sweep.channel_spacing_m;
  previous_stamp_ = sweep.stamp;
  previous_distance_ = distance_m;
  current_.swap(previous_);
  return result;
}

int ScanPipeline::addColumns(const Sweep& sweep, double distance_m) {
  if (!have_previous_) sweeps_since_reset_ = 0;
  const uint64_t index = sweeps_since_reset_++;
  if (!distanceMode()) {
    if (index % static_cast<uint64_t>(config_.sweep_stride) != 0) return 0;
    pushColumn(current_.data(), sweep.stamp, distance_m);
    return 1;
  }
  // Columns sit on a fixed grid of travelled distance (multiples of spacing_m), so two
  // passes at different speeds sample the same ground. Between two sweeps each grid
  // point gets the linear blend of the sweeps that bracket it.
  const double spacing = config_.spacing_m;
  if (!have_previous_) {
    next_grid_index_ = static_cast<int64_t>(std::ceil(distance_m / spacing - 1e-9));
    if (next_grid_index_ * spacing > distance_m + 1e-9 * spacing) return 0;
    pushColumn(current_.data(), sweep.stamp, next_grid_index_ * spacing);
    ++next_grid_index_;
    return 1;
  }
  int added = 0;
  const double span = distance_m - previous_distance_;
  if (span <= 0.0) return 0;  // standing still: no new ground
  const double duration = sweep.stamp - previous_stamp_;
  while (next_grid_index_ * spacing <= distance_m + 1e-9 * spacing) {
    const double grid = next_grid_index_ * spacing;
    const float w = static_cast<float>(std::min(1.0, (grid - previous_distance_) / span));
    for (size_t k = 0; k < blend_.size(); ++k) {
      blend_[k] = (1.0f - w) * previous_[k] + w * current_[k];
    }
    pushColumn(blend_.data(), previous_stamp_ + w * duration, grid);
    ++next_grid_index_;
    ++added;
  }
  return added;
}

void ScanPipeline::pushColumn(const float* column, double stamp, double distance_m) {
  if (background_.window() == 0) {
    window_.push(column, stamp, distance_m);
    return;
  }
  column_.assign(column, column + current_.size());
  background_.apply(column_.data(), column_.size());
  window_.push(column_.data(), stamp, distance_m);
}

}  // namespace edenet
