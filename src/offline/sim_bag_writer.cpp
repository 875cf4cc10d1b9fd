#include "edenet_localization/offline/sim_bag_writer.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <sys/stat.h>
#include <unistd.h>

#include "edenet_localization/offline/atomic_bag.hpp"
#include "edenet_localization/ros/conversions.hpp"
#include "edenet_localization/ros/mounting_lookup.hpp"
#include "edenet_localization/util/atomic_file.hpp"

namespace edenet::offline {

using node::toMsg;

namespace {

void yawQuaternion(double yaw, geometry_msgs::Quaternion* q) {
  q->x = q->y = 0.0;
  q->z = std::sin(0.5 * yaw);
  q->w = std::cos(0.5 * yaw);
}

// Message builders shared by both sinks.
struct Messages {
  explicit Messages(const SimTopics& t) : t(t) {}
  const SimTopics& t;
  geometry_msgs::PoseStamped truth(const edenet::sim::SimStep& s, const ros::Time& stamp) const {
    geometry_msgs::PoseStamped m;
    m.header.stamp = stamp;
    m.header.frame_id = t.utm_frame;
    m.pose.position.x = s.base.x;  // the vehicle's UTM easting (zone in /sim/info)
    m.pose.position.y = s.base.y;  // UTM northing
    m.pose.position.z = 0.0;
    yawQuaternion(s.base.yaw, &m.pose.orientation);
    return m;
  }
  tf2_msgs::TFMessage mounting(const ros::Time& stamp) const {
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(edenet::node::mountingTransform(t.mount, t.base_frame, t.gpr_frame, stamp));
    return tf;
  }
  sensor_msgs::NavSatFix fix(const edenet::sim::GpsFix& f, const ros::Time& stamp) const {
    sensor_msgs::NavSatFix m;
    m.header.stamp = stamp;
    m.header.frame_id = t.gps_frame;
    m.status.status = f.rtk ? sensor_msgs::NavSatStatus::STATUS_GBAS_FIX : sensor_msgs::NavSatStatus::STATUS_FIX;
    m.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
    m.latitude = f.ll.lat_deg;
    m.longitude = f.ll.lon_deg;
    m.altitude = f.altitude;
    const double v = f.sigma_m * f.sigma_m;
    m.position_covariance = {v, 0, 0, 0, v, 0, 0, 0, 2.25 * v};
    m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
    return m;
  }
  nav_msgs::Odometry odom(const edenet::sim::OdomSample& o, const ros::Time& stamp) const {
    nav_msgs::Odometry m;
    m.header.stamp = stamp;
    m.header.frame_id = t.odom_frame;
    m.child_frame_id = t.base_frame;
    m.pose.pose.position.x = o.x;
    m.pose.pose.position.y = o.y;
    yawQuaternion(o.yaw, &m.pose.pose.orientation);
    m.twist.twist.linear.x = o.speed;
    m.twist.twist.angular.z = o.yaw_rate;
    // Drift grows without bound: the pose covariance says "relative only".
    m.pose.covariance[0] = m.pose.covariance[7] = 1.0;
    m.pose.covariance[35] = 0.01;
    m.twist.covariance[0] = 0.01 * 0.01 * o.speed * o.speed + 1e-4;
    m.twist.covariance[35] = 1e-4;
    return m;
  }
};

class BagSink : public SimSink {
 public:
  BagSink(const std::string& path, const SimTopics& t) : t_(t), msgs_(t_), bag_(path) {}
  void info(double stamp, const std::string& yaml) override {
    std_msgs::String m;
    m.data = yaml;
    bag_.write(t_.info, ros::Time(stamp), m);
    bag_.writeLatched(t_.tf_static, ros::Time(stamp), msgs_.mounting(ros::Time(stamp)));
  }
  void step(const edenet::sim::SimStep& s) override {
    const ros::Time stamp(s.stamp);
    bag_.write(t_.truth, stamp, msgs_.truth(s, stamp));
    if (!s.dropped) bag_.write(t_.scan, stamp, *edenet::node::toMsg(s.sweep, t_.gpr_frame));
    for (const auto& f : s.gps) bag_.write(t_.fix, ros::Time(f.stamp), msgs_.fix(f, ros::Time(f.stamp)));
    for (const auto& o : s.odom) bag_.write(t_.odom, ros::Time(o.stamp), msgs_.odom(o, ros::Time(o.stamp)));
  }
  void finish() override { bag_.commit(); }

