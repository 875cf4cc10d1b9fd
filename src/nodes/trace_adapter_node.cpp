// Standalone trace adapter: the same wrapper as the nodelet, in its own process.
#include "edenet_localization/ros/shells.hpp"
#include "edenet_localization/ros/trace_adapter_ros.hpp"

int main(int argc, char** argv) {
  return edenet::node::runNode<edenet::node::TraceAdapterRos>(argc, argv, "trace_adapter");
}
