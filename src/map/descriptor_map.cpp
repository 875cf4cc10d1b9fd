#include "edenet_localization/map/descriptor_map.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace edenet {

double squaredDistance(const float* a, const float* b, int dim) {
  double sq = 0.0;
  for (int j = 0; j < dim; ++j) sq += (a[j] - b[j]) * static_cast<double>(a[j] - b[j]);
  return sq;
}

double closestSquaredDistance(const float* queries, int count, const float* b, int dim) {
  double best = INFINITY;
  for (int k = 0; k < count; ++k) best = std::min(best, squaredDistance(queries + static_cast<size_t>(k) * dim, b, dim));
  return best;
}

void DescriptorMap::setDescriptorView(std::shared_ptr<const void> owner, const float* data, size_t floats) {
  descriptors.clear();
  descriptors.shrink_to_fit();
  view_owner_ = std::move(owner);
  view_ = data;
  view_floats_ = floats;
}

void DescriptorMap::materializeDescriptors() {
  if (view_ == nullptr) return;
  index.reset();  // it points into the view
  std::vector<float> copy(view_, view_ + view_floats_);
  view_owner_.reset();
  view_ = nullptr;
  view_floats_ = 0;
  descriptors = std::move(copy);
}

void DescriptorMap::add(const float* d, double e, double n, float yaw, uint16_t run_id, double t) {
  if (view_ != nullptr && d >= view_ && d < view_ + view_floats_) {  // a row of the view itself
    const size_t at = static_cast<size_t>(d - view_);
    materializeDescriptors();
    d = descriptors.data() + at;
  }
  materializeDescriptors();
  index.reset();  // the descriptors may move
  if (d >= descriptors.data() && d < descriptors.data() + descriptors.size()) {  // a row of this map: copy it first
    const std::vector<float> row(d, d + dim);
    descriptors.insert(descriptors.end(), row.begin(), row.end());
  } else {
    descriptors.insert(descriptors.end(), d, d + dim);
  }
  easting.push_back(e);
  northing.push_back(n);
  heading.push_back(yaw);
  run.push_back(run_id);
  stamp.push_back(t);
}

}  // namespace edenet
