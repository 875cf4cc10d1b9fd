// The prior map the localizer searches: one entry per window of a mapping run, with the
// UTM pose of the window's newest sweep, and the metadata that ties the map to the model
// and the preprocessing it was built with.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "edenet_localization/map/descriptor_index.hpp"

namespace edenet {

struct MapMetadata {
  int utm_zone = 0;                 ///< 1..60; every entry is in this zone
  bool northern = true;
  std::string weights_fingerprint;  ///< of the EDENet weights the descriptors came from
  std::string preprocessing;        ///< PreprocessConfig::canonical() of the scan core
  /// DescriptorConfig::canonical(): "edenet", or EDENet fused with DEC and how (maps
  /// written before the fusion have no such attribute: "edenet").
  std::string descriptor = "edenet";
  int window_length = 0;            ///< L
  double window_spacing_m = 0.0;    ///< 0: one column per sweep
  std::vector<std::string> runs;    ///< run id -> run name (e.g. the bag's file name)
  std::vector<std::string> sources; ///< "<sha256> <path>" of every input bag
  std::string build_time;           ///< ISO 8601, UTC
  std::string builder;              ///< tool and version that wrote the map
  /// The frame whose ground places the entries are: the array frame (GprScan frame_id)
  /// placed on the vehicle by the survey's tf, or the base frame when the array was taken
  /// to be at its origin (no tf for it, or the scans were in the base frame).
  std::string entry_frame;
  IndexConfig index;                ///< how the stored search index was built
};

// The descriptors live in one of two places. A map being built holds them in
// `descriptors` (add() appends). A map read by readMapFile usually holds them as a
// read-only view instead: a private mapping of the map file's bytes (no copy, no fresh
// memory), and `descriptors` stays empty. Readers use descriptorData() / descriptor(i) /
// descriptorCount(), which serve both; code that changes the descriptors of a read map
// calls materializeDescriptors() first (add() does), which copies the view into
// `descriptors`. Copies of a map share the view (it is never written).
/// Squared Euclidean distance of two descriptors, accumulated in double (the filter's
/// likelihood and the localizer's reported match distance).
double squaredDistance(const float* a, const float* b, int dim);
/// The smallest squaredDistance of `count` descriptors (count x dim floats: one window at
/// several depth shifts) to `b`.
double closestSquaredDistance(const float* queries, int count, const float* b, int dim);

struct DescriptorMap {
  MapMetadata meta;
  int dim = 0;                       ///< descriptor dimension
  std::vector<float> descriptors;    ///< size() x dim, row-major, unless the map holds a view (see above)
  std::vector<double> easting, northing;
  std::vector<float> heading;        ///< ENU yaw (rad); NaN when unknown
  std::vector<uint16_t> run;         ///< index into meta.runs
  std::vector<double> stamp;         ///< newest sweep of the window (s; a reversed run: its mirrored stamps, see SurveyDirection)
  std::vector<uint8_t> index_blob;   ///< DescriptorIndex::serialize(), empty for linear
  /// The stored search index, loaded by readMapFile (MapExpectations::load_index) over this
  /// map's mapped descriptors, concurrently with their checksum; null otherwise, and reset
  /// whenever the descriptors change (add(), materializeDescriptors()).
  std::shared_ptr<const DescriptorIndex> index;
  std::string checksum;              ///< the file's verified checksum (set by readMapFile): the map's identity

  size_t size() const { return easting.size(); }
  /// All descriptors, size() x dim row-major: the view when there is one, else `descriptors`.
  const float* descriptorData() const { return view_ != nullptr ? view_ : descriptors.data(); }
  /// Number of floats behind descriptorData().
  size_t descriptorCount() const { return view_ != nullptr ? view_floats_ : descriptors.size(); }
  const float* descriptor(size_t i) const { return descriptorData() + i * static_cast<size_t>(dim); }
  /// True while the descriptors are a read-only view (e.g. mapped from the map file).
  bool descriptorsAreView() const { return view_ != nullptr; }
  /// Holds `floats` read-only floats at `data` as the descriptors, kept valid by `owner`
  /// (e.g. the file mapping; released with the last copy of the map); clears `descriptors`.
  void setDescriptorView(std::shared_ptr<const void> owner, const float* data, size_t floats);
  /// Copy-on-write: copies a view into `descriptors` and drops it (no-op without a view).
  void materializeDescriptors();
  /// Appends an entry (materialises a view first).
  void add(const float* descriptor, double e, double n, float yaw, uint16_t run_id, double t);

 private:
  std::shared_ptr<const void> view_owner_;
  const float* view_ = nullptr;
  size_t view_floats_ = 0;
};

}  // namespace edenet
