#include "edenet_localization/sim/soil.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace edenet::sim {

std::vector<SoilLayer> defaultRoadLayers() {
  // Values from standard GPR tables (Daniels 2004, Table 4.2; Saarenketo 2006 for roads)
  // at ~400 MHz, dry season. Attenuation is one-way amplitude loss.
  return {
      // name, eps, att, thickness, sigma, corr along/across, wetting, eps sigma, corr
      {"asphalt", 5.0, 2.0, 0.08, 0.015, 60.0, 15.0, 0.3, 0.02, 30.0, 10.0},
      {"granular_base", 7.0, 4.0, 0.30, 0.06, 40.0, 8.0, 1.0, 0.04, 15.0, 5.0},
      {"subgrade", 10.0, 8.0, 0.80, 0.25, 25.0, 6.0, 1.0, 0.06, 12.0, 4.0},
      {"natural_soil", 14.0, 15.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.06, 12.0, 4.0},
  };
}

Soil::Soil(std::vector<SoilLayer> layers, uint64_t seed) : layers_(std::move(layers)) {
  if (layers_.empty() || layers_.size() > static_cast<size_t>(kMaxLayers))
    throw std::invalid_argument("Soil needs 1.." + std::to_string(kMaxLayers) + " layers");
  for (size_t k = 0; k + 1 < layers_.size(); ++k)
    thickness_.emplace_back(seed, 100 + k, layers_[k].thickness_sigma_m, layers_[k].corr_along_m,
                            layers_[k].corr_across_m);
  for (size_t k = 0; k < layers_.size(); ++k)
    eps_.emplace_back(seed, 150 + k, layers_[k].eps_sigma_rel, layers_[k].eps_corr_along_m,
                      layers_[k].eps_corr_across_m);
}

void Soil::indexFactors(double s, double l, double* f) const {
  for (size_t k = 0; k < eps_.size(); ++k) f[k] = std::sqrt(std::max(0.5, 1.0 + eps_[k](s, l)));
}

void Soil::interfaceDepths(double s, double l, double* z) const {
  double depth = 0.0;
  for (size_t k = 0; k < thickness_.size(); ++k) {
    // A layer never vanishes completely: a 1 cm floor keeps the order of interfaces.
    depth += std::max(0.01, layers_[k].thickness_m + thickness_[k](s, l));
    z[k] = depth;
  }
}

Medium::Medium(const Soil& soil, const Condition& condition) : soil_(&soil), cond_(condition) {
  const double z_max = 8.0;
  cells_ = static_cast<int>(z_max / dz_);
  for (int k = 0; k < soil.count(); ++k) {
    std::vector<float> t(cells_ + 1), a(cells_ + 1), s(cells_ + 1);
    double ct = 0, ca = 0, cs = 0;
    for (int i = 0; i < cells_; ++i) {
      const double zm = (i + 0.5) * dz_;  // midpoint rule; the frost front lies on a node
      const double nk = n(k, zm);
      ct += nk * dz_;
      ca += att(k, zm) * dz_;
      cs += dz_ / nk;
      t[i + 1] = static_cast<float>(ct);
      a[i + 1] = static_cast<float>(ca);
      s[i + 1] = static_cast<float>(cs);
    }
    t_.push_back(std::move(t));
    a_.push_back(std::move(a));
    s_.push_back(std::move(s));
  }
}

double Medium::n(int k, double z) const {
  const SoilLayer& L = soil_->layers()[k];
  double eps = L.eps_r;
  if (cond_.wet_delta_eps > 0) eps += L.wet_susceptibility * cond_.wet_delta_eps * std::exp(-z / cond_.wet_decay_m);
  if (z < cond_.frost_depth_m) eps -= L.wet_susceptibility * cond_.frozen_eps_drop * (eps - 1.0);
  return std::sqrt(eps);
}

