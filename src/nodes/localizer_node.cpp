// Standalone localizer: the same wrapper as the nodelet, in its own process.
#include <ros/ros.h>

#include "edenet_localization/ros/localizer_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "localizer");
  // Held here, not as temporaries of the constructor call: when the constructor throws,
  // destroying the last NodeHandle shuts roscpp down, and rosconsole with it, so the
  // FATAL below would never be printed (roslaunch would only say "process has died").
  ros::NodeHandle nh, private_nh("~");
  try {
    edenet::node::LocalizerRos localizer(nh, private_nh, ros::this_node::getName());
    ros::spin();
  } catch (const std::exception& e) {
    // A configuration or map problem will not fix itself: exit non-zero, do not loop.
    ROS_FATAL_STREAM(ros::this_node::getName() << ": " << e.what());
    return 1;
  }
  return 0;
}
