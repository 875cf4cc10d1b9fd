#include "edenet_localization/sim/random_field.hpp"

#include <cmath>

#include "edenet_localization/sim/rng.hpp"

namespace edenet::sim {

RandomField::RandomField(uint64_t seed, uint64_t stream, double sigma, double corr_along_m,
                         double corr_across_m, int modes)
    : sigma_(sigma), scale_(sigma * std::sqrt(2.0 / modes)) {
  Rng rng(seed, stream);
  for (int i = 0; i < modes; ++i)
    modes_.push_back({rng.normal() / corr_along_m, rng.normal() / corr_across_m, rng.uniform(0.0, 6.283185307179586)});
}

double RandomField::operator()(double s, double l) const {
  if (sigma_ == 0.0) return 0.0;
  double sum = 0.0;
  for (const Mode& m : modes_) sum += std::cos(m.ks * s + m.kl * l + m.phase);
  return scale_ * sum;
}

}  // namespace edenet::sim
