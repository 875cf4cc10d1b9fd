// Layered ground: layers whose interface depths vary smoothly in both directions, each
// with its own relative permittivity eps_r, attenuation and wetting susceptibility;
// the weather condition modifies them with depth (conditions.hpp).
//
// Wave physics used (docs/simulator.md):
//   refractive index n = sqrt(eps_r), speed v = c / n
//   one-way vertical time to depth z:   tau(z) = (1/c) * integral_0^z n(z') dz'
//   one-way attenuation to z (dB):      a(z)   = integral_0^z att(z') dz'
//   Newman (1973) normal-incidence spreading length for layered media:
//                                       L(z)   = h_air + integral_0^z dz' / n(z')
//   normal-incidence reflection         R = (n_above - n_below) / (n_above + n_below)
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/sim/conditions.hpp"
#include "edenet_localization/sim/random_field.hpp"

namespace edenet::sim {

constexpr double kC = 0.299792458;  ///< speed of light, m/ns
constexpr int kMaxLayers = 6;

struct SoilLayer {
  std::string name;
  double eps_r = 6.0;
  double att_db_per_m = 5.0;     ///< one-way amplitude attenuation at the centre frequency
  double thickness_m = 0.3;      ///< mean; ignored for the last layer (a half-space)
  double thickness_sigma_m = 0;  ///< std of the thickness field
  double corr_along_m = 30.0;    ///< correlation length along the route
  double corr_across_m = 8.0;    ///< ... and across it
  double wet_susceptibility = 1.0;  ///< 0 impermeable .. 1 granular (see Condition)
  /// Lateral heterogeneity of eps_r (moisture, compaction): relative std of a field with
  /// correlation lengths eps_corr_along_m / eps_corr_across_m. 0: uniform layer.
  double eps_sigma_rel = 0.0;
  double eps_corr_along_m = 15.0;
  double eps_corr_across_m = 5.0;
};

/// The layers of a world and their thickness fields (route coordinates s, l).
class Soil {
 public:
  Soil() = default;
  Soil(std::vector<SoilLayer> layers, uint64_t seed);
  const std::vector<SoilLayer>& layers() const { return layers_; }
  int count() const { return static_cast<int>(layers_.size()); }
  /// Depth of the bottom of layers 0..count()-2 at (s, l); z[k] increasing.
  void interfaceDepths(double s, double l, double* z) const;
  /// Local index factor of each layer at (s, l): n = n_layer * f[k], f = sqrt(1 + d_eps).
  void indexFactors(double s, double l, double* f) const;

 private:
  std::vector<SoilLayer> layers_;
  std::vector<RandomField> thickness_, eps_;
};

/// Soil under one condition, as depth tables per layer (built once per run).
class Medium {
 public:
  Medium(const Soil& soil, const Condition& condition);
  const Soil& soil() const { return *soil_; }
  const Condition& condition() const { return cond_; }
  /// Local index / attenuation of layer k at depth z (condition applied).
  double n(int k, double z) const;
  double att(int k, double z) const;
  /// Integrals from 0 to z of n, att and 1/n, as if the whole column were layer k.
  void integrals(int k, double z, double* t, double* a, double* s) const;
  double frostDepth() const { return cond_.frost_depth_m; }

 private:
  const Soil* soil_;
  Condition cond_;
  double dz_ = 0.005;
  int cells_ = 0;
  std::vector<std::vector<float>> t_, a_, s_;  // per layer, cumulative at grid nodes
};

/// A reflecting discontinuity of n(z) in one column (layer interface or freezing front).
struct Break {
  double z = 0.0;
  double n_above = 1.0, n_below = 1.0;
  double r() const { return (n_above - n_below) / (n_above + n_below); }
};

/// One vertical column of ground below a channel: interfaces, breaks and integrals.
struct Column {
  int layers = 0;
  std::array<double, kMaxLayers + 1> top{};      ///< top depth of each layer (top[0] = 0)
  std::array<double, kMaxLayers + 1> t_cum{}, a_cum{}, s_cum{};  // integrals at each top
  std::array<double, kMaxLayers + 1> factor{};  ///< lateral index factor per layer
  std::array<Break, kMaxLayers + 1> breaks{};
  int n_breaks = 0;

  void build(const Medium& m, double s, double l);
  int layerAt(double z) const;
  /// Local refractive index in layer k at depth z (condition and heterogeneity applied).
  double n(const Medium& m, int k, double z) const { return m.n(k, z) * factor[k]; }
  /// Integrals 0..z: t = int n dz (m), a = int att dz (dB), s = int dz / n (m).
  void integrals(const Medium& m, double z, double* t, double* a, double* s) const;
  /// Two-way transmission factor prod (1 - R^2) over the breaks above z.
  double transmission(double z) const;
};

/// The default road section of a world: asphalt, granular base, subgrade, natural soil.
std::vector<SoilLayer> defaultRoadLayers();

}  // namespace edenet::sim
