// The localizer's inputs as they arrive, whoever delivers them: the node's callbacks or a
// bag read offline (localize_bag). Odometry becomes the travelled distance and the poses
// the tf is computed from; GPS fixes are checked and projected into the map's UTM zone; a
// sweep waits (briefly, in a bounded queue) until the odometry covering its stamp is in,
// because sweeps usually arrive a little before the odometry message that brackets them,
// and is then pushed with its interpolated distance. Both drivers feed this one class, so
// a bag gives the same outputs live and offline.
#pragma once

#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "edenet_localization/core/odometry_check.hpp"
#include "edenet_localization/core/pose_history.hpp"
#include "edenet_localization/core/travelled_distance.hpp"
#include "edenet_localization/geo/gps_fix.hpp"
#include "edenet_localization/localize/localizer.hpp"

namespace edenet {

enum class FixUse { kUsed, kNoFix, kOutsideZone };

class LocalizerInput {
 public:
  /// What became of one sweep: its push result, the estimate when the window produced
  /// one, and how long the push took (preprocessing, descriptor, search, filter).
  struct Pushed {
    const Sweep& sweep;
    const PushResult& result;
    const LocalizerOutput* output;  ///< null: no new estimate
    double push_ms;
  };
  using Sink = std::function<void(const Pushed& pushed)>;
  /// Sweeps that wait at most this many at once (and at most odom_max_extrapolation_s).
  static constexpr size_t kMaxWaitingSweeps = 256;

  /// Drives `localizer` (not owned, outlives this).
  explicit LocalizerInput(Localizer* localizer);

  /// An odometry pose; may release waiting sweeps into `sink`. A refused sample (fault)
  /// changes nothing; *restarted (optional) says the stamp went backwards (a looped bag).
  OdometryFault addOdometry(const PlanarPose& odom, const Sink& sink, bool* restarted = nullptr);
  /// A GPS fix: used by the following sweeps when gps_prior is enabled.
  FixUse addFix(const geo::GpsFix& fix);
  /// A sweep: pushed now, or once the odometry covering it arrives (distance mode), if
  /// the newest odometry is at most odom_max_extrapolation_s older than the sweep.
  void addSweep(const Sweep& sweep, const Sink& sink);
  /// An operator's initial pose of the vehicle at `stamp` (Localizer::setInitialPose; `yaw`
  /// NaN when not given), with the travelled
  /// distance at that stamp; a stamp outside the odometry history (rviz stamps with the
  /// wall clock) means now: the newest distance, 0 before any odometry. Empty when applied.
  std::string setInitialPose(double stamp, double easting, double northing, double yaw, double sigma_m);
  /// End of input: every waiting sweep is pushed with the distance there is.
  void flush(const Sink& sink);

  /// Odometry pose at `stamp` (the nearest end outside the history); false before any.
  bool odometryPoseAt(double stamp, PlanarPose* pose) const { return odom_poses_.atOrNearest(stamp, pose); }
  size_t waitingSweeps() const { return waiting_.size(); }

 private:
  void push(const Sweep& sweep, const Sink& sink);
  void release(bool all, const Sink& sink);
  bool covered(double stamp) const { return !travelled_.empty() && stamp <= travelled_.newestStamp(); }

  Localizer* localizer_;
  double max_wait_s_;
  TravelledDistance travelled_;
  PoseHistory odom_poses_;
  std::deque<Sweep> waiting_;
  std::vector<Sweep> spare_;  // buffers of released sweeps, reused (no allocation per sweep)
  struct Fix {
    double stamp, easting, northing, sigma;
  };
  std::deque<Fix> fixes_;  // usable fixes, oldest first
  LocalizerOutput output_;
};

}  // namespace edenet
