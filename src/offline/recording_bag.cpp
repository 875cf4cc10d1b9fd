#include "edenet_localization/offline/recording_bag.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "edenet_localization/offline/atomic_bag.hpp"
#include "edenet_localization/ros/conversions.hpp"
#include "edenet_localization/ros/mounting_lookup.hpp"

namespace edenet::offline {

using node::fromMsg;
using node::toMsg;

using edenet::io::GprRecording;
using edenet::io::PositionKind;
using edenet::io::TracePosition;

std::string poseFrame(const GprRecording& rec) { return rec.crs == "UTM" ? "utm" : "map"; }

namespace {
std::string infoText(const GprRecording& rec) {
  std::string text = "position_kind: " + std::string(positionKindName(rec.position_kind)) + "\ncrs: " + rec.crs + "\n";
  for (const auto& [k, v] : rec.metadata) text += k + ": " + v + "\n";
  return text;
}

void writeAll(edenet::offline::AtomicBag& bag, const GprRecording& rec, const std::string& frame_id) {
  std_msgs::String info;
  info.data = infoText(rec);
  bag.write(kInfoTopic, ros::Time(rec.sweeps.front().stamp), info);
  // A recording's positions are the antenna's own: the vehicle frame is the array's
  // (identity mounting), said on /tf_static so the frames of the bag are connected.
  const ros::Time first(rec.sweeps.front().stamp);
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(edenet::node::mountingTransform({}, "base_link", frame_id, first));
  if (frame_id != "base_link") bag.writeLatched("/tf_static", first, tf);
  for (size_t i = 0; i < rec.sweeps.size(); ++i) {
    const auto msg = edenet::node::toMsg(rec.sweeps[i], frame_id);
    bag.write(kScanTopic, msg->header.stamp, *msg);
    if (rec.positions.empty() || !rec.positions[i].valid) continue;
    const TracePosition& p = rec.positions[i];
    if (rec.position_kind == PositionKind::kGeodetic) {
      sensor_msgs::NavSatFix fix;
      fix.header.stamp = msg->header.stamp;
      fix.header.frame_id = frame_id;
      fix.status.status = static_cast<int8_t>(p.fix_status);
      fix.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
      fix.latitude = p.x;
      fix.longitude = p.y;
      fix.altitude = p.z;  // NaN when the source had none (NavSatFix convention)
      fix.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
      bag.write(kFixTopic, fix.header.stamp, fix);
    } else {
      geometry_msgs::PoseStamped pose;
      pose.header.stamp = msg->header.stamp;
      pose.header.frame_id = poseFrame(rec);
      pose.pose.position.x = p.x;
      pose.pose.position.y = p.y;
      pose.pose.position.z = p.z;
      const double yaw = std::isfinite(p.yaw) ? p.yaw : 0.0;  // identity where unknown
      pose.pose.orientation.z = std::sin(yaw / 2.0);
      pose.pose.orientation.w = std::cos(yaw / 2.0);
      bag.write(kPoseTopic, pose.header.stamp, pose);
    }
  }
  for (const auto& o : rec.odometry) {
    if (!(o.stamp >= 1e-3)) continue;  // rosbag refuses time 0; such a row predates the run
    nav_msgs::Odometry odom;
    odom.header.stamp = ros::Time(o.stamp);
    odom.header.frame_id = "odom";
    odom.child_frame_id = "base_link";
    odom.pose.pose.position.x = o.distance_m;
    odom.pose.pose.orientation.w = 1.0;
    bag.write(kOdomTopic, odom.header.stamp, odom);
  }
}
}  // namespace

void writeRecordingBag(const std::string& path, const GprRecording& rec, const std::string& frame_id) {
  if (rec.sweeps.empty()) throw std::runtime_error(path + ": no sweeps to write");
  edenet::offline::AtomicBag bag(path);
  writeAll(bag, rec, frame_id);
  bag.commit();
}

GprRecording readRecordingBag(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  GprRecording rec;
  std::map<double, TracePosition> geo, metric;
  std::string pose_frame;
  rosbag::View view(bag, rosbag::TopicQuery({kScanTopic, kFixTopic, kPoseTopic, kInfoTopic}));
  for (const rosbag::MessageInstance& m : view) {
    if (const auto scan = m.instantiate<edenet_localization::GprScan>()) {
      edenet::Sweep s;
      edenet::node::fromMsg(*scan, &s);
      rec.sweeps.push_back(std::move(s));
    } else if (const auto fix = m.instantiate<sensor_msgs::NavSatFix>()) {
      TracePosition p;
      p.valid = true, p.x = fix->latitude, p.y = fix->longitude, p.z = fix->altitude, p.fix_status = fix->status.status;
      geo[fix->header.stamp.toSec()] = p;
    } else if (const auto pose = m.instantiate<geometry_msgs::PoseStamped>()) {
      TracePosition p;
      p.valid = true, p.x = pose->pose.position.x, p.y = pose->pose.position.y, p.z = pose->pose.position.z;
      p.yaw = 2.0 * std::atan2(pose->pose.orientation.z, pose->pose.orientation.w);
      metric[pose->header.stamp.toSec()] = p;
      pose_frame = pose->header.frame_id;
    } else if (const auto info = m.instantiate<std_msgs::String>()) {
      size_t b = 0;
      while (b < info->data.size()) {
        size_t e = info->data.find('\n', b);
        if (e == std::string::npos) e = info->data.size();
        const std::string line = info->data.substr(b, e - b);
        const size_t colon = line.find(": ");
        if (colon != std::string::npos) rec.metadata[line.substr(0, colon)] = line.substr(colon + 2);
        b = e + 1;
      }
    }
  }
  bag.close();
  if (rec.sweeps.empty()) throw std::runtime_error(path + ": no " + std::string(kScanTopic) + " messages");
  rec.crs = rec.metadata.count("crs") ? rec.metadata["crs"] : "";
  rec.metadata.erase("crs");
  rec.metadata.erase("position_kind");
  const auto& source = !geo.empty() ? geo : metric;
  if (!source.empty()) {
    const bool local = rec.crs.rfind("local", 0) == 0;
    rec.position_kind = !geo.empty() ? PositionKind::kGeodetic : local ? PositionKind::kLocal : PositionKind::kProjected;
    for (const edenet::Sweep& s : rec.sweeps) {
      // Exact match: import_gpr stamps a position with its sweep's own ros::Time.
      const auto it = source.find(ros::Time(s.stamp).toSec());
      rec.positions.push_back(it == source.end() ? TracePosition{} : it->second);
    }
  }
  return rec;
}

}  // namespace edenet::offline
