// A rosbag written atomically (edenet::AtomicPath), for every tool that writes bags
// (simulator, importers): commit() closes and renames it into place; destroyed without
// commit() the target is untouched. Uncompressed with a fixed chunk size: the same messages always give the same bytes.
#pragma once

#include <rosbag/bag.h>

#include <boost/make_shared.hpp>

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
  /// A latched topic (/tf_static): `rosbag play` then latches it too, so a node that
  /// subscribes after the first message still receives it.
  template <class T>
  void writeLatched(const std::string& topic, const ros::Time& stamp, const T& msg) {
    // A given connection header replaces the one rosbag would make: it names the type too.
    auto header = boost::make_shared<ros::M_string>();
    (*header)["type"] = ros::message_traits::datatype<T>();
    (*header)["md5sum"] = ros::message_traits::md5sum<T>();
    (*header)["message_definition"] = ros::message_traits::definition<T>();
    (*header)["latching"] = "1";
    (*header)["callerid"] = "";
    bag_.write(topic, stamp, msg, header);
  }
  /// Closes the bag and renames it over the target. Throws std::runtime_error.
  void commit();

  const std::string& path() const { return path_.target(); }

 private:
  edenet::AtomicPath path_;
  rosbag::Bag bag_;  // after path_: closed before the temporary is removed
};

}  // namespace edenet::offline
