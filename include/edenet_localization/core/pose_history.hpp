// Planar poses over time, looked up at any stamp by interpolation: the odometry poses the
// localizer's tf is computed from, and a survey's ground truth in the offline tools.
#pragma once

#include <cstddef>
#include <deque>
#include <limits>

namespace edenet {

/// A pose in a metric plane (UTM, odom or a local frame); yaw ENU, radians.
struct PlanarPose {
  double stamp = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
};

class PoseHistory {
 public:
  /// What a stamp that does not increase means: a looped bag (start again) or one stray
  /// message in a recording (skip it).
  enum class OnBackwards { kRestart, kSkip };
  /// `history_s`: how far back poses are kept (infinity: all).
  explicit PoseHistory(double history_s = std::numeric_limits<double>::infinity(),
                       OnBackwards on_backwards = OnBackwards::kSkip)
      : history_s_(history_s), on_backwards_(on_backwards) {}

  /// False when the pose was skipped (its stamp does not increase, kSkip).
  bool add(const PlanarPose& pose);

  /// Pose at `stamp`, interpolated (yaw along the shorter arc); false outside the history
  /// or across a gap longer than `max_gap_s` between the two poses around it.
  bool at(double stamp, PlanarPose* pose, double max_gap_s = std::numeric_limits<double>::infinity()) const;
  /// As at(), but a stamp outside the history takes the nearest end; false only when empty.
  bool atOrNearest(double stamp, PlanarPose* pose) const;

  size_t size() const { return poses_.size(); }
  const PlanarPose& front() const { return poses_.front(); }
  const PlanarPose& back() const { return poses_.back(); }

 private:
  double history_s_;
  OnBackwards on_backwards_;
  std::deque<PlanarPose> poses_;
};

}  // namespace edenet
