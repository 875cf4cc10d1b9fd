// The prior map the localizer searches: one entry per window of a mapping run, with the
// UTM pose of the window's newest sweep, and the metadata that ties the map to the model
// and the preprocessing it was built with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/map/descriptor_index.hpp"

namespace edenet {

struct MapMetadata {
  int utm_zone = 0;                 ///< 1..60; every entry is in this zone
  bool northern = true;
  std::string weights_fingerprint;  ///< of the EDENet weights the descriptors came from
  std::string preprocessing;        ///< PreprocessConfig::canonical() of the scan core
  int window_length = 0;            ///< L
  double window_spacing_m = 0.0;    ///< 0: one column per sweep
  std::vector<std::string> runs;    ///< run id -> run name (e.g. the bag's file name)
  std::vector<std::string> sources; ///< "<sha256> <path>" of every input bag
  std::string build_time;           ///< ISO 8601, UTC
  std::string builder;              ///< tool and version that wrote the map
  IndexConfig index;                ///< how the stored search index was built
};

struct DescriptorMap {
  MapMetadata meta;
  int dim = 0;                       ///< descriptor dimension
  std::vector<float> descriptors;    ///< size() x dim, row-major
  std::vector<double> easting, northing;
  std::vector<float> heading;        ///< ENU yaw (rad); NaN when unknown
  std::vector<uint16_t> run;         ///< index into meta.runs
  std::vector<double> stamp;         ///< newest sweep of the window (s)
  std::vector<uint8_t> index_blob;   ///< DescriptorIndex::serialize(), empty for linear
  std::string checksum;              ///< the file's verified checksum (set by readMapFile): the map's identity

  size_t size() const { return easting.size(); }
  const float* descriptor(size_t i) const { return descriptors.data() + i * static_cast<size_t>(dim); }
  void add(const float* descriptor, double e, double n, float yaw, uint16_t run_id, double t);
};

}  // namespace edenet
