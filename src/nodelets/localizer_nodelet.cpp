// Localizer nodelet: a shell over the same wrapper as localizer_node.
#include <pluginlib/class_list_macros.hpp>

#include "edenet_localization/ros/localizer_ros.hpp"
#include "edenet_localization/ros/shells.hpp"

namespace edenet::node {
class LocalizerNodelet : public NodeletShell<LocalizerRos> {};
}  // namespace edenet::node

PLUGINLIB_EXPORT_CLASS(edenet::node::LocalizerNodelet, nodelet::Nodelet)
