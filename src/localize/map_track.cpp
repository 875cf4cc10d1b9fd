#include "edenet_localization/localize/map_track.hpp"

#include <algorithm>
#include <cmath>

namespace edenet {

MapTrack::MapTrack(const DescriptorMap& map) : map_(map) {
  int run_count = static_cast<int>(map.meta.runs.size());
  for (uint16_t r : map.run) run_count = std::max(run_count, r + 1);
  runs_.resize(run_count);
  for (uint32_t i = 0; i < map.size(); ++i) runs_[map.run[i]].entries.push_back(i);
  run_of_.assign(map.size(), 0);
  arc_of_.assign(map.size(), 0.0);
  for (int r = 0; r < run_count; ++r) {
    Run& run = runs_[r];
    std::stable_sort(run.entries.begin(), run.entries.end(),
                     [&map](uint32_t a, uint32_t b) { return map.stamp[a] < map.stamp[b]; });
    run.arc.resize(run.entries.size());
    double s = 0.0;
    for (size_t k = 0; k < run.entries.size(); ++k) {
      if (k > 0) {
        const uint32_t a = run.entries[k - 1], b = run.entries[k];
        s += std::hypot(map.easting[b] - map.easting[a], map.northing[b] - map.northing[a]);
      }
      run.arc[k] = s;
      run_of_[run.entries[k]] = r;
      arc_of_[run.entries[k]] = s;
    }
  }
}

size_t MapTrack::indexAt(const Run& run, double s) const {
  // First entry at or beyond s, then the nearer of it and its predecessor.
  const auto it = std::lower_bound(run.arc.begin(), run.arc.end(), s);
  if (it == run.arc.begin()) return 0;
  if (it == run.arc.end()) return run.arc.size() - 1;
  const size_t k = static_cast<size_t>(it - run.arc.begin());
  return (s - run.arc[k - 1] <= run.arc[k] - s) ? k - 1 : k;
}

uint32_t MapTrack::entryAt(int r, double s) const { return runs_[r].entries[indexAt(runs_[r], s)]; }

double MapTrack::headingAt(int r, double s) const {
  const Run& run = runs_[r];
  const size_t k = indexAt(run, s);
  const float yaw = map_.heading[run.entries[k]];
  if (std::isfinite(yaw)) return yaw;
  if (run.entries.size() < 2) return 0.0;
  const uint32_t a = run.entries[k == 0 ? 0 : k - 1];
  const uint32_t b = run.entries[k + 1 < run.entries.size() ? k + 1 : k];
  return std::atan2(map_.northing[b] - map_.northing[a], map_.easting[b] - map_.easting[a]);
}

void MapTrack::entriesBetween(int r, double s0, double s1, std::vector<uint32_t>* out) const {
  const Run& run = runs_[r];
  auto k = std::lower_bound(run.arc.begin(), run.arc.end(), s0) - run.arc.begin();
  for (; k < static_cast<long>(run.arc.size()) && run.arc[k] <= s1; ++k) out->push_back(run.entries[k]);
}

void MapTrack::positionAt(int r, double s, double* easting, double* northing) const {
  const Run& run = runs_[r];
  const auto it = std::lower_bound(run.arc.begin(), run.arc.end(), s);
  if (it == run.arc.begin() || it == run.arc.end()) {
    const uint32_t e = run.entries[it == run.arc.begin() ? 0 : run.arc.size() - 1];
    *easting = map_.easting[e];
    *northing = map_.northing[e];
    return;
  }
  const size_t k = static_cast<size_t>(it - run.arc.begin());
  const uint32_t a = run.entries[k - 1], b = run.entries[k];
  const double span = run.arc[k] - run.arc[k - 1];
  const double w = span > 0 ? (s - run.arc[k - 1]) / span : 0.0;
  *easting = map_.easting[a] + w * (map_.easting[b] - map_.easting[a]);
  *northing = map_.northing[a] + w * (map_.northing[b] - map_.northing[a]);
}

}  // namespace edenet
