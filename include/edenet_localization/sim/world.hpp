// A simulated world, fixed in UTM coordinates and generated from a seed: the route
// (road centre line), the layered ground and the sparse scatterers. Every run over the
// same seed sees the same world.
#pragma once

#include <cstdint>
#include <vector>

#include "edenet_localization/geo/polyline.hpp"
#include "edenet_localization/geo/utm.hpp"
#include "edenet_localization/sim/scatterers.hpp"
#include "edenet_localization/sim/soil.hpp"

namespace edenet::sim {

struct WorldConfig {
  uint64_t seed = 1;
  double route_length_m = 6000.0;
  /// Centre of the area the route starts in (Cambridge, MA: UTM zone 19N, like the
  /// GROUNDED data); the seed moves the start up to 20 km from here.
  geo::LatLon origin{42.3601, -71.0942};
  double straight_min_m = 80.0, straight_max_m = 400.0;
  double radius_min_m = 60.0, radius_max_m = 400.0;
  double turn_min_deg = 15.0, turn_max_deg = 90.0;
  /// The heading never leaves +-max_deviation of the first heading, so the route never
  /// crosses itself and the arc-length index of the scatterers stays unambiguous.
  double max_deviation_deg = 80.0;
  ScattererDensity density;
  std::vector<SoilLayer> layers = defaultRoadLayers();
  double layer_eps_jitter = 0.10;  ///< per world, each layer's eps_r x U(1 -+ jitter)
  /// Largest lateral distance from the centre line a channel reaches (lane offset plus
  /// half the array) plus the beam footprint: bounds the scatterer index.
  double index_reach_m = 9.0;
};

class World {
 public:
  explicit World(const WorldConfig& config);
  /// A world with a given route and explicit scatterers/soil (tests, known answers).
  World(const WorldConfig& config, geo::Polyline route, std::vector<Scatterer> scatterers);

  const WorldConfig& config() const { return config_; }
  const geo::Polyline& route() const { return route_; }
  int utmZone() const { return zone_; }
  bool utmNorth() const { return north_; }
  const Soil& soil() const { return soil_; }
  const std::vector<Scatterer>& scatterers() const { return scatterers_; }
  const ScattererIndex& index() const { return index_; }
  /// WGS84 position of a world point (UTM in this world's zone).
  geo::LatLon latLon(const geo::Point2& p) const { return geo::toLatLon({zone_, north_, p.x, p.y}); }

 private:
  void finish();
  WorldConfig config_;
  geo::Polyline route_;
  int zone_ = 0;
  bool north_ = true;
  Soil soil_;
  std::vector<Scatterer> scatterers_;
  ScattererIndex index_;
};

/// The route alone (exposed for tests): vertices every <= 2 m on curves.
geo::Polyline generateRoute(const WorldConfig& config, int* zone, bool* north);

}  // namespace edenet::sim
