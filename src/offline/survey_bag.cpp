#include "edenet_localization/offline/survey_bag.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include <tf2/utils.h>

#include <cmath>
#include <stdexcept>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/geo/utm.hpp"
#include "edenet_localization/ros/conversions.hpp"
#include "edenet_localization/ros/mounting_lookup.hpp"

namespace edenet::offline {

using node::fromMsg;


SurveyBag::SurveyBag(const std::string& path, const SurveyTopics& topics, const UtmZone& zone)
    : path_(path),
      topics_(topics),
      static_tf_(std::make_unique<tf2::BufferCore>()),
      utm_zone_(zone.zone),
      utm_north_(zone.north) {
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
    if (const auto first = scans.begin()->instantiate<edenet_localization::GprScan>()) {
      sensor_frame_ = first->header.frame_id;
    }
    if (!topics.tf_static.empty()) {
      rosbag::View tf(bag, rosbag::TopicQuery(topics.tf_static));
      for (const rosbag::MessageInstance& m : tf) {
        const auto msg = m.instantiate<tf2_msgs::TFMessage>();
        if (!msg) throw SurveyBagError("bag " + path + ": " + topics.tf_static + " is not tf2_msgs/TFMessage");
        for (const geometry_msgs::TransformStamped& t : msg->transforms) {
          static_tf_->setTransform(t, "bag " + path, /*is_static=*/true);  // a malformed one is refused with a console error
        }
      }
    }

    std::vector<std::string> small;
    if (!topics.odom.empty()) small.push_back(topics.odom);
    if (!topics.pose.empty()) small.push_back(topics.pose);
    if (!topics.fix.empty()) small.push_back(topics.fix);
    std::vector<edenet::PlanarPose> from_gps;
    rosbag::View view(bag, rosbag::TopicQuery(small));
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == topics.odom) {
        const auto o = m.instantiate<nav_msgs::Odometry>();
        if (!o) throw SurveyBagError("bag " + path + ": " + topics.odom + " is not nav_msgs/Odometry");
        const edenet::PlanarPose p = fromMsg(*o);
        if (!odom_.empty() && p.stamp <= odom_.newestStamp()) continue;  // out of order: skip, do not go back
        if (odom_.add(p.stamp, p.x, p.y) == edenet::TravelledDistance::Added::kAppended) ++odom_samples_;
      } else if (m.getTopic() == topics.fix) {
        const auto f = m.instantiate<sensor_msgs::NavSatFix>();
        if (!f) throw SurveyBagError("bag " + path + ": " + topics.fix + " is not sensor_msgs/NavSatFix");
        const edenet::geo::GpsFix fix = fromMsg(*f);
        const double t = fix.stamp;
        if (!edenet::geo::usable(fix) || (!from_gps.empty() && t <= from_gps.back().stamp)) {
          ++fixes_skipped_;
          continue;
        }
        const int standard = edenet::geo::standardZone({fix.lat_deg, fix.lon_deg});
        const bool north = fix.lat_deg >= 0.0;
        if (utm_zone_ == 0) {
          utm_zone_ = standard;
          utm_north_ = north;
        }
        if (standard != utm_zone_ || north != utm_north_) ++fixes_outside_zone_;
        edenet::geo::Utm u;
        try {
          u = edenet::geo::toUtmIn({fix.lat_deg, fix.lon_deg}, utm_zone_, utm_north_);
        } catch (const std::runtime_error& e) {
          throw SurveyBagError("bag " + path + ": fix " + e.what());
        }
        from_gps.push_back({t, u.easting, u.northing, 0.0});
      } else {
        const auto p = m.instantiate<geometry_msgs::PoseStamped>();
        if (!p) throw SurveyBagError("bag " + path + ": " + topics.pose + " is not geometry_msgs/PoseStamped");
        const double t = p->header.stamp.toSec();
        if (poses_.add({t, p->pose.position.x, p->pose.position.y, tf2::getYaw(p->pose.orientation)})) {
          pose_frame_ = p->header.frame_id;
        }
      }
    }
    if (poses_.size() == 0 && from_gps.size() >= 2) {
      // Heading from the direction of travel between neighbouring fixes.
      for (size_t i = 0; i < from_gps.size(); ++i) {
        const edenet::PlanarPose& a = from_gps[i == 0 ? 0 : i - 1];
        const edenet::PlanarPose& b = from_gps[i + 1 < from_gps.size() ? i + 1 : i];
        from_gps[i].yaw = std::atan2(b.y - a.y, b.x - a.x);
      }
      for (const edenet::PlanarPose& p : from_gps) poses_.add(p);
      pose_frame_ = "utm_" + std::to_string(utm_zone_) + (utm_north_ ? "N" : "S");
    } else {
      utm_zone_ = 0;
    }
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path + ": unreadable (truncated?): " + e.what());
  }
}

