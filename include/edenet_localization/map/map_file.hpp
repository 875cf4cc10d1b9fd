// The map file: one versioned, self-describing HDF5 file (readable with h5py), written
// atomically and verified on load.
//
// Layout (format "edenet_map", version 1): datasets /descriptors float32 [N, d],
// /easting /northing /stamp float64 [N], /heading float32 [N], /run uint16 [N],
// /index uint8 [M] (FLANN's bytes; absent for a linear index); root attributes for every
// MapMetadata field (runs and sources as newline-separated text), plus `checksum`:
// SHA-256 over the SHA-256 of each dataset's bytes and of the metadata text.
#pragma once

#include <stdexcept>
#include <functional>
#include <string>

#include "edenet_localization/map/descriptor_map.hpp"

namespace edenet {

/// 2: sealed (file_seal.hpp): the whole file is checked before any parser reads it.
constexpr int kMapFormatVersion = 3;  // 3: entries are the array's places (entry_frame)

/// A map file that cannot be used: names the file and the fault.
class MapFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `map` to `path` atomically: a temporary file beside the target is written,
/// flushed to disk and renamed over the target, so a crash at any moment leaves either
/// the old file or the complete new one. Throws MapFileError.
void writeMapFile(const std::string& path, const DescriptorMap& map);

/// What the reader insists on; empty strings / zero accept anything.
struct MapExpectations {
  /// Why the map's settings (and descriptor dimension) do not fit the caller, empty when
  /// they do (edenet::mapMismatch); run once the metadata is read, before the index loads.
  std::function<std::string(const MapMetadata& meta, int dim)> settings_check;
  /// Also load the stored search index into DescriptorMap::index (a FLANN index only),
  /// once the file's seal has been checked.
  bool load_index = false;
};

/// Reads and verifies version, sizes, checksum and expectations. Throws MapFileError
/// naming the file and the fault (e.g. "built with weights 3fa2..., the engine has 9c01...").
DescriptorMap readMapFile(const std::string& path, const MapExpectations& expect = {});

/// Seals a map file again after its HDF5 content was edited in place (h5py, tests): the
/// reader refuses any file whose bytes differ from what its seal says.
void sealMapFile(const std::string& path);

}  // namespace edenet
