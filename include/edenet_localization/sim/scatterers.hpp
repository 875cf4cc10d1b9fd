// Sparse discrete scatterers of a world and a spatial index along the route.
//
// Geometry is in world (UTM) metres; depth below the ground surface, positive down.
//  - kSegment: a horizontal cylinder (pipe, cable, rebar bar) from a to b.
//  - kPoint:   a sphere (rock, void).
// Material: eps_r of the object, or metal (perfect conductor, R = -1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/geo/polyline.hpp"

namespace edenet::sim {

enum class ScattererKind : uint8_t { kPoint, kSegment };

struct Scatterer {
  int id = 0;
  ScattererKind kind = ScattererKind::kPoint;
  std::string type;  ///< "pipe", "cable", "rock", "void", "utility", "rebar"
  geo::Point2 a, b;  ///< centre (kPoint: a only) / axis end points (kSegment)
  double depth_m = 1.0;   ///< depth of the centre / axis below the ground surface
  double radius_m = 0.05;
  bool metal = false;
  double eps_r = 1.0;     ///< when not metal
};

/// Densities of the generator, per km of route (documented in docs/simulator.md).
struct ScattererDensity {
  double corridor_half_width_m = 8.0;  ///< objects are placed within this of the centre line
  double pipes_per_km = 12.0;          ///< crossing pipes (water, gas, sewer, drains)
  double cables_per_km = 15.0;         ///< crossing cables / conduits
  double rocks_per_km = 150.0;         ///< cobbles and boulders
  double voids_per_km = 8.0;           ///< cavities under the pavement
  double utilities_per_km = 1.5;       ///< lines running along the road, 150-600 m long
  double rebar_patches_per_km = 2.0;   ///< reinforced slabs / manhole surrounds, 3-10 m long
};

/// Generates the scatterers along `route` (deterministic in seed).
std::vector<Scatterer> generateScatterers(const geo::Polyline& route, const ScattererDensity& density,
                                          uint64_t seed);

/// Buckets of scatterers by route arc length: each bucket lists every scatterer whose
/// horizontal distance from some point of the route section, within `reach_m` laterally,
/// can be below `reach_m` (reach = array half width + lane offset + beam footprint).
class ScattererIndex {
 public:
  ScattererIndex() = default;
  ScattererIndex(const geo::Polyline& route, const std::vector<Scatterer>& scatterers, double reach_m,
                 double bucket_m = 2.0);
  /// Indices into the scatterer list of the bucket holding arc length s.
  const std::vector<int>& near(double s) const;

 private:
  double bucket_m_ = 2.0;
  std::vector<std::vector<int>> buckets_;
  std::vector<int> empty_;
};

}  // namespace edenet::sim