SurveyBag::~SurveyBag() = default;

std::string SurveyBag::mounting(const std::string& base_frame, edenet::Mounting* out) const {
  *out = edenet::Mounting{};
  const std::string why = node::lookupMounting(*static_tf_, base_frame, sensor_frame_, out);
  return why.empty() ? why : "bag " + path_ + ": " + why + ": the array is taken to be at " + base_frame + "'s origin";
}

bool SurveyBag::sensorPoseAt(double stamp, const edenet::Mounting& mounting, edenet::PlanarPose* pose) const {
  edenet::PlanarPose base;
  if (!poseAt(stamp, &base)) return false;
  *pose = edenet::sensorPose(base, mounting);
  return true;
}

bool SurveyBag::distanceAt(double stamp, double* distance) const { return odom_.at(stamp, distance); }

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

void SurveyBag::forEachSweepReversed(const std::function<bool(const edenet::Sweep&)>& fn) const {
  const ros::Duration block(5.0);  // ~20 MB of an 11-channel array at 126 Hz
  rosbag::Bag bag;
  try {
    bag.open(path_, rosbag::bagmode::Read);
    rosbag::View all(bag, rosbag::TopicQuery(topics_.scan));
    const ros::Time begin = all.getBeginTime();
    std::vector<edenet::Sweep> sweeps;
    for (ros::Time hi = all.getEndTime();;) {
      const ros::Time lo = hi - begin > block ? hi - block : begin;
      // A view holds [lo, hi]: a message at lo belongs to the next (older) block, unless
      // this is the oldest one.
      rosbag::View view(bag, rosbag::TopicQuery(topics_.scan), lo, hi);
      sweeps.clear();
      for (const rosbag::MessageInstance& m : view) {
        if (m.getTime() == lo && lo != begin) continue;
        const auto msg = m.instantiate<edenet_localization::GprScan>();
        if (!msg) continue;  // type checked at open
        sweeps.emplace_back();
        fromMsg(*msg, &sweeps.back());
      }
      for (auto it = sweeps.rbegin(); it != sweeps.rend(); ++it) {
        if (!fn(*it)) return;
      }
      if (lo == begin) return;
      hi = lo;
    }
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path_ + ": unreadable while streaming scans (truncated?): " + e.what());
  }
}

void SurveyBag::forEachMessage(const SurveyVisitor& visit) const {
  std::vector<std::string> topics;
  if (visit.sweep) topics.push_back(topics_.scan);
  if (visit.odometry && !topics_.odom.empty()) topics.push_back(topics_.odom);
  if (visit.fix && !topics_.fix.empty()) topics.push_back(topics_.fix);
  rosbag::Bag bag;
  try {
    bag.open(path_, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    edenet::Sweep sweep;
    for (const rosbag::MessageInstance& m : view) {  // types checked at open
      if (m.getTopic() == topics_.scan) {
        if (const auto msg = m.instantiate<edenet_localization::GprScan>()) {
          fromMsg(*msg, &sweep);
          visit.sweep(sweep);
        }
      } else if (m.getTopic() == topics_.odom) {
        if (const auto msg = m.instantiate<nav_msgs::Odometry>()) visit.odometry(fromMsg(*msg));
      } else if (const auto msg = m.instantiate<sensor_msgs::NavSatFix>()) {
        visit.fix(fromMsg(*msg));
      }
    }
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path_ + ": unreadable while streaming (truncated?): " + e.what());
  }
}

}  // namespace edenet::offline
