// Smooth, spatially correlated random field f(s, l) with zero mean, standard deviation
// sigma and a Gaussian covariance exp(-ds^2/(2 Ls^2) - dl^2/(2 Ll^2)), built as a sum of
// random Fourier modes (spectral method, Shinozuka 1991): wavenumbers are drawn from the
// covariance's spectrum (Gaussian, std 1/L per axis), phases uniform. Any point can be
// evaluated on its own, so every run over the world sees the same field.
#pragma once

#include <cstdint>
#include <vector>

namespace edenet::sim {

class RandomField {
 public:
  RandomField() = default;
  RandomField(uint64_t seed, uint64_t stream, double sigma, double corr_along_m, double corr_across_m,
              int modes = 24);
  double operator()(double s, double l) const;
  double sigma() const { return sigma_; }

 private:
  struct Mode {
    double ks, kl, phase;
  };
  std::vector<Mode> modes_;
  double sigma_ = 0.0;
  double scale_ = 0.0;  // sigma * sqrt(2 / modes)
};

}  // namespace edenet::sim
