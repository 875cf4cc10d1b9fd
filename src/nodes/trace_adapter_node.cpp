// Standalone trace adapter: the same wrapper as the nodelet, in its own process.
#include <ros/ros.h>

#include "edenet_localization/ros/trace_adapter_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "trace_adapter");
  try {
    edenet::node::TraceAdapterRos adapter(ros::NodeHandle(), ros::NodeHandle("~"), ros::this_node::getName());
    ros::spin();
  } catch (const std::exception& e) {
    // A missing or bad parameter will not fix itself: exit non-zero, do not loop.
    ROS_FATAL_STREAM(ros::this_node::getName() << ": " << e.what());
    return 1;
  }
  return 0;
}
