// The incremental forward equals the full forward of the same window, over a sequence of
// pushes, for every variant; the window is built by the package's own RollingWindow, so
// the z-score the engine folds into its cached responses is the one the pipeline uses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "edenet_localization/core/rolling_window.hpp"
#include "edenet_localization/model/edenet.hpp"
#include "edenet_localization/model/random_weights.hpp"

namespace {

edenet::EngineRequest requestFor(const edenet::EdenetArch& a) {
  edenet::EngineRequest r;
  r.channels = a.channels;
  r.depth_bins = a.depth_bins;
  r.length = a.length;
  return r;
}

// Raw columns with an offset and scale far from z-scored, and structure along depth.
std::vector<float> rawColumn(std::mt19937& rng, const edenet::EdenetArch& a, int t) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  std::vector<float> col(static_cast<size_t>(a.channels) * a.depth_bins);
  for (int c = 0; c < a.channels; ++c)
    for (int d = 0; d < a.depth_bins; ++d)
      col[c * a.depth_bins + d] = 3.0f + 2.0f * std::sin(0.3f * d + 0.05f * t + c) + 0.7f * n(rng);
  return col;
}

double maxAbsDiff(const std::vector<float>& x, const std::vector<float>& y) {
  double m = 0.0;
  for (size_t i = 0; i < x.size(); ++i) m = std::max(m, std::fabs(static_cast<double>(x[i]) - y[i]));
  return m;
}

void expectIncrementalEqualsFull(const edenet::EdenetArch& a, edenet::Normalization norm, int pushes) {
  const auto bytes = edenet::random_weights::encodeWeights(a, edenet::random_weights::randomTensors(a, 11), 1,
                                                edenet::normalizationName(norm));
  const auto w = edenet::parseWeightsFile("fixture", bytes);
  edenet::EdenetEngine incremental(w, requestFor(a)), full(w, requestFor(a));
  edenet::RollingWindow window(a.length, a.channels, a.depth_bins);
  std::mt19937 rng(5);
  std::vector<float> tensor(static_cast<size_t>(a.channels) * a.depth_bins * a.length);
  std::vector<float> d_inc(a.descriptor_dim), d_full(a.descriptor_dim), first(a.descriptor_dim);
  int produced = 0;
  double worst = 0.0, spread = 0.0;
  for (int t = 0; t < pushes; ++t) {
    const auto col = rawColumn(rng, a, t);
    window.push(col.data(), t, NAN);
    const bool ready = incremental.pushColumn(col.data(), d_inc.data());
    ASSERT_EQ(ready, window.full()) << "t=" << t;
    if (!ready) continue;
    window.copyTo(tensor.data(), norm);
    full.forward(tensor.data(), d_full.data());
    worst = std::max(worst, maxAbsDiff(d_inc, d_full));
    if (produced++ == 0) first = d_full;
    spread = std::max(spread, maxAbsDiff(first, d_full));
    double norm2 = 0.0;
    for (float v : d_full) norm2 += v * v;
    ASSERT_NEAR(norm2, 1.0, 1e-5);
  }
  EXPECT_EQ(produced, pushes - a.length + 1);
  EXPECT_LT(worst, 1e-5) << "incremental vs full";
  EXPECT_GT(spread, 1e-3) << "descriptors do not change as the window slides: the test would be vacuous";
}

}  // namespace

TEST(EdenetEngine, IncrementalEqualsFullGabor) {
  expectIncrementalEqualsFull(edenet::random_weights::smallArch("gabor", true, 2), edenet::Normalization::kZScore, 130);
}

TEST(EdenetEngine, IncrementalEqualsFullPlainConv) {
  // Free kernels are not zero-DC: the z-score offset term is non-zero and must be exact.
  expectIncrementalEqualsFull(edenet::random_weights::smallArch("conv", true, 2), edenet::Normalization::kZScore, 127);
}

TEST(EdenetEngine, IncrementalEqualsFullNoDaaNoPoolingNoNormalisation) {
  auto a = edenet::random_weights::smallArch("gabor", false, 1);
  a.pool_depth = 1;
  a.si_kernel1 = 3;
  expectIncrementalEqualsFull(a, edenet::Normalization::kNone, 106);
}

TEST(EdenetEngine, IncrementalEqualsFullTimePoolingFour) {
  auto a = edenet::random_weights::smallArch("conv", true, 4);
  a.kernel_sizes = {7, 3};
  a.daa_squeeze = "mean";
  expectIncrementalEqualsFull(a, edenet::Normalization::kZScore, 113);
}

