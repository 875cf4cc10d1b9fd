#include "edenet_localization/sim/scatterers.hpp"

#include <algorithm>
#include <cmath>

#include "edenet_localization/sim/rng.hpp"

namespace edenet::sim {

namespace {

constexpr double kPi = 3.141592653589793;

// A segment defined in route coordinates at arc length s0: centre lateral l0, direction
// at angle `angle` from the road's tangent, total length `len`.
Scatterer segmentAt(const geo::Polyline& route, double s0, double l0, double angle, double len) {
  const geo::LinePose lp = route.at(s0);
  const geo::Point2 c = route.toWorld(s0, l0);
  const double h = lp.heading + angle;
  Scatterer sc;
  sc.kind = ScattererKind::kSegment;
  sc.a = {c.x - 0.5 * len * std::cos(h), c.y - 0.5 * len * std::sin(h)};
  sc.b = {c.x + 0.5 * len * std::cos(h), c.y + 0.5 * len * std::sin(h)};
  return sc;
}

int countFor(Rng& rng, double per_km, double length_m) {
  // Poisson number with the given mean (by counting exponential gaps).
  const double mean = per_km * length_m / 1000.0;
  int n = 0;
  for (double t = rng.exponential(1.0); t < mean; t += rng.exponential(1.0)) ++n;
  return n;
}

}  // namespace

std::vector<Scatterer> generateScatterers(const geo::Polyline& route, const ScattererDensity& d,
                                          uint64_t seed) {
  std::vector<Scatterer> out;
  const double L = route.length(), W = d.corridor_half_width_m;
  auto push = [&](Scatterer sc) {
    sc.id = static_cast<int>(out.size());
    out.push_back(sc);
  };
  {  // Pipes cross the road at up to 60 deg from perpendicular, across the whole corridor.
    Rng rng(seed, 1);
    for (int i = countFor(rng, d.pipes_per_km, L); i > 0; --i) {
      const double angle = 0.5 * kPi + rng.uniform(-kPi / 3, kPi / 3);
      Scatterer sc = segmentAt(route, rng.uniform(0, L), 0.0, angle, 2.5 * W / std::fabs(std::sin(angle)));
      sc.type = "pipe";
      sc.depth_m = rng.uniform(0.5, 1.8);
      sc.radius_m = rng.uniform(0.05, 0.3);
      const double m = rng.uniform();
      sc.metal = m < 0.4;                         // steel / cast iron
      sc.eps_r = m < 0.7 ? 1.0 : 30.0;            // air-filled plastic, or water-filled
      push(sc);
    }
  }
  {  // Cables and conduits: thin, shallow, any crossing angle down to 30 deg.
    Rng rng(seed, 2);
    for (int i = countFor(rng, d.cables_per_km, L); i > 0; --i) {
      const double angle = 0.5 * kPi + rng.uniform(-kPi / 3, kPi / 3);
      Scatterer sc = segmentAt(route, rng.uniform(0, L), 0.0, angle, 2.5 * W / std::fabs(std::sin(angle)));
      sc.type = "cable";
      sc.depth_m = rng.uniform(0.3, 0.9);
      sc.radius_m = rng.uniform(0.01, 0.04);
      sc.metal = true;  // the conductor dominates the echo
      push(sc);
    }
  }
  {  // Rocks: spheres in the base and subgrade, slightly higher eps than the host.
    Rng rng(seed, 3);
    for (int i = countFor(rng, d.rocks_per_km, L); i > 0; --i) {
      Scatterer sc;
      const geo::Point2 p = route.toWorld(rng.uniform(0, L), rng.uniform(-W, W));
      sc.a = sc.b = p;
      sc.type = "rock";
      sc.depth_m = rng.uniform(0.2, 2.0);
      sc.radius_m = rng.uniform(0.05, std::min(0.25, sc.depth_m - 0.1));
      sc.eps_r = rng.uniform(5.0, 9.0);  // granite/limestone; contrast either sign vs host
      push(sc);
    }
  }
  {  // Voids: air cavities below the pavement (washouts), strong positive contrast.
    Rng rng(seed, 4);
    for (int i = countFor(rng, d.voids_per_km, L); i > 0; --i) {
      Scatterer sc;
      sc.a = sc.b = route.toWorld(rng.uniform(0, L), rng.uniform(-0.6 * W, 0.6 * W));
      sc.type = "void";
      sc.depth_m = rng.uniform(0.3, 1.0);
      sc.radius_m = rng.uniform(0.1, std::min(0.4, sc.depth_m - 0.15));  // stays below ground
      sc.eps_r = 1.0;
      push(sc);
    }
  }
  {  // Utility lines along the road: chains of 10 m segments following the curve.
    Rng rng(seed, 5);
    for (int i = countFor(rng, d.utilities_per_km, L); i > 0; --i) {
      const double s0 = rng.uniform(0, L), len = rng.uniform(150, 600);
      const double l = (rng.chance(0.5) ? 1 : -1) * rng.uniform(1.5, 5.0);
      const double depth = rng.uniform(0.8, 1.5), radius = rng.uniform(0.05, 0.2);
      const bool metal = rng.chance(0.5);
      for (double s = s0; s < std::min(L, s0 + len); s += 10.0) {
        Scatterer sc;
        sc.kind = ScattererKind::kSegment;
        sc.a = route.toWorld(s, l);
        sc.b = route.toWorld(std::min(L, s + 10.0), l);
        sc.type = "utility";
        sc.depth_m = depth;
        sc.radius_m = radius;
        sc.metal = metal;
        sc.eps_r = 1.0;
        push(sc);
      }
    }
  }
  {  // Rebar patches: transverse bars (12 mm) every 0.2 m, 5-8 cm deep, 3-10 m long.
    Rng rng(seed, 6);
    for (int i = countFor(rng, d.rebar_patches_per_km, L); i > 0; --i) {
      const double s0 = rng.uniform(0, L), len = rng.uniform(3.0, 10.0);
      const double depth = rng.uniform(0.05, 0.08), l0 = rng.uniform(-2.0, 2.0);
      for (double s = s0; s < std::min(L, s0 + len); s += 0.2) {
        Scatterer sc = segmentAt(route, s, l0, 0.5 * kPi, 3.0);
        sc.type = "rebar";
        sc.depth_m = depth;
        sc.radius_m = 0.006;
        sc.metal = true;
        push(sc);
      }
    }
  }
  return out;
}

ScattererIndex::ScattererIndex(const geo::Polyline& route, const std::vector<Scatterer>& scatterers,
                               double reach_m, double bucket_m)
    : bucket_m_(bucket_m) {
  buckets_.resize(static_cast<size_t>(route.length() / bucket_m) + 1);
  for (const Scatterer& sc : scatterers) {
    // Sample the object every 0.5 m, project each sample onto the route, and mark the
    // buckets within reach along s of every sample whose lateral distance is in reach.
    const double len = std::hypot(sc.b.x - sc.a.x, sc.b.y - sc.a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.5)));
    int lo = static_cast<int>(buckets_.size()), hi = -1;
    for (int i = 0; i <= steps; ++i) {
      const double u = static_cast<double>(i) / steps;
      const geo::Point2 p{sc.a.x + u * (sc.b.x - sc.a.x), sc.a.y + u * (sc.b.y - sc.a.y)};
      double s, l;
      route.project(p, &s, &l);
      if (std::fabs(l) > reach_m) continue;
      lo = std::min(lo, static_cast<int>((s - reach_m) / bucket_m));
      hi = std::max(hi, static_cast<int>((s + reach_m) / bucket_m));
    }
    lo = std::max(lo, 0);
    hi = std::min(hi, static_cast<int>(buckets_.size()) - 1);
    for (int b = lo; b <= hi; ++b) buckets_[b].push_back(sc.id);
  }
}

const std::vector<int>& ScattererIndex::near(double s) const {
  const int b = static_cast<int>(s / bucket_m_);
  if (b < 0 || b >= static_cast<int>(buckets_.size())) return empty_;
  return buckets_[b];
}

}  // namespace edenet::sim
