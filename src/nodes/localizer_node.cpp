// Standalone localizer: the same wrapper as the nodelet, in its own process.
#include "edenet_localization/ros/localizer_ros.hpp"
#include "edenet_localization/ros/shells.hpp"

int main(int argc, char** argv) { return edenet::node::runNode<edenet::node::LocalizerRos>(argc, argv, "localizer"); }