TEST(EdenetEngine, ResetStartsOver) {
  const auto a = edenet::random_weights::smallArch();
  const auto w = edenet::parseWeightsFile("fixture", edenet::random_weights::randomWeightsBytes(a, 12));
  edenet::EdenetEngine e(w, requestFor(a));
  std::mt19937 rng(1);
  std::vector<std::vector<float>> cols;
  for (int t = 0; t < 2 * a.length; ++t) cols.push_back(rawColumn(rng, a, t));
  std::vector<float> once(a.descriptor_dim), again(a.descriptor_dim);
  for (int t = 0; t < a.length; ++t) e.pushColumn(cols[t].data(), once.data());
  for (int t = a.length; t < 2 * a.length - 3; ++t) e.pushColumn(cols[t].data(), again.data());
  e.reset();
  for (int t = 0; t < a.length - 1; ++t) EXPECT_FALSE(e.pushColumn(cols[t].data(), again.data()));
  EXPECT_TRUE(e.pushColumn(cols[a.length - 1].data(), again.data()));
  EXPECT_EQ(once, again);
}

// Columns pushed without a descriptor (a sweep that adds several) leave the engine where
// describing each would: the next descriptor is the same; describing before a full window
// is refused.
TEST(EdenetEngine, PushWithoutDescribingGivesTheSameNextDescriptor) {
  const auto a = edenet::random_weights::smallArch();
  const auto w = edenet::parseWeightsFile("fixture", edenet::random_weights::randomWeightsBytes(a, 14));
  edenet::EdenetEngine each(w, requestFor(a)), some(w, requestFor(a));
  std::mt19937 rng(4);
  std::vector<float> d_each(a.descriptor_dim), d_some(a.descriptor_dim);
  EXPECT_THROW(some.describe(d_some.data()), std::logic_error);
  for (int t = 0; t < 2 * a.length + 3; ++t) {
    const auto col = rawColumn(rng, a, t);
    each.pushColumn(col.data(), d_each.data());
    some.push(col.data());
    EXPECT_EQ(some.ready(), t + 1 >= a.length);
    if (t % 5 == 4 && some.ready()) {
      some.describe(d_some.data());
      EXPECT_EQ(d_each, d_some) << "column " << t;
    }
  }
}

// Several views aggregated together (the localizer's depth shifts) give each view's own
// descriptor.
TEST(EdenetEngine, AggregatingSeveralEmbeddingsGivesEachDescriptor) {
  const auto a = edenet::random_weights::smallArch();
  const auto w = edenet::parseWeightsFile("fixture", edenet::random_weights::randomWeightsBytes(a, 15));
  std::vector<edenet::EdenetEngine> views(3, edenet::EdenetEngine(w, requestFor(a)));
  std::mt19937 rng(5);
  std::vector<float> alone(3 * a.descriptor_dim), together(3 * a.descriptor_dim);
  for (int t = 0; t < a.length; ++t) {
    for (size_t v = 0; v < views.size(); ++v) {
      const auto col = rawColumn(rng, a, t);
      views[v].pushColumn(col.data(), alone.data() + v * a.descriptor_dim);
    }
  }
  Eigen::MatrixXf embeddings(views[0].embedding().size(), 3);
  for (int v = 0; v < 3; ++v) {
    views[v].embed();
    embeddings.col(v) = views[v].embedding();
  }
  views[0].aggregateMany(embeddings, together.data(), a.descriptor_dim);
  EXPECT_LT(maxAbsDiff(alone, together), 1e-6);
  EXPECT_GT(maxAbsDiff(std::vector<float>(alone.begin(), alone.begin() + a.descriptor_dim),
                       std::vector<float>(alone.begin() + a.descriptor_dim, alone.begin() + 2 * a.descriptor_dim)),
            1e-3);  // the views differ: the test would see a mix-up
}

TEST(EdenetEngine, ZScoreMakesDescriptorInvariantToOffsetAndGain) {
  // Known answer: with z-score normalisation, a * x + b (a > 0) gives the same window.
  const auto a = edenet::random_weights::smallArch("conv");
  const auto w = edenet::parseWeightsFile("fixture", edenet::random_weights::randomWeightsBytes(a, 13));
  edenet::EdenetEngine e1(w, requestFor(a)), e2(w, requestFor(a));
  std::mt19937 rng(2);
  std::vector<float> d1(a.descriptor_dim), d2(a.descriptor_dim);
  for (int t = 0; t < a.length; ++t) {
    auto col = rawColumn(rng, a, t);
    e1.pushColumn(col.data(), d1.data());
    for (float& v : col) v = 4.0f * v - 20.0f;
    e2.pushColumn(col.data(), d2.data());
  }
  EXPECT_LT(maxAbsDiff(d1, d2), 1e-5);
}

TEST(EdenetMacs, DefaultArchitectureMatchesThePythonCount) {
  // scripts/edenet/macs.py count_macs(EdenetConfig()) (also asserted in test_edenet_model.py).
  auto a = edenet::random_weights::smallArch();
  a.descriptor_dim = 256;
  const edenet::EdenetMacs m = edenet::countMacs(a);
  EXPECT_EQ(m.window, 7993472);
  EXPECT_EQ(m.column, 1315072);
  EXPECT_EQ(m.lgf_column, 16 * 32 * (15 * 15 + 9 * 9 + 5 * 5));
}
