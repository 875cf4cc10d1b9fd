// A rosbag written atomically, for every tool that writes bags (simulator, importers):
// messages go to a private temporary file beside the target (same file system, so the
// final rename is atomic); commit() closes and renames it. Destroyed without commit()
// (an exception, a failed import) the temporary is removed and the target untouched.
// Uncompressed with a fixed chunk size: the same messages always give the same bytes.
#pragma once

#include <rosbag/bag.h>

#include <string>

namespace edenet_ros {

class AtomicBag {
 public:
  /// Throws std::runtime_error when the temporary cannot be created.
  explicit AtomicBag(const std::string& path);
  ~AtomicBag();
  AtomicBag(const AtomicBag&) = delete;
  AtomicBag& operator=(const AtomicBag&) = delete;

  template <class T>
  void write(const std::string& topic, const ros::Time& stamp, const T& msg) {
    bag_.write(topic, stamp, msg);
  }
  /// Closes the bag and renames it over the target. Throws std::runtime_error.
  void commit();

  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  rosbag::Bag bag_;
  bool committed_ = false;
};

}  // namespace edenet_ros
