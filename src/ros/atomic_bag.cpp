#include "edenet_localization/ros/atomic_bag.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace edenet_ros {

AtomicBag::AtomicBag(const std::string& path) : path_(path), tmp_(path + ".tmp-XXXXXX") {
  const int fd = mkstemp(&tmp_[0]);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file beside " + path);
  const mode_t mask = umask(0);  // mkstemp makes 0600; a bag is an ordinary file
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  try {
    bag_.open(tmp_, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    std::remove(tmp_.c_str());
    throw std::runtime_error("cannot write " + tmp_ + ": " + e.what());
  }
  bag_.setCompression(rosbag::compression::Uncompressed);
  bag_.setChunkThreshold(768 * 1024);
}

AtomicBag::~AtomicBag() {
  if (committed_) return;
  bag_.close();
  std::remove(tmp_.c_str());
}

void AtomicBag::commit() {
  bag_.close();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error("cannot rename " + tmp_ + " to " + path_);
  }
  committed_ = true;
}

}  // namespace edenet_ros
