#include "edenet_localization/model/gabor.hpp"

#include <cmath>
#include <stdexcept>

namespace edenet {

double gaborTheta(int k, int directions) { return k * M_PI / directions; }

std::vector<double> gaborKernel(int size, double theta, double lambda, double gamma, double phi,
                                double sigma) {
  if (size < 1 || size % 2 == 0) throw std::invalid_argument("gaborKernel: size must be odd");
  std::vector<double> g(static_cast<std::size_t>(size) * size);
  const double c = (size - 1) / 2.0, ct = std::cos(theta), st = std::sin(theta);
  double mean = 0.0;
  for (int i = 0; i < size; ++i) {
    for (int j = 0; j < size; ++j) {
      const double y = i - c, x = j - c;
      const double ip = y * ct + x * st, jp = -y * st + x * ct;
      const double v = -std::exp(-(ip * ip * gamma * gamma + jp * jp) / (2.0 * sigma * sigma)) *
                       std::cos(2.0 * M_PI * ip / lambda + phi);
      g[i * size + j] = v;
      mean += v;
    }
  }
  mean /= static_cast<double>(g.size());
  for (double& v : g) v -= mean;
  return g;
}

}  // namespace edenet
