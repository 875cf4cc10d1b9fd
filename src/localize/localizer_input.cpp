#include "edenet_localization/localize/localizer_input.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "edenet_localization/geo/utm.hpp"

namespace edenet {

namespace {
constexpr double kOdometryHistoryS = 5.0;  // odometry kept for distance and tf lookups
}  // namespace

LocalizerInput::LocalizerInput(Localizer* localizer)
    : localizer_(localizer),
      max_wait_s_(localizer->config().odom_max_extrapolation_s),
      travelled_(kOdometryHistoryS, localizer->config().odom_max_extrapolation_s),
      odom_poses_(kOdometryHistoryS, PoseHistory::OnBackwards::kRestart) {}

OdometryFault LocalizerInput::addOdometry(const PlanarPose& odom, const Sink& sink, bool* restarted) {
  const OdometryFault fault = checkOdometry(odom.stamp, odom.x, odom.y, odom.yaw);
  if (fault != OdometryFault::kNone) return fault;  // refused before it touches any state
  odom_poses_.add(odom);
  const bool again = travelled_.add(odom.stamp, odom.x, odom.y) == TravelledDistance::Added::kRestarted;
  if (restarted) *restarted = again;
  release(false, sink);
  return OdometryFault::kNone;
}

FixUse LocalizerInput::addFix(const geo::GpsFix& fix) {
  if (!geo::usable(fix)) return FixUse::kNoFix;
  const DescriptorMap& map = localizer_->map();
  geo::Utm utm;
  try {
    utm = geo::toUtmIn({fix.lat_deg, fix.lon_deg}, map.meta.utm_zone, map.meta.northern);
  } catch (const std::runtime_error&) {
    return FixUse::kOutsideZone;
  }
  const double sigma = std::isfinite(fix.sigma_m) && fix.sigma_m > 0 ? fix.sigma_m : 0.0;
  if (!fixes_.empty() && fix.stamp <= fixes_.back().stamp) fixes_.clear();  // a looped bag
  fixes_.push_back({fix.stamp, utm.easting, utm.northing, sigma});
  // Older fixes matter only while a waiting sweep may still pick one.
  while (fixes_.size() > 1 && fixes_[1].stamp <= fix.stamp - max_wait_s_ - localizer_->config().gps_prior.max_age_s) {
    fixes_.pop_front();
  }
  return FixUse::kUsed;
}

void LocalizerInput::addSweep(const Sweep& sweep, const Sink& sink) {
  // A malformed sweep is refused now: waiting would only delay its rejection (and its
  // report), and refusing it changes no state, so the order does not matter.
  if (!localizer_->pipeline().distanceMode() || (waiting_.empty() && covered(sweep.stamp)) ||
      !validateSweep(sweep).ok()) {
    push(sweep, sink);
    return;
  }
  // Odometry that stopped more than the wait before this sweep is not coming: the sweep
  // goes now, with an extrapolated distance or none. (Before the first odometry sweeps
  // wait as usual: at start the first odometry message may arrive just after them.)
  if (!travelled_.empty() && !(sweep.stamp - travelled_.newestStamp() <= max_wait_s_)) {
    release(true, sink);
    push(sweep, sink);
    return;
  }
  if (!waiting_.empty() && !(sweep.stamp >= waiting_.back().stamp)) release(true, sink);  // time went back
  if (!spare_.empty()) {
    waiting_.push_back(std::move(spare_.back()));
    spare_.pop_back();
  } else {
    waiting_.emplace_back();
  }
  waiting_.back() = sweep;  // reuses the spare's buffer
  release(false, sink);
}

std::string LocalizerInput::setInitialPose(double stamp, double easting, double northing, double yaw,
                                           double sigma_m) {
  double distance = 0.0;
  if (!travelled_.at(stamp, &distance)) distance = travelled_.total();
  return localizer_->setInitialPose(easting, northing, yaw, sigma_m, distance);
}

void LocalizerInput::flush(const Sink& sink) { release(true, sink); }

void LocalizerInput::release(bool all, const Sink& sink) {
  while (!waiting_.empty()) {
    const Sweep& front = waiting_.front();
    const bool waited_enough = waiting_.back().stamp - front.stamp > max_wait_s_ || waiting_.size() > kMaxWaitingSweeps;
    if (!all && !covered(front.stamp) && !waited_enough) return;
    push(front, sink);
    spare_.push_back(std::move(waiting_.front()));
    waiting_.pop_front();
  }
}

void LocalizerInput::push(const Sweep& sweep, const Sink& sink) {
  // The newest fix taken before the sweep: the same one whichever order the topics arrive in.
  for (auto it = fixes_.rbegin(); it != fixes_.rend(); ++it) {
    if (it->stamp > sweep.stamp) continue;
    localizer_->setGpsFix(it->stamp, it->easting, it->northing, it->sigma);
    break;
  }
  double distance = ScanPipeline::kNoDistance;
  if (localizer_->pipeline().distanceMode() && !travelled_.at(sweep.stamp, &distance)) {
    distance = ScanPipeline::kNoDistance;
  }
  bool produced = false;
  const auto start = std::chrono::steady_clock::now();
  const PushResult result = localizer_->push(sweep, distance, &output_, &produced);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  sink({sweep, result, produced ? &output_ : nullptr, ms});
}

}  // namespace edenet
