#include "edenet_localization/ros/survey_bag.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>

#include <algorithm>
#include <cmath>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/geo/utm.hpp"
#include "edenet_localization/ros/conversions.hpp"

namespace edenet_ros {

namespace {

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// Index of the last sample at or before t in a sorted stamp vector, or -1.
template <typename Stamp>
long before(const std::vector<Stamp>& v, double t, double (*stampOf)(const Stamp&)) {
  auto it = std::upper_bound(v.begin(), v.end(), t, [stampOf](double a, const Stamp& s) { return a < stampOf(s); });
  return static_cast<long>(it - v.begin()) - 1;
}

double plain(const double& t) { return t; }
double poseStamp(const TimedPose& p) { return p.stamp; }

// The fix in UTM zone `zone` (forced) and hemisphere `north`: GeographicLib projects into
// any zone while the easting stays within its limits (about 9 deg of longitude from the
// central meridian at mid latitudes); the hemisphere only moves the false northing.
edenet::geo::Utm projectInto(const sensor_msgs::NavSatFix& f, int zone, bool north, const std::string& path) {
  edenet::geo::Utm u;
  try {
    u = edenet::geo::toUtm({f.latitude, f.longitude}, zone);
  } catch (const std::exception& e) {
    throw SurveyBagError("bag " + path + ": fix at lat " + std::to_string(f.latitude) + ", lon " +
                         std::to_string(f.longitude) + " lies too far outside UTM zone " + std::to_string(zone) +
                         " to project into it: " + e.what());
  }
  if (u.north != north) u.northing += north ? -1e7 : 1e7;  // southern false northing 10 000 km
  u.north = north;
  return u;
}

}  // namespace

SurveyBag::SurveyBag(const std::string& path, const SurveyTopics& topics, const UtmZone& zone)
    : path_(path), topics_(topics), utm_zone_(zone.zone), utm_north_(zone.north) {
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path + ": cannot be opened: " + e.what());
  }
  try {
    rosbag::View scans(bag, rosbag::TopicQuery(topics.scan));
    scan_count_ = scans.size();
    for (const rosbag::ConnectionInfo* c : scans.getConnections()) {
      if (c->datatype != "edenet_localization/GprScan") {
        throw SurveyBagError("bag " + path + ": topic " + topics.scan + " carries " + c->datatype +
                             ", not edenet_localization/GprScan");
      }
    }
    if (scan_count_ == 0) throw SurveyBagError("bag " + path + ": no messages on " + topics.scan);

    double last_x = 0, last_y = 0, distance = 0;
    std::vector<std::string> small;
    if (!topics.odom.empty()) small.push_back(topics.odom);
    if (!topics.pose.empty()) small.push_back(topics.pose);
    if (!topics.fix.empty()) small.push_back(topics.fix);
    std::vector<TimedPose> from_gps;
    rosbag::View view(bag, rosbag::TopicQuery(small));
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == topics.odom) {
        const auto o = m.instantiate<nav_msgs::Odometry>();
        if (!o) throw SurveyBagError("bag " + path + ": " + topics.odom + " is not nav_msgs/Odometry");
        const double t = o->header.stamp.toSec(), x = o->pose.pose.position.x, y = o->pose.pose.position.y;
        if (!odom_t_.empty() && t <= odom_t_.back()) continue;  // out of order: skip, do not go back
        if (!odom_t_.empty()) distance += std::hypot(x - last_x, y - last_y);
        odom_t_.push_back(t);
        odom_.push_back(distance);
        last_x = x;
        last_y = y;
      } else if (m.getTopic() == topics.fix) {
        const auto f = m.instantiate<sensor_msgs::NavSatFix>();
        if (!f) throw SurveyBagError("bag " + path + ": " + topics.fix + " is not sensor_msgs/NavSatFix");
        const double t = f->header.stamp.toSec();
        if (f->status.status < sensor_msgs::NavSatStatus::STATUS_FIX || !std::isfinite(f->latitude) ||
            !std::isfinite(f->longitude) || (!from_gps.empty() && t <= from_gps.back().stamp)) {
          ++fixes_skipped_;
          continue;
        }
        const int standard = edenet::geo::standardZone({f->latitude, f->longitude});
        const bool north = f->latitude >= 0.0;
        if (utm_zone_ == 0) {
          utm_zone_ = standard;
          utm_north_ = north;
        }
        if (standard != utm_zone_ || north != utm_north_) ++fixes_outside_zone_;
        const edenet::geo::Utm u = projectInto(*f, utm_zone_, utm_north_, path);
        from_gps.push_back({t, u.easting, u.northing, 0.0});
      } else {
        const auto p = m.instantiate<geometry_msgs::PoseStamped>();
        if (!p) throw SurveyBagError("bag " + path + ": " + topics.pose + " is not geometry_msgs/PoseStamped");
        const double t = p->header.stamp.toSec();
        if (!poses_.empty() && t <= poses_.back().stamp) continue;
        pose_frame_ = p->header.frame_id;
        poses_.push_back({t, p->pose.position.x, p->pose.position.y, yawOf(p->pose.orientation)});
      }
    }
    if (poses_.empty() && from_gps.size() >= 2) {
      // Heading from the direction of travel between neighbouring fixes.
      for (size_t i = 0; i < from_gps.size(); ++i) {
        const TimedPose& a = from_gps[i == 0 ? 0 : i - 1];
        const TimedPose& b = from_gps[i + 1 < from_gps.size() ? i + 1 : i];
        from_gps[i].yaw = std::atan2(b.y - a.y, b.x - a.x);
      }
      poses_ = std::move(from_gps);
      pose_frame_ = "utm_" + std::to_string(utm_zone_) + (utm_north_ ? "N" : "S");
    } else {
      utm_zone_ = 0;
    }
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path + ": unreadable (truncated?): " + e.what());
  }
}

