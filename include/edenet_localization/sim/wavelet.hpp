// The radar pulse as received: a Ricker wavelet (second derivative of a Gaussian) with
// peak frequency f, r(t) = (1 - 2 (pi f t)^2) exp(-(pi f t)^2), tabulated once at 1/32 of
// a sample so that adding an echo at a fractional time costs a table read per sample
// (no exp per sample). The support is |t| <= 1/f (the envelope there is exp(-pi^2) ~ 5e-5).
#pragma once

#include <vector>

namespace edenet::sim {

class WaveletTable {
 public:
  WaveletTable() = default;
  WaveletTable(double freq_mhz, double sample_interval_ns, int oversample = 32);
  /// trace[k] += amp * r(k * dt - t_ns), for the samples inside the support.
  void add(float* trace, int samples, double t_ns, double amp) const;
  /// The exact wavelet (for tests): r(t) at t ns.
  double exact(double t_ns) const;
  double halfSupportNs() const { return half_ns_; }

 private:
  double freq_ghz_ = 0.4, dt_ = 0.1, half_ns_ = 2.5;
  int over_ = 32, centre_ = 0;
  std::vector<float> table_;
};

}  // namespace edenet::sim
