// The LGF kernel against the paper's formula: fixed theta_k = k pi / n, zero DC, the
// rotation convention (theta = pi/2 is theta = 0 transposed), and one value by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "edenet_localization/model/gabor.hpp"

TEST(Gabor, ThetaIsKPiOverN) {
  EXPECT_DOUBLE_EQ(edenet::gaborTheta(0, 16), 0.0);
  EXPECT_DOUBLE_EQ(edenet::gaborTheta(4, 16), M_PI / 4);
  EXPECT_DOUBLE_EQ(edenet::gaborTheta(8, 16), M_PI / 2);
  EXPECT_DOUBLE_EQ(edenet::gaborTheta(3, 7), 3 * M_PI / 7);
}

TEST(Gabor, ZeroDcForManyParameters) {
  for (int k : {5, 9, 15, 35})
    for (int d = 0; d < 8; ++d) {
      const auto g = edenet::gaborKernel(k, edenet::gaborTheta(d, 8), 2.5 + d, 0.3 + 0.1 * d, 0.4 * d, 0.25 * k);
      const double sum = std::accumulate(g.begin(), g.end(), 0.0);
      double peak = 0.0;
      for (double v : g) peak = std::max(peak, std::fabs(v));
      EXPECT_NEAR(sum, 0.0, 1e-12 * g.size()) << "k=" << k << " d=" << d;
      EXPECT_GT(peak, 1e-3);  // not zero-DC by being zero
    }
}

TEST(Gabor, QuarterTurnIsTranspose) {
  const int k = 9;
  const auto g0 = edenet::gaborKernel(k, 0.0, 4.0, 0.6, 0.3, 2.0);
  const auto g90 = edenet::gaborKernel(k, M_PI / 2, 4.0, 0.6, 0.3, 2.0);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) EXPECT_NEAR(g90[i * k + j], g0[j * k + i], 1e-12);
}

TEST(Gabor, ValueByHand) {
  // K = 3, theta = 0: i' = i, j' = j on centred coordinates {-1, 0, 1}; lambda = 4 makes
  // cos(2 pi i / 4) = 0 at i = +-1, so only the middle row is non-zero before the DC
  // removal: LG(0, j) = -exp(-j^2 / (2 sigma^2)).
  const double s = 1.0;
  const auto g = edenet::gaborKernel(3, 0.0, 4.0, 0.5, 0.0, s);
  const double e1 = std::exp(-1.0 / (2 * s * s));
  const double mean = -(1.0 + 2 * e1) / 9.0;
  EXPECT_NEAR(g[1 * 3 + 1], -1.0 - mean, 1e-12);
  EXPECT_NEAR(g[1 * 3 + 0], -e1 - mean, 1e-12);
  EXPECT_NEAR(g[0 * 3 + 1], 0.0 - mean, 1e-12);
  EXPECT_NEAR(g[2 * 3 + 2], 0.0 - mean, 1e-12);
}
