// Trace adapter nodelet: a shell over the same wrapper as trace_adapter_node. In the
// localizer's manager its GprScan reaches the localizer without a copy.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "edenet_localization/ros/trace_adapter_ros.hpp"

namespace edenet::node {

class TraceAdapterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      adapter_ = std::make_unique<TraceAdapterRos>(getNodeHandle(), getPrivateNodeHandle(), getName());
    } catch (const std::exception& e) {
      // Rethrown so the manager reports a failed load instead of hosting a dead nodelet.
      NODELET_FATAL_STREAM(e.what());
      throw;
    }
  }

  std::unique_ptr<TraceAdapterRos> adapter_;
};

}  // namespace edenet::node

PLUGINLIB_EXPORT_CLASS(edenet::node::TraceAdapterNodelet, nodelet::Nodelet)
