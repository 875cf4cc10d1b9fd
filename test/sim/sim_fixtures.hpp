// Small known-answer worlds for the simulator tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "edenet_localization/sim/world.hpp"

namespace edenet::test {

/// A straight east-going route of `length` m with explicit layers and scatterers.
inline edenet::sim::World straightWorld(std::vector<edenet::sim::SoilLayer> layers,
                                        std::vector<edenet::sim::Scatterer> scatterers, double length = 200.0) {
  edenet::sim::WorldConfig cfg;
  cfg.layers = std::move(layers);
  cfg.layer_eps_jitter = 0.0;
  const edenet::geo::Polyline route({{330000.0, 4690000.0}, {330000.0 + length, 4690000.0}});
  return edenet::sim::World(cfg, route, std::move(scatterers));
}

/// A layer with a flat bottom (no thickness variation).
inline edenet::sim::SoilLayer flatLayer(double eps, double att_db_per_m, double thickness) {
  edenet::sim::SoilLayer L;
  L.name = "test";
  L.eps_r = eps;
  L.att_db_per_m = att_db_per_m;
  L.thickness_m = thickness;
  L.thickness_sigma_m = 0.0;
  L.wet_susceptibility = 1.0;
  return L;
}

/// Time (ns) of the extreme sample of the requested sign in [t_lo, t_hi], refined by a
/// parabola through the three samples around it.
inline double pickPeak(const std::vector<float>& trace, double dt, double t_lo, double t_hi, int sign,
                       double* amp = nullptr) {
  int best = -1;
  for (int k = std::max(1, static_cast<int>(t_lo / dt)); k < std::min(static_cast<int>(trace.size()) - 1, static_cast<int>(t_hi / dt)); ++k)
    if (best < 0 || sign * trace[k] > sign * trace[best]) best = k;
  if (best < 0) return -1;
  const double a = trace[best - 1], b = trace[best], c = trace[best + 1];
  const double den = a - 2 * b + c;
  const double off = den != 0 ? 0.5 * (a - c) / den : 0.0;
  if (amp) *amp = b - 0.25 * (a - c) * off;
  return (best + off) * dt;
}

}  // namespace edenet::test
