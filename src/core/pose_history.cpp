#include "edenet_localization/core/pose_history.hpp"

#include <algorithm>
#include <cmath>

namespace edenet {

bool PoseHistory::add(const PlanarPose& pose) {
  if (!poses_.empty() && pose.stamp <= poses_.back().stamp) {
    if (on_backwards_ == OnBackwards::kSkip) return false;
    poses_.clear();
  }
  poses_.push_back(pose);
  while (poses_.size() > 2 && poses_.front().stamp < pose.stamp - history_s_) poses_.pop_front();
  return true;
}

bool PoseHistory::at(double stamp, PlanarPose* pose, double max_gap_s) const {
  if (poses_.empty() || !(stamp >= poses_.front().stamp) || stamp > poses_.back().stamp) return false;
  // First pose newer than `stamp`; the one before it is at or older.
  const auto next = std::upper_bound(poses_.begin(), poses_.end(), stamp,
                                     [](double t, const PlanarPose& p) { return t < p.stamp; });
  const PlanarPose& a = *(next - 1);
  if (a.stamp == stamp || next == poses_.end()) {  // measured at this very stamp: no gap limit
    *pose = a;
    return true;
  }
  const PlanarPose& b = *next;
  if (b.stamp - a.stamp > max_gap_s) return false;
  const double w = (stamp - a.stamp) / (b.stamp - a.stamp);
  pose->stamp = stamp;
  pose->x = a.x + w * (b.x - a.x);
  pose->y = a.y + w * (b.y - a.y);
  pose->yaw = std::atan2((1 - w) * std::sin(a.yaw) + w * std::sin(b.yaw), (1 - w) * std::cos(a.yaw) + w * std::cos(b.yaw));
  return true;
}

bool PoseHistory::atOrNearest(double stamp, PlanarPose* pose) const {
  if (poses_.empty()) return false;
  if (stamp <= poses_.front().stamp) return *pose = poses_.front(), true;
  if (stamp >= poses_.back().stamp) return *pose = poses_.back(), true;
  return at(stamp, pose);
}

}  // namespace edenet
