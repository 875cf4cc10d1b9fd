// Localizer nodelet: a shell over the same wrapper as localizer_node.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "edenet_localization/ros/localizer_ros.hpp"

namespace edenet::node {

class LocalizerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      localizer_ = std::make_unique<LocalizerRos>(getNodeHandle(), getPrivateNodeHandle(), getName());
    } catch (const std::exception& e) {
      // Rethrown so the manager reports a failed load instead of hosting a dead nodelet.
      NODELET_FATAL_STREAM(e.what());
      throw;
    }
  }

  std::unique_ptr<LocalizerRos> localizer_;
};

}  // namespace edenet::node

PLUGINLIB_EXPORT_CLASS(edenet::node::LocalizerNodelet, nodelet::Nodelet)
