// Test fixture shared by the localizer rostests: publishes GprScan (and odometry) on the
// localizer's real topics and watches what it reports on /diagnostics.
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "edenet_localization/GprScan.h"

namespace edenet::test {

using Status = diagnostic_msgs::DiagnosticStatus;

class LocalizerInput : public ::testing::Test {
 protected:
  void SetUp() override {
    pub_ = nh_.advertise<edenet_localization::GprScan>("gpr/scan", 500);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 500);
    sub_ = nh_.subscribe("/diagnostics", 50, &LocalizerInput::onDiagnostics, this);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    // Both connections first: odometry published before the odom link is up is lost, and
    // the sweeps it should bracket would be rejected for want of a travelled distance.
    while ((pub_.getNumSubscribers() == 0 || odom_pub_.getNumSubscribers() == 0) && ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    ASSERT_GT(pub_.getNumSubscribers(), 0u) << "localizer never subscribed to gpr/scan";
    ASSERT_GT(odom_pub_.getNumSubscribers(), 0u) << "localizer never subscribed to odom";
    stamp_ = ros::Time::now();
    // The array mounted off-centre, as a vehicle's URDF would say (latched /tf_static).
    geometry_msgs::TransformStamped mount;
    mount.header.stamp = stamp_;
    mount.header.frame_id = "base_link";
    mount.child_frame_id = "gpr_array";
    mount.transform.translation.x = kMountX;
    mount.transform.translation.y = kMountY;
    mount.transform.rotation.w = 1.0;
    static_tf_.sendTransform(mount);
  }
  static constexpr double kMountX = 0.4, kMountY = -0.1;

  void onDiagnostics(const diagnostic_msgs::DiagnosticArrayConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Status& s : msg->status) {
      const auto colon = s.name.find(": ");
      latest_[colon == std::string::npos ? s.name : s.name.substr(colon + 2)] = s;
    }
  }

  edenet_localization::GprScan goodScan() {
    edenet_localization::GprScan m;
    stamp_ += ros::Duration(1.0 / 126.0);
    m.header.stamp = stamp_;
    m.header.frame_id = frame_;
    m.channels = 11;
    m.samples = 369;
    m.sample_interval_ns = 0.1;
    m.channel_spacing_m = 0.075;
    m.data.resize(11 * 369);
    for (int c = 0; c < 11; ++c)
      for (int d = 0; d < 369; ++d)
        m.data[c * 369 + d] = static_cast<float>((d == 30 ? 100.0 : 0.0) + std::sin(0.3 * d + c + count_));
    ++count_;
    return m;
  }

  void publishOdom(const ros::Time& stamp, double x) {
    nav_msgs::Odometry o;
    o.header.stamp = stamp;
    o.header.frame_id = "odom";
    o.child_frame_id = "base_link";
    o.pose.pose.position.x = x;
    o.pose.pose.orientation.w = 1.0;
    odom_pub_.publish(o);
  }

  // Good sweeps, each (unless `with_odom` is false) with odometry one sweep ahead of it,
  // 0.05 m per sweep and half a spacing off the column grid: exactly one new column per
  // sweep at the shipped window_spacing_m, even when a sweep overtakes its odometry.
  void publishGood(int n, bool with_odom = true) {
    for (int i = 0; i < n; ++i) {
      edenet_localization::GprScan scan = goodScan();
      if (with_odom) {
        publishOdom(scan.header.stamp + ros::Duration(1.0 / 126.0), odomX(odom_steps_ + 1));
        if (!odom_started_) {
          publishOdom(scan.header.stamp, odomX(odom_steps_));
          ros::WallDuration(0.2).sleep();  // both samples in before the first sweep they bracket
          odom_started_ = true;
        }
        ++odom_steps_;
      }
      pub_.publish(scan);
      ros::WallDuration(0.004).sleep();
    }
  }
  static double odomX(int steps) { return 0.025 + 0.05 * steps; }
  // Odometry restarts at `stamp` (a looped bag): the next publishGood continues from it.
  // Two samples (stamp, stamp + one sweep) keep one column per sweep from there on.
  void restartOdom(const ros::Time& stamp) {
    publishOdom(stamp, odomX(++odom_steps_));
    publishOdom(stamp + ros::Duration(1.0 / 126.0), odomX(++odom_steps_));
    ros::WallDuration(0.1).sleep();  // let it arrive before the sweep it brackets
  }

  // Waits until status `name` satisfies `ok`; returns the last status seen.
  Status waitFor(const std::string& name, const std::function<bool(const Status&)>& ok, double timeout = 10.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    Status last;
    while (ros::WallTime::now() < deadline) {
      ros::spinOnce();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = latest_.find(name);
        if (it != latest_.end()) {
          last = it->second;
          if (ok(last)) return last;
        }
      }
      ros::WallDuration(0.02).sleep();
    }
    ADD_FAILURE() << "timed out waiting on diagnostic '" << name << "'; last: " << last.message;
    return last;
  }

  // Runs `publish` (a sweep, and odometry as it wants) until statuses `a` and `b` satisfy
  // their conditions or `timeout` s pass; returns the last of each seen.
  std::pair<Status, Status> publishUntil(const std::function<void()>& publish, const std::string& a,
                                         const std::function<bool(const Status&)>& ok_a, const std::string& b,
                                         const std::function<bool(const Status&)>& ok_b, double timeout) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    std::pair<Status, Status> last;
    while (ros::WallTime::now() < deadline) {
      publish();
      ros::spinOnce();
      std::lock_guard<std::mutex> lock(mutex_);
      if (latest_.count(a)) last.first = latest_[a];
      if (latest_.count(b)) last.second = latest_[b];
      if (ok_a(last.first) && ok_b(last.second)) return last;
    }
    ADD_FAILURE() << "timed out: '" << a << "': " << last.first.message << "; '" << b << "': " << last.second.message;
    return last;
  }

  static double value(const Status& s, const std::string& key) {
    for (const auto& kv : s.values)
      if (kv.key == key) return std::stod(kv.value);
    return NAN;
  }
  static std::string text(const Status& s, const std::string& key) {
    for (const auto& kv : s.values)
      if (kv.key == key) return kv.value;
    return "";
  }
  static std::function<bool(const Status&)> valueIs(const std::string& key, double v) {
    return [key, v](const Status& s) { return value(s, key) == v; };
  }

  ros::NodeHandle nh_;
  ros::Publisher pub_, odom_pub_;
  ros::Subscriber sub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::string frame_ = "gpr_array";  // of the sweeps published
  ros::Time stamp_;
  int count_ = 0;
  int odom_steps_ = 0;
  bool odom_started_ = false;
  std::mutex mutex_;
  std::map<std::string, Status> latest_;
};

}  // namespace edenet::test
