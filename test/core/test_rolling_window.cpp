#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "edenet_localization/core/rolling_window.hpp"

using edenet::Normalization;
using edenet::RollingWindow;

TEST(RollingWindow, KeepsTheNewestLColumnsInOrder) {
  RollingWindow w(3, 2, 2);  // L = 3, C = 2, D' = 2
  EXPECT_FALSE(w.full());
  for (int i = 0; i < 5; ++i) {
    const float col[4] = {10.0f * i, 10.0f * i + 1, 10.0f * i + 2, 10.0f * i + 3};
    w.push(col, 100.0 + i, 0.5 * i);
    EXPECT_EQ(w.size(), std::min(i + 1, 3));
  }
  EXPECT_TRUE(w.full());
  EXPECT_DOUBLE_EQ(w.fill(), 1.0);
  // Pushed 0..4: the window holds 2, 3, 4 with the oldest first.
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(w.column(i)[0], 10.0f * (i + 2));
    EXPECT_FLOAT_EQ(w.column(i)[3], 10.0f * (i + 2) + 3);
    EXPECT_DOUBLE_EQ(w.stamp(i), 100.0 + i + 2);
    EXPECT_DOUBLE_EQ(w.distance(i), 0.5 * (i + 2));
  }
}

TEST(RollingWindow, CopyToIsChannelDepthTimeWithTimeFastest) {
  RollingWindow w(4, 2, 3);
  for (int i = 0; i < 6; ++i) {
    float col[6];
    for (int k = 0; k < 6; ++k) col[k] = 100.0f * i + k;  // k = c * 3 + d
    w.push(col, i, 0.0);
  }
  std::vector<float> out(2 * 3 * 4);
  w.copyTo(out.data(), Normalization::kNone);
  for (int c = 0; c < 2; ++c)
    for (int d = 0; d < 3; ++d)
      for (int t = 0; t < 4; ++t)
        EXPECT_FLOAT_EQ(out[(c * 3 + d) * 4 + t], 100.0f * (t + 2) + c * 3 + d);
}

TEST(RollingWindow, RunningStatisticsMatchBruteForceAfterManyEvictions) {
  const int L = 7, C = 3, D = 5;
  RollingWindow w(L, C, D);
  std::mt19937 rng(42);
  std::normal_distribution<float> noise(3.0f, 2.0f);
  std::vector<std::vector<float>> history;
  for (int i = 0; i < 1000; ++i) {
    std::vector<float> col(C * D);
    for (float& v : col) v = noise(rng);
    history.push_back(col);
    w.push(col.data(), i, 0.0);
  }
  double sum = 0, sumsq = 0;
  for (int i = 1000 - L; i < 1000; ++i)
    for (float v : history[i]) {
      sum += v;
      sumsq += static_cast<double>(v) * v;
    }
  const double n = L * C * D, mean = sum / n;
  EXPECT_NEAR(w.mean(), mean, 1e-9);
  EXPECT_NEAR(w.stddev(), std::sqrt(sumsq / n - mean * mean), 1e-9);

  std::vector<float> out(L * C * D);
  w.copyTo(out.data(), Normalization::kZScore);
  double m = 0, s = 0;
  for (float v : out) m += v;
  m /= n;
  for (float v : out) s += (v - m) * (v - m);
  EXPECT_NEAR(m, 0.0, 1e-5);
  EXPECT_NEAR(std::sqrt(s / n), 1.0, 1e-5);
}

TEST(RollingWindow, ConstantWindowIsNotBlownUp) {
  RollingWindow w(2, 1, 2);
  const float col[2] = {0.0f, 0.0f};
  w.push(col, 0, 0);
  w.push(col, 1, 0);
  float out[4];
  w.copyTo(out, Normalization::kZScore);
  for (float v : out) EXPECT_FLOAT_EQ(v, 0.0f);
}

TEST(RollingWindow, ClearEmptiesAndCopyNeedsAFullWindow) {
  RollingWindow w(2, 1, 1);
  const float v = 1.0f;
  w.push(&v, 0, 0);
  float out[2];
  EXPECT_THROW(w.copyTo(out, Normalization::kNone), std::logic_error);
  w.push(&v, 1, 0);
  w.clear();
  EXPECT_EQ(w.size(), 0);
  EXPECT_DOUBLE_EQ(w.mean(), 0.0);
}
