// Travelled distance along the path from odometry, looked up at sweep stamps.
//
// Distance resampling needs "how far had the vehicle driven when this sweep was taken".
// Odometry arrives at its own rate (typically 20-100 Hz, sweeps at 126 Hz), so the
// distance at a sweep stamp is interpolated between the odometry samples around it, or
// extrapolated at the last speed for a short time past the newest one (sweeps usually
// arrive before the odometry message that brackets them).
#pragma once

#include <deque>

namespace edenet {

class TravelledDistance {
 public:
  /// `history_s`: how much odometry is kept; `max_extrapolation_s`: how far past the
  /// newest sample a lookup may extrapolate.
  explicit TravelledDistance(double history_s = 5.0, double max_extrapolation_s = 0.1)
      : history_s_(history_s), max_extrapolation_s_(max_extrapolation_s) {}

  enum class Added { kAppended, kRestarted, kRefused };

  /// Adds an odometry position (metres, any planar frame). Distance grows by the
  /// straight-line step from the previous sample, so it never decreases. A stamp that
  /// does not increase clears the history (a looped bag): kRestarted. A sample that
  /// checkOdometry refuses (non-finite, absurd) leaves everything as it was: kRefused.
  Added add(double stamp, double x, double y);

  /// Distance at `stamp`; false when the stamp is older than the history or further
  /// past the newest sample than max_extrapolation_s.
  bool at(double stamp, double* distance) const;

  bool empty() const { return samples_.empty(); }
  double newestStamp() const { return samples_.back().stamp; }  ///< only when !empty()
  double total() const { return samples_.empty() ? 0.0 : samples_.back().distance; }
  void clear() { samples_.clear(); }

 private:
  struct Sample {
    double stamp, x, y, distance;
  };
  double history_s_, max_extrapolation_s_;
  std::deque<Sample> samples_;
  double carried_ = 0.0;  // distance kept across a clear(), so it stays monotonic
};

}  // namespace edenet
