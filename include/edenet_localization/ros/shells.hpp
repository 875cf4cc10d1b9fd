// The two thin shells over a ROS wrapper (LocalizerRos, TraceAdapterRos): a nodelet and a
// standalone node's main(). The wrapper is built from (nh, private_nh, name) and throws on
// a configuration it cannot run with.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <exception>
#include <memory>

namespace edenet::node {

template <typename Wrapper>
class NodeletShell : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      wrapper_ = std::make_unique<Wrapper>(getNodeHandle(), getPrivateNodeHandle(), getName());
    } catch (const std::exception& e) {
      // Rethrown so the manager reports a failed load instead of hosting a dead nodelet.
      NODELET_FATAL_STREAM(e.what());
      throw;
    }
  }

  std::unique_ptr<Wrapper> wrapper_;
};

/// main() of a standalone node: 0 at shutdown, 1 when the wrapper refuses to start.
template <typename Wrapper>
int runNode(int argc, char** argv, const char* default_name) {
  ros::init(argc, argv, default_name);
  // Held here, not as temporaries of the constructor call: when the constructor throws,
  // destroying the last NodeHandle shuts roscpp down, and rosconsole with it, so the
  // FATAL below would never be printed (roslaunch would only say "process has died").
  ros::NodeHandle nh, private_nh("~");
  try {
    Wrapper wrapper(nh, private_nh, ros::this_node::getName());
    ros::spin();
  } catch (const std::exception& e) {
    // A configuration (or map) problem will not fix itself: exit non-zero, do not loop.
    ROS_FATAL_STREAM(ros::this_node::getName() << ": " << e.what());
    return 1;
  }
  return 0;
}

}  // namespace edenet::node