 private:
  SimTopics t_;
  Messages msgs_;
  edenet::offline::AtomicBag bag_;  // uncompressed, fixed chunks: the same run gives the same bytes
};

class LiveSink : public SimSink {
 public:
  explicit LiveSink(const SimTopics& t) : t_(t), msgs_(t_) {
    ros::NodeHandle nh;
    scan_ = nh.advertise<edenet_localization::GprScan>(t_.scan, 200);
    fix_ = nh.advertise<sensor_msgs::NavSatFix>(t_.fix, 50);
    odom_ = nh.advertise<nav_msgs::Odometry>(t_.odom, 100);
    truth_ = nh.advertise<geometry_msgs::PoseStamped>(t_.truth, 200);
    info_ = nh.advertise<std_msgs::String>(t_.info, 1, true);
    tf_static_ = nh.advertise<tf2_msgs::TFMessage>(t_.tf_static, 1, true);  // as tf2_ros's static broadcaster
  }
  void info(double stamp, const std::string& yaml) override {
    sim0_ = stamp;
    wall0_ = ros::Time::now();
    std_msgs::String m;
    m.data = yaml;
    info_.publish(m);
    tf_static_.publish(msgs_.mounting(wall0_));
  }
  void step(const edenet::sim::SimStep& s) override {
    // Live stamps: wall time at the start + simulation time (the demo's clock).
    const ros::Time stamp = wall0_ + ros::Duration(s.stamp - sim0_);
    ros::Time::sleepUntil(stamp);
    if (!ros::ok()) throw std::runtime_error("ROS shut down");
    truth_.publish(msgs_.truth(s, stamp));
    if (!s.dropped) {
      edenet_localization::GprScanPtr scan = edenet::node::toMsg(s.sweep, t_.gpr_frame);
      scan->header.stamp = stamp;
      scan_.publish(scan);  // zero copy inside a nodelet manager: not touched again
    }
    for (const auto& f : s.gps) fix_.publish(msgs_.fix(f, wall0_ + ros::Duration(f.stamp - sim0_)));
    for (const auto& o : s.odom) odom_.publish(msgs_.odom(o, wall0_ + ros::Duration(o.stamp - sim0_)));
  }
  void finish() override {}

 private:
  SimTopics t_;
  Messages msgs_;
  ros::Publisher scan_, fix_, odom_, truth_, info_, tf_static_;
  double sim0_ = 0;
  ros::Time wall0_;
};

}  // namespace

std::unique_ptr<SimSink> makeBagSink(const std::string& path, const SimTopics& topics) {
  return std::make_unique<BagSink>(path, topics);
}
std::unique_ptr<SimSink> makeLiveSink(const SimTopics& topics) { return std::make_unique<LiveSink>(topics); }

void writeWorldCsv(const edenet::sim::World& w, const std::string& path) {
  edenet::AtomicTextFile file(path);
  std::ostream& out = file.stream();
  char line[512];
  std::snprintf(line, sizeof line, "# utm_zone=%d%s world_seed=%llu\n", w.utmZone(), w.utmNorth() ? "N" : "S",
                static_cast<unsigned long long>(w.config().seed));
  out << line << "kind,id,type,easting,northing,easting_b,northing_b,lat,lon,depth_m,radius_m,metal,eps_r\n";
  for (size_t i = 0; i < w.route().vertices().size(); ++i) {
    const auto& p = w.route().vertices()[i];
    const auto ll = w.latLon(p);
    std::snprintf(line, sizeof line, "route,%zu,vertex,%.3f,%.3f,,,%.9f,%.9f,,,,\n", i, p.x, p.y, ll.lat_deg,
                  ll.lon_deg);
    out << line;
  }
  for (const auto& sc : w.scatterers()) {
    const auto ll = w.latLon(sc.a);
    std::snprintf(line, sizeof line, "scatterer,%d,%s,%.3f,%.3f,%.3f,%.3f,%.9f,%.9f,%.3f,%.3f,%d,%.2f\n", sc.id,
                  sc.type.c_str(), sc.a.x, sc.a.y, sc.b.x, sc.b.y, ll.lat_deg, ll.lon_deg, sc.depth_m, sc.radius_m,
                  sc.metal ? 1 : 0, sc.eps_r);
    out << line;
  }
  file.commit();
}

}  // namespace edenet::offline