bool SurveyBag::distanceAt(double stamp, double* distance) const {
  const long i = before(odom_t_, stamp, plain);
  if (i < 0 || i + 1 >= static_cast<long>(odom_t_.size())) {
    if (i >= 0 && odom_t_[i] == stamp) return *distance = odom_[i], true;
    return false;
  }
  const double w = (stamp - odom_t_[i]) / (odom_t_[i + 1] - odom_t_[i]);
  *distance = odom_[i] + w * (odom_[i + 1] - odom_[i]);
  return true;
}

bool SurveyBag::poseAt(double stamp, TimedPose* pose, double max_gap_s) const {
  const long i = before(poses_, stamp, poseStamp);
  if (i < 0) return false;
  if (i + 1 >= static_cast<long>(poses_.size())) {
    if (poses_[i].stamp != stamp) return false;
    *pose = poses_[i];
    return true;
  }
  const TimedPose& a = poses_[i];
  if (a.stamp == stamp) {  // measured at this very stamp: no interpolation, so no gap limit
    *pose = a;
    return true;
  }
  const TimedPose& b = poses_[i + 1];
  if (b.stamp - a.stamp > max_gap_s) return false;
  const double w = (stamp - a.stamp) / (b.stamp - a.stamp);
  pose->stamp = stamp;
  pose->x = a.x + w * (b.x - a.x);
  pose->y = a.y + w * (b.y - a.y);
  pose->yaw = std::atan2((1 - w) * std::sin(a.yaw) + w * std::sin(b.yaw), (1 - w) * std::cos(a.yaw) + w * std::cos(b.yaw));
  return true;
}

void SurveyBag::forEachSweep(const std::function<bool(const edenet::Sweep&)>& fn) const {
  rosbag::Bag bag;
  try {
    bag.open(path_, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(topics_.scan));
    edenet::Sweep sweep;
    for (const rosbag::MessageInstance& m : view) {
      const auto msg = m.instantiate<edenet_localization::GprScan>();
      if (!msg) continue;  // type checked at open
      fromMsg(*msg, &sweep);
      if (!fn(sweep)) return;
    }
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path_ + ": unreadable while streaming scans (truncated?): " + e.what());
  }
}

}  // namespace edenet_ros
