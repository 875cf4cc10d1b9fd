#include "edenet_localization/core/travelled_distance.hpp"

#include <algorithm>
#include <cmath>

#include "edenet_localization/core/odometry_check.hpp"

namespace edenet {

TravelledDistance::Added TravelledDistance::add(double stamp, double x, double y) {
  if (checkOdometry(stamp, x, y, 0.0) != OdometryFault::kNone) return Added::kRefused;
  if (!samples_.empty() && stamp <= samples_.back().stamp) {
    carried_ = samples_.back().distance;
    samples_.clear();
    samples_.push_back({stamp, x, y, carried_});
    return Added::kRestarted;
  }
  const double distance = samples_.empty()
                              ? carried_
                              : samples_.back().distance + std::hypot(x - samples_.back().x, y - samples_.back().y);
  samples_.push_back({stamp, x, y, distance});
  while (samples_.size() > 2 && samples_.front().stamp < stamp - history_s_) samples_.pop_front();
  return Added::kAppended;
}

bool TravelledDistance::at(double stamp, double* distance) const {
  if (samples_.empty() || stamp < samples_.front().stamp) return false;
  const Sample& last = samples_.back();
  if (stamp >= last.stamp) {
    if (stamp - last.stamp > max_extrapolation_s_) return false;
    if (samples_.size() < 2) {
      *distance = last.distance;
      return true;
    }
    const Sample& prev = samples_[samples_.size() - 2];
    const double speed = (last.distance - prev.distance) / (last.stamp - prev.stamp);
    *distance = last.distance + speed * (stamp - last.stamp);
    return true;
  }
  // First sample newer than `stamp`; the one before it is at or older.
  const auto next = std::upper_bound(samples_.begin(), samples_.end(), stamp,
                                     [](double t, const Sample& s) { return t < s.stamp; });
  const Sample& b = *next;
  const Sample& a = *(next - 1);
  const double w = (stamp - a.stamp) / (b.stamp - a.stamp);
  *distance = a.distance + w * (b.distance - a.distance);
  return true;
}

}  // namespace edenet
