// A rosbag written atomically (edenet::AtomicPath), for every tool that writes bags
// (simulator, importers): commit() closes and renames it into place; destroyed without
// commit() the target is untouched. Uncompressed with a fixed chunk size: the same messages always give the same bytes.
#pragma once

#include <rosbag/bag.h>

#include <string>

#include "edenet_localization/util/atomic_file.hpp"

namespace edenet::offline {

class AtomicBag {
 public:
  /// Throws std::runtime_error when the temporary cannot be created.
  explicit AtomicBag(const std::string& path);

  template <class T>
  void write(const std::string& topic, const ros::Time& stamp, const T& msg) {
    bag_.write(topic, stamp, msg);
  }
  /// Closes the bag and renames it over the target. Throws std::runtime_error.
  void commit();

  const std::string& path() const { return path_.target(); }

 private:
  edenet::AtomicPath path_;
  rosbag::Bag bag_;  // after path_: closed before the temporary is removed
};

}  // namespace edenet::offline
