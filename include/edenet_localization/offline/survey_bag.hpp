// A recorded survey read straight from its rosbag(s) (no playback, no master): the
// small streams (odometry, metric poses, GPS fixes) are loaded first, then the sweeps
// are streamed in time order, each with the travelled distance and pose at its stamp.
// Poses come from the metric pose topic when the bag has one; otherwise from the GPS
// fixes, projected to UTM (GeographicLib) in one zone for the whole bag: the caller's
// (a map's zone is fixed by its first bag) or that of the bag's first usable fix. A run
// that crosses a zone boundary thus stays in one metric frame (transverse Mercator is
// accurate well past a zone's edge); the fixes outside the zone are counted. Fixes
// without a fix are skipped and counted; headings from the direction of travel. The
// poses are the vehicle's (base frame); the array's mounting on it comes from the bag's
// /tf_static (mounting()), and sensorPoseAt() gives the ground place the array saw.
// Shared by every offline tool: window export for training, map building, evaluation.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <limits>

#include "edenet_localization/core/mounting.hpp"
#include "edenet_localization/core/pose_history.hpp"
#include "edenet_localization/core/sweep.hpp"
#include "edenet_localization/core/travelled_distance.hpp"
#include "edenet_localization/geo/gps_fix.hpp"

namespace tf2 {
class BufferCore;
}

namespace edenet::offline {

/// Topics of a survey bag; an empty name means "not used".
struct SurveyTopics {
  std::string scan = "/gpr/scan";            ///< edenet_localization/GprScan
  std::string odom = "/odom";                ///< nav_msgs/Odometry: travelled distance
  std::string pose = "/ground_truth/pose";   ///< geometry_msgs/PoseStamped in a metric frame
  std::string fix = "/gps/fix";              ///< sensor_msgs/NavSatFix: used when there is no pose topic
  std::string tf_static = "/tf_static";      ///< tf2_msgs/TFMessage: the array's mounting
};

class SurveyBagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The UTM zone GPS fixes are projected into; zone 0: that of the bag's first usable fix.
struct UtmZone {
  int zone = 0;  ///< 1..60
  bool north = true;
};

/// What forEachMessage() hands over, message by message; an empty function skips the topic.
struct SurveyVisitor {
  std::function<void(const edenet::Sweep&)> sweep;
  std::function<void(const edenet::PlanarPose&)> odometry;
  std::function<void(const edenet::geo::GpsFix&)> fix;
};

class SurveyBag {
 public:
  /// Opens `path` and loads odometry and poses. Throws SurveyBagError naming the bag and
  /// the problem (unreadable, no scans on the topic, wrong message type, a fix too far
  /// from `zone` to project into it).
  SurveyBag(const std::string& path, const SurveyTopics& topics, const UtmZone& zone = {});
  ~SurveyBag();
  SurveyBag(const SurveyBag&) = delete;
  SurveyBag& operator=(const SurveyBag&) = delete;

  const std::string& path() const { return path_; }
  size_t scanCount() const { return scan_count_; }
  bool hasOdometry() const { return odom_samples_ >= 2; }
  /// "utm" style frame of the poses: the pose topic's frame_id, or "utm_<zone><N|S>" from GPS.
  const std::string& poseFrame() const { return pose_frame_; }
  int utmZone() const { return utm_zone_; }             ///< 0 unless the poses came from GPS
  bool utmNorth() const { return utm_north_; }
  size_t fixesSkipped() const { return fixes_skipped_; }  ///< GPS fixes without a usable fix
  /// Usable fixes whose standard UTM zone (or hemisphere) is not the one they were projected into.
  size_t fixesOutsideZone() const { return fixes_outside_zone_; }

  /// Travelled distance at `stamp` (m, from odometry), interpolated; false outside.
  bool distanceAt(double stamp, double* distance) const;
  /// Pose at `stamp`, interpolated; false outside or across a gap of more than
  /// `max_gap_s` between pose samples.
  bool poseAt(double stamp, edenet::PlanarPose* pose, double max_gap_s = 1.0) const {
    return poses_.at(stamp, pose, max_gap_s);
  }
  /// The array frame (the first scan's frame_id).
  const std::string& sensorFrame() const { return sensor_frame_; }
  /// The array's mounting on `base_frame` from the bag's static tf. Empty when found (or
  /// the array frame is the base frame); otherwise why not, and *out is the identity:
  /// the array is taken to be at the base's origin.
  std::string mounting(const std::string& base_frame, edenet::Mounting* out) const;
  /// Where the array was at `stamp`: poseAt() composed with `mounting`.
  bool sensorPoseAt(double stamp, const edenet::Mounting& mounting, edenet::PlanarPose* pose) const;

  /// Streams every scan in time order; `fn` returns false to stop early.
  void forEachSweep(const std::function<bool(const edenet::Sweep&)>& fn) const;
  /// Streams every scan newest first, as recorded (stamps and channels untouched; see
  /// pushSurvey's reverse pass). Reads the bag in blocks of record time from its end, so
  /// memory stays bounded by one block.
  void forEachSweepReversed(const std::function<bool(const edenet::Sweep&)>& fn) const;
  /// Streams the scans, odometry and fixes in the bag's order (record time: the order
  /// `rosbag play` publishes them in), as the node would receive them.
  void forEachMessage(const SurveyVisitor& visit) const;

 private:
  std::string path_;
  SurveyTopics topics_;
  size_t scan_count_ = 0;
  edenet::TravelledDistance odom_{std::numeric_limits<double>::infinity(), 0.0};  // all of it, no extrapolation
  size_t odom_samples_ = 0;
  edenet::PoseHistory poses_;
  std::string pose_frame_;
  std::string sensor_frame_;
  std::unique_ptr<tf2::BufferCore> static_tf_;
  int utm_zone_ = 0;
  bool utm_north_ = true;
  size_t fixes_skipped_ = 0, fixes_outside_zone_ = 0;
};

}  // namespace edenet::offline
