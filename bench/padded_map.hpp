// A map padded with synthetic distractor runs, for benchmarks and the soak: random walks
// of unit descriptors (like a map's), far away in UTM, so whole-map searches run over
// every entry while the true road stays the only one near the vehicle.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "edenet_localization/map/descriptor_map.hpp"

namespace edenet::bench {

/// Appends distractor runs of 2000 entries each until the map holds `total` entries;
/// drops the stored index (it no longer covers the map).
inline void padMap(edenet::DescriptorMap* map, size_t total, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  const int d = map->dim;
  std::vector<float> v(d), unit(d);
  const float sigma = static_cast<float>(0.05 / std::sqrt(double(d)));
  for (size_t i = map->size(), k = 0; i < total; ++i, ++k) {
    if (k % 2000 == 0) {
      for (float& x : v) x = g(rng);
      map->meta.runs.push_back("distractor");
    }
    double n = 0.0;
    for (float& x : v) {
      x += sigma * g(rng) * std::sqrt(float(d));
      n += double(x) * x;
    }
    const float inv = static_cast<float>(1.0 / std::sqrt(n));
    for (int j = 0; j < d; ++j) unit[j] = v[j] * inv;
    const uint16_t run = static_cast<uint16_t>(map->meta.runs.size() - 1);
    map->add(unit.data(), 500000.0 + 0.5 * (k % 2000), 4000000.0 + 10.0 * (k / 2000), 0.0f, run, 1e9 + k * 0.05);
  }
  map->index_blob.clear();
  map->index.reset();
}

}  // namespace edenet::bench
