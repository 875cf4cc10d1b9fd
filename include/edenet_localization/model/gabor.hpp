// The paper's learnable Gabor kernel, evaluated once at load time (the engine then runs it
// as a plain K x K kernel). Rows i are depth, columns j are time, both centred at (K-1)/2.
#pragma once

#include <vector>

namespace edenet {

/// theta_k = k * pi / n: the bank's fixed directions (learning theta over-fits, the paper says).
double gaborTheta(int k, int directions);

/// LG(i, j) = -exp(-(i'^2 gamma^2 + j'^2) / (2 sigma^2)) cos(2 pi i' / lambda + phi),
/// i' = i cos(theta) + j sin(theta), j' = -i sin(theta) + j cos(theta), minus its mean (zero
/// DC). Returns K*K values, row-major [i][j]. K must be odd.
std::vector<double> gaborKernel(int size, double theta, double lambda, double gamma, double phi,
                                double sigma);

}  // namespace edenet
