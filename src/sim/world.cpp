#include "edenet_localization/sim/world.hpp"

#include <cmath>

#include "edenet_localization/sim/rng.hpp"

namespace edenet::sim {

namespace {
constexpr double kDeg = 3.141592653589793 / 180.0;
}

geo::Polyline generateRoute(const WorldConfig& c, int* zone, bool* north) {
  Rng rng(c.seed, 0);
  // Start: origin moved by up to 20 km, projected in the origin's standard zone.
  geo::Utm o = geo::toUtm(c.origin);
  *zone = o.zone;
  *north = o.north;
  std::vector<geo::Point2> v{{o.easting + rng.uniform(-20000, 20000), o.northing + rng.uniform(-20000, 20000)}};
  const double h0 = rng.uniform(-3.141592653589793, 3.141592653589793);
  double h = h0, len = 0.0;
  while (len < c.route_length_m) {
    // A straight ...
    const double straight = rng.uniform(c.straight_min_m, c.straight_max_m);
    v.push_back({v.back().x + straight * std::cos(h), v.back().y + straight * std::sin(h)});
    len += straight;
    // ... then a circular arc, turning back toward h0 when far off it.
    const double dev = h - h0;
    int dir = rng.chance(0.5) ? 1 : -1;
    if (dev > 0.5 * c.max_deviation_deg * kDeg) dir = -1;
    if (dev < -0.5 * c.max_deviation_deg * kDeg) dir = 1;
    double turn = rng.uniform(c.turn_min_deg, c.turn_max_deg) * kDeg;
    const double room = c.max_deviation_deg * kDeg - dir * dev;  // how far we may still turn
    turn = std::max(0.0, std::min(turn, room));
    const double r = rng.uniform(c.radius_min_m, c.radius_max_m);
    const int steps = std::max(1, static_cast<int>(std::ceil(r * turn / 2.0)));
    for (int i = 0; i < steps; ++i) {
      const double dh = dir * turn / steps, chord = 2.0 * r * std::sin(0.5 * turn / steps);
      const double hm = h + 0.5 * dh;  // chord direction is the mid heading
      v.push_back({v.back().x + chord * std::cos(hm), v.back().y + chord * std::sin(hm)});
      h += dh;
      len += chord;
    }
  }
  return geo::Polyline(v);
}

World::World(const WorldConfig& config) : config_(config) {
  route_ = generateRoute(config_, &zone_, &north_);
  scatterers_ = generateScatterers(route_, config_.density, config_.seed);
  finish();
}

World::World(const WorldConfig& config, geo::Polyline route, std::vector<Scatterer> scatterers)
    : config_(config), route_(std::move(route)), scatterers_(std::move(scatterers)) {
  zone_ = geo::toUtm(config_.origin).zone;
  north_ = config_.origin.lat_deg >= 0;
  for (size_t i = 0; i < scatterers_.size(); ++i) scatterers_[i].id = static_cast<int>(i);
  finish();
}

void World::finish() {
  std::vector<SoilLayer> layers = config_.layers;
  Rng rng(config_.seed, 7);
  for (SoilLayer& L : layers) L.eps_r *= 1.0 + rng.uniform(-config_.layer_eps_jitter, config_.layer_eps_jitter);
  soil_ = Soil(layers, config_.seed);
  index_ = ScattererIndex(route_, scatterers_, config_.index_reach_m);
}

}  // namespace edenet::sim
