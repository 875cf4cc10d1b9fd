// Trace adapter nodelet: a shell over the same wrapper as trace_adapter_node. In the
// localizer's manager its GprScan reaches the localizer without a copy.
#include <pluginlib/class_list_macros.hpp>

#include "edenet_localization/ros/shells.hpp"
#include "edenet_localization/ros/trace_adapter_ros.hpp"

namespace edenet::node {
class TraceAdapterNodelet : public NodeletShell<TraceAdapterRos> {};
}  // namespace edenet::node

PLUGINLIB_EXPORT_CLASS(edenet::node::TraceAdapterNodelet, nodelet::Nodelet)
