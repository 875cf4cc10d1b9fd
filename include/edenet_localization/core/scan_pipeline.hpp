// The scan core's one entry point: sweep -> validation -> preprocessing -> along-track
// resampling -> rolling window. The map builder, the localizer, the training export and
// the evaluator all push sweeps through this class, so they see identical windows.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "edenet_localization/core/preprocess.hpp"
#include "edenet_localization/core/rolling_window.hpp"
#include "edenet_localization/core/sweep.hpp"

namespace edenet {

/// How columns enter the window.
struct WindowConfig {
  int length = 100;                 ///< L, columns per window
  double spacing_m = 0.05;          ///< > 0: one column every spacing_m of travelled distance
                                    ///< (needs odometry); 0: one column per sweep_stride sweeps
  int sweep_stride = 1;             ///< time mode: keep every n-th sweep
  double max_gap_s = 0.5;           ///< a longer silence between sweeps resets the window
  double max_distance_jump_m = 2.0; ///< a larger travelled-distance step resets the window

  /// Empty when valid, otherwise "name = value: what is allowed".
  std::string validate() const;
};

/// Why the window was emptied. Stable values: counted on diagnostics by name.
enum class ResetReason : uint8_t {
  kNone = 0,
  kShapeChange,       ///< channels, samples, sample interval or spacing changed
  kBackwardsStamp,    ///< stamp did not increase (bag looped, clock jumped back)
  kTimeGap,           ///< more than max_gap_s since the previous sweep
  kDistanceBackwards, ///< travelled distance decreased (odometry reset)
  kDistanceJump,      ///< travelled distance jumped more than max_distance_jump_m
  kCount
};
const char* resetReasonName(ResetReason reason);

/// What one push did.
struct PushResult {
  bool accepted = false;        ///< false: the sweep was rejected and changed nothing
  SweepFault fault = SweepFault::kNone;
  ResetReason reset = ResetReason::kNone;  ///< the window was emptied before this sweep
  int columns_added = 0;
  std::string message;          ///< why it was rejected or reset (empty otherwise)
};

/// Largest |travelled distance| a sweep may carry (m); beyond it the sweep is refused.
constexpr double kMaxTravelledDistanceM = 1e9;

class ScanPipeline {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  ScanPipeline(const PreprocessConfig& preprocess, const WindowConfig& window);

  /// Pushes one sweep. `distance_m` is the travelled distance at the sweep's stamp
  /// (monotonic, from odometry); required when spacing_m > 0, ignored otherwise.
  PushResult push(const Sweep& sweep, double distance_m = kNoDistance);

  /// Empties the window (e.g. after the localizer was told the vehicle was moved).
  void reset();

  const RollingWindow& window() const { return window_; }
  bool ready() const { return window_.full(); }
  /// Copies the full window as [C][D'][L], normalised as configured.
  void copyWindow(float* out) const { window_.copyTo(out, preprocess_.config().normalization); }

  const PreprocessConfig& preprocessConfig() const { return preprocess_.config(); }
  const WindowConfig& windowConfig() const { return config_; }
  bool distanceMode() const { return config_.spacing_m > 0.0; }

  static constexpr double kNoDistance = std::numeric_limits<double>::quiet_NaN();

 private:
  ResetReason checkContinuity(const Sweep& sweep, double distance_m, std::string* why) const;
  int addColumns(const Sweep& sweep, double distance_m);
  /// Background removal on a copy of `column`, then into the window.
  void pushColumn(const float* column, double stamp, double distance_m);

  Preprocessor preprocess_;
  WindowConfig config_;
  RollingWindow window_;
  BackgroundRemover background_;

  // Shape and position of the previous accepted sweep.
  bool have_previous_ = false;
  int channels_ = 0, samples_ = 0;
  double sample_interval_ns_ = 0.0, channel_spacing_m_ = 0.0;
  double previous_stamp_ = 0.0, previous_distance_ = 0.0;
  uint64_t sweeps_since_reset_ = 0;
  int64_t next_grid_index_ = 0;  // distance mode: next column at index * spacing_m

  std::vector<float> current_, previous_, blend_;  // preprocessed columns
  std::vector<float> column_;                      // the pushed column, background removed
};

}  // namespace edenet
