// Standalone localizer: the same wrapper as the nodelet, in its own process.
#include <ros/ros.h>

#include "edenet_localization/ros/localizer_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "localizer");
  try {
    edenet::node::LocalizerRos localizer(ros::NodeHandle(), ros::NodeHandle("~"), ros::this_node::getName());
    ros::spin();
  } catch (const std::exception& e) {
    // A configuration or map problem will not fix itself: exit non-zero, do not loop.
    ROS_FATAL_STREAM(ros::this_node::getName() << ": " << e.what());
    return 1;
  }
  return 0;
}
