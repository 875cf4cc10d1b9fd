// Recording <-> rosbag, shared by import_gpr, export_gpr and their tests. The only
// file of the importers that knows ROS types (besides the two mains).
#pragma once

#include <string>

#include "edenet_localization/io/recording.hpp"

namespace edenet::offline {

/// Topics written by import_gpr (documented in docs/importers.md).
constexpr char kScanTopic[] = "/gpr/scan";               // edenet_localization/GprScan
constexpr char kFixTopic[] = "/gps/fix";                 // sensor_msgs/NavSatFix (geodetic)
constexpr char kPoseTopic[] = "/ground_truth/pose";      // geometry_msgs/PoseStamped (projected, local)
constexpr char kOdomTopic[] = "/odom";                   // nav_msgs/Odometry (travelled distance in x)
constexpr char kInfoTopic[] = "/gpr/import_info";        // std_msgs/String, one "key: value" per line

/// Frame of the pose topic: "utm" for UTM, "map" for any other projected or local frame.
std::string poseFrame(const edenet::io::GprRecording& rec);

/// Writes `rec` to `path` through a temporary file beside it that is renamed at the end;
/// on any failure the temporary is removed and `path` is untouched. Throws on failure.
void writeRecordingBag(const std::string& path, const edenet::io::GprRecording& rec, const std::string& frame_id);

/// Reads the topics above back: sweeps from /gpr/scan; a fix or pose whose stamp equals a
/// sweep's becomes that sweep's position. Throws std::runtime_error when the bag has no scans.
edenet::io::GprRecording readRecordingBag(const std::string& path);

}  // namespace edenet::offline
