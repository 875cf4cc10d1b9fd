#include "edenet_localization/offline/atomic_bag.hpp"

#include <stdexcept>

namespace edenet::offline {

AtomicBag::AtomicBag(const std::string& path) : path_(path) {
  try {
    bag_.open(path_.temporary(), rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot write " + path_.temporary() + ": " + e.what());
  }
  bag_.setCompression(rosbag::compression::Uncompressed);
  bag_.setChunkThreshold(768 * 1024);
}

void AtomicBag::commit() {
  bag_.close();
  path_.commit();
}

}  // namespace edenet::offline