double Medium::att(int k, double z) const {
  const SoilLayer& L = soil_->layers()[k];
  double a = L.att_db_per_m;
  if (cond_.wet_delta_att_db_per_m > 0)
    a += L.wet_susceptibility * cond_.wet_delta_att_db_per_m * std::exp(-z / cond_.wet_decay_m);
  if (z < cond_.frost_depth_m) a *= 1.0 - 0.6 * L.wet_susceptibility;
  return a;
}

void Medium::integrals(int k, double z, double* t, double* a, double* s) const {
  // Linear interpolation between nodes; beyond the table the deepest value extends.
  double x = std::clamp(z / dz_, 0.0, static_cast<double>(cells_));
  int i = std::min(static_cast<int>(x), cells_ - 1);
  const double f = x - i;
  const std::vector<float>&T = t_[k], &A = a_[k], &S = s_[k];
  *t = T[i] + f * (T[i + 1] - T[i]);
  *a = A[i] + f * (A[i + 1] - A[i]);
  *s = S[i] + f * (S[i + 1] - S[i]);
  if (z > cells_ * dz_) {  // deeper than the table: the bottom cell's values continue
    const double extra = z - cells_ * dz_, nz = n(k, z);
    *t += nz * extra;
    *a += att(k, z) * extra;
    *s += extra / nz;
  }
}

void Column::build(const Medium& m, double s, double l) {
  layers = m.soil().count();
  double z[kMaxLayers];
  m.soil().interfaceDepths(s, l, z);
  top[0] = 0.0;
  for (int k = 1; k < layers; ++k) top[k] = z[k - 1];
  top[layers] = 1e9;
  t_cum[0] = a_cum[0] = s_cum[0] = 0.0;
  n_breaks = 0;
  m.soil().indexFactors(s, l, factor.data());
  for (int k = 0; k + 1 < layers; ++k) {
    double t0, a0, s0, t1, a1, s1;
    m.integrals(k, top[k], &t0, &a0, &s0);
    m.integrals(k, top[k + 1], &t1, &a1, &s1);
    t_cum[k + 1] = t_cum[k] + (t1 - t0) * factor[k];
    a_cum[k + 1] = a_cum[k] + a1 - a0;
    s_cum[k + 1] = s_cum[k] + (s1 - s0) / factor[k];
  }
  // Breaks: every interface, and the freezing front inside whichever layer holds it.
  const double zf = m.frostDepth();
  bool frost_done = zf <= 0.0;
  for (int k = 1; k < layers; ++k) {
    if (!frost_done && zf < top[k]) {
      const int kf = k - 1;
      breaks[n_breaks++] = {zf, n(m, kf, zf - 1e-6), n(m, kf, zf + 1e-6)};
      frost_done = true;
    }
    breaks[n_breaks++] = {top[k], n(m, k - 1, top[k]), n(m, k, top[k])};
  }
  if (!frost_done) breaks[n_breaks++] = {zf, n(m, layers - 1, zf - 1e-6), n(m, layers - 1, zf + 1e-6)};
}

int Column::layerAt(double z) const {
  int k = 0;
  while (k + 1 < layers && z >= top[k + 1]) ++k;
  return k;
}

void Column::integrals(const Medium& m, double z, double* t, double* a, double* s) const {
  const int k = layerAt(z);
  double t0, a0, s0, t1, a1, s1;
  m.integrals(k, top[k], &t0, &a0, &s0);
  m.integrals(k, z, &t1, &a1, &s1);
  *t = t_cum[k] + (t1 - t0) * factor[k];
  *a = a_cum[k] + a1 - a0;
  *s = s_cum[k] + (s1 - s0) / factor[k];
}

double Column::transmission(double z) const {
  double f = 1.0;
  for (int b = 0; b < n_breaks && breaks[b].z < z; ++b) {
    const double r = breaks[b].r();
    f *= 1.0 - r * r;
  }
  return f;
}

}  // namespace edenet::sim
