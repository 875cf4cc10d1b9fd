// The map seen as trajectories: the entries of each mapping run ordered in time, with
// their arc length along the run, so a position hypothesis can move along the road the
// map was recorded on.
#pragma once

#include <cstdint>
#include <vector>

#include "edenet_localization/map/descriptor_map.hpp"

namespace edenet {

class MapTrack {
 public:
  /// Splits `map` by run and orders each run by stamp. Borrows `map`.
  explicit MapTrack(const DescriptorMap& map);

  int runs() const { return static_cast<int>(runs_.size()); }
  /// Arc length (m) of run r's last entry.
  double length(int r) const { return runs_[r].arc.empty() ? 0.0 : runs_[r].arc.back(); }
  /// The map entry of run r nearest to arc length s (clamped to the run's ends).
  uint32_t entryAt(int r, double s) const;
  /// Easting/northing at arc length s of run r, interpolated between entries.
  void positionAt(int r, double s, double* easting, double* northing) const;
  /// ENU yaw of travel at arc length s of run r: the map's heading of the entry there
  /// when known, otherwise the direction between its neighbours along the run (0 for a
  /// run of one entry).
  double headingAt(int r, double s) const;
  /// Appends the entries of run r with arc length in [s0, s1], in time order.
  void entriesBetween(int r, double s0, double s1, std::vector<uint32_t>* out) const;
  /// Where entry i sits: its run and arc length.
  int runOf(uint32_t entry) const { return run_of_[entry]; }
  double arcOf(uint32_t entry) const { return arc_of_[entry]; }

  const DescriptorMap& map() const { return map_; }

 private:
  struct Run {
    std::vector<uint32_t> entries;  // in time order
    std::vector<double> arc;        // cumulative distance along the run
  };
  size_t indexAt(const Run& run, double s) const;

  const DescriptorMap& map_;
  std::vector<Run> runs_;
  std::vector<int> run_of_;
  std::vector<double> arc_of_;
};

}  // namespace edenet
