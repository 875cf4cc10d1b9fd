#include "edenet_localization/map/descriptor_map.hpp"

namespace edenet {

void DescriptorMap::add(const float* d, double e, double n, float yaw, uint16_t run_id, double t) {
  descriptors.insert(descriptors.end(), d, d + dim);
  easting.push_back(e);
  northing.push_back(n);
  heading.push_back(yaw);
  run.push_back(run_id);
  stamp.push_back(t);
}

}  // namespace edenet
