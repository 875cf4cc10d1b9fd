// LocalizerRos: the interfaces a team used to amcl expects (initialpose, ~reset,
// ~global_localization, ~particlecloud, ~map_entries). Every one that touches the
// localizer takes input_mutex_, as the sweep and odometry callbacks do: a nodelet
// manager may run them on several threads.
#include "edenet_localization/ros/localizer_ros.hpp"

#include <algorithm>
#include <iomanip>

#include "edenet_localization/ros/amcl_interface.hpp"

namespace edenet::node {
namespace {

// rviz needs no more, and 400 poses per sweep at 126 Hz would be ~3 MB/s for nothing.
constexpr double kParticleCloudPeriodS = 0.2;
// A PoseArray of this many arrows still draws smoothly in rviz (2.8 MB, sent once).
constexpr size_t kMaxMapEntryPoses = 50000;

}  // namespace

void LocalizerRos::advertiseAmclInterfaces(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
  // The public "initialpose", as amcl: /initialpose for a localizer in the root namespace.
  // A queue of 10: a burst of poses (a tool, a test) is taken whole even while a sweep is processed.
  initial_pose_sub_ = nh.subscribe("initialpose", 10, &LocalizerRos::initialPoseCallback, this);
  reset_srv_ = private_nh.advertiseService("reset", &LocalizerRos::resetService, this);
  global_localization_srv_ =
      private_nh.advertiseService("global_localization", &LocalizerRos::globalLocalizationService, this);
  particles_pub_ = private_nh.advertise<geometry_msgs::PoseArray>("particlecloud", 2);
  map_entries_pub_ = private_nh.advertise<geometry_msgs::PoseArray>("map_entries", 1, /*latch=*/true);
  map_entries_pub_.publish(toMapEntries(localizer_->track(), params_.output.map_frame, kMaxMapEntryPoses));
}

void LocalizerRos::initialPoseCallback(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg) {
  InitialPose pose;
  std::string refused = fromMsg(*msg, params_.output.map_frame, &pose);
  if (refused.empty()) {
    std::lock_guard<std::mutex> lock(input_mutex_);
    refused = input_.setInitialPose(pose.stamp, pose.easting, pose.northing, pose.yaw, pose.sigma_m);
    if (refused.empty()) showChange();
  }
  if (!refused.empty()) {
    ++initial_poses_refused_;
    ROS_WARN_STREAM(name_ << ": initial pose refused: " << refused);
    std::lock_guard<std::mutex> lock(messages_mutex_);
    last_initial_pose_refusal_ = refused;
    return;
  }
  ++initial_poses_applied_;
  status_ = static_cast<int>(edenet::FilterStatus::kInitializing);
  ROS_INFO_STREAM(name_ << ": initial pose (" << std::fixed << std::setprecision(2) << pose.easting << ", " << pose.northing << ") sigma "
                        << std::max(pose.sigma_m, edenet::Localizer::kMinInitialPoseSigmaM)
                        << " m: hypotheses seeded there");
}

bool LocalizerRos::resetService(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    localizer_->reset();
    showChange();  // an empty cloud: nothing is known
  }
  ++reset_requests_;
  window_fill_ = 0.0;
  status_ = static_cast<int>(edenet::FilterStatus::kInitializing);
  ROS_INFO_STREAM(name_ << ": reset requested: window and hypotheses forgotten");
  return true;
}

bool LocalizerRos::globalLocalizationService(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    localizer_->globalLocalization();
    showChange();
  }
  ++global_localization_requests_;
  status_ = static_cast<int>(edenet::FilterStatus::kInitializing);
  ROS_INFO_STREAM(name_ << ": global localization requested: the next update searches the whole map");
  return true;
}

void LocalizerRos::publishParticles(double stamp) {
  last_particles_stamp_ = stamp;
  if (particles_pub_.getNumSubscribers() == 0) return;
  localizer_->particlePoses(&particles_);
  particles_pub_.publish(toParticleCloud(particles_, params_.output.map_frame, stamp));
}

void LocalizerRos::showChange() {
  // The cloud at once, and again after the next update (whatever the period), so rviz
  // shows what the filter made of it.
  publishParticles(last_stamp_);
  last_particles_stamp_ = -INFINITY;
}

void LocalizerRos::publishParticlesThrottled(double stamp) {
  // Sensor time, so a bag replayed at any speed gives the same clouds; a stamp that went
  // back (a looped bag) starts the period again.
  if (stamp - last_particles_stamp_ < kParticleCloudPeriodS && stamp >= last_particles_stamp_) return;
  publishParticles(stamp);
}

}  // namespace edenet::node
