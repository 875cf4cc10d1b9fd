// The two thin shells over a ROS wrapper (LocalizerRos, TraceAdapterRos): a nodelet and a
// standalone node's main(). The wrapper is built from (nh, private_nh, name) and throws on
// a configuration it cannot run with.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <exception>
#include <iostream>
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
  try {
    Wrapper wrapper(ros::NodeHandle(), ros::NodeHandle("~"), ros::this_node::getName());
    ros::spin();
  } catch (const std::exception& e) {
    // A configuration (or map) problem will not fix itself: exit non-zero, do not loop.
    ROS_FATAL_STREAM(ros::this_node::getName() << ": " << e.what());
    // Also straight to stderr: rosconsole's log4cxx backend (Debian's log4cxx 1.0) loses
    // what is logged just before main() returns, and shutting it down here hangs.
    std::cerr << "FATAL " << ros::this_node::getName() << ": " << e.what() << std::endl;
    return 1;
  }
  return 0;
}

}  // namespace edenet::node
