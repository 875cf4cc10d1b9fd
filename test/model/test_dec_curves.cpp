// DEC's energy curves against hand-computed answers, the z-score's invariance, and the
// place describer's fusion (views share the curves of the columns as recorded). Parity with
// the evaluation's Python is test/python/test_edenet_parity.py.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/core/channel_shift.hpp"
#include "edenet_localization/model/dec_curves.hpp"
#include "edenet_localization/model/place_describer.hpp"
#include "edenet_localization/model/random_weights.hpp"

namespace {

using edenet::DecCurves;

// 2 channels x 16 bins (8 bands of 2) x 50 columns (25 segments of 2): every value 1, band
// 0 of channel 0 at 3 and of channel 1 at 1, so band 0's channel-mean energy is 5 per bin.
TEST(DecCurves, EnergyOfKnownBandsUnnormalised) {
  DecCurves dec(2, 16, 50, false);
  ASSERT_EQ(dec.bands(), 8);
  ASSERT_EQ(dec.segments(), 25);
  std::vector<float> col(32, 1.0f), out(dec.dim());
  col[0] = col[1] = 3.0f;
  for (int t = 0; t < 50; ++t) {
    EXPECT_FALSE(dec.describe(out.data())) << t;
    dec.pushColumn(col.data());
  }
  ASSERT_TRUE(dec.describe(out.data()));
  // A cell is 2 bins x 2 columns: band 0 holds 4 x 5 = 20, the others 4 x 1 = 4.
  const double a = std::log1p(20.0), b = std::log1p(4.0), mean = (25 * a + 175 * b) / 200;
  const double norm = std::sqrt(25 * (a - mean) * (a - mean) + 175 * (b - mean) * (b - mean));
  for (int g = 0; g < 25; ++g) EXPECT_NEAR(out[g], (a - mean) / norm, 1e-6) << g;
  for (int i = 25; i < 200; ++i) EXPECT_NEAR(out[i], (b - mean) / norm, 1e-6) << i;
}

TEST(DecCurves, ZScoreIgnoresOffsetAndScaleAndSegmentsFollowTheWindow) {
  DecCurves plain(3, 64, 100, true), scaled(3, 64, 100, true);
  std::vector<float> col(3 * 64), moved(col.size()), a(plain.dim()), b(plain.dim());
  for (int t = 0; t < 160; ++t) {
    for (size_t k = 0; k < col.size(); ++k) col[k] = std::sin(0.37f * k + 0.11f * t) + (t % 40 < 3 ? 4.0f : 0.0f);
    for (size_t k = 0; k < col.size(); ++k) moved[k] = 7.0f * col[k] - 30.0f;
    plain.pushColumn(col.data());
    scaled.pushColumn(moved.data());
  }
  ASSERT_TRUE(plain.describe(a.data()));
  ASSERT_TRUE(scaled.describe(b.data()));
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-4) << i;
  EXPECT_NEAR(std::inner_product(a.begin(), a.end(), a.begin(), 0.0), 1.0, 1e-5);
  // The loud columns (t % 40 < 3: 80-82 and 120-122, at 20-22 and 60-62 of the window
  // 60-159) lift segments 5 and 15 (4 columns each) in every band above segments 0 and 10.
  for (int band = 0; band < 8; ++band) {
    EXPECT_GT(a[band * 25 + 5], a[band * 25 + 0] + 0.05) << band;
    EXPECT_GT(a[band * 25 + 15], a[band * 25 + 10] + 0.05) << band;
  }
  plain.reset();
  EXPECT_FALSE(plain.describe(a.data()));
}

TEST(DecCurves, OddSizesSplitByTheLargestDivisor) {
  EXPECT_EQ(edenet::decBands(64), 8);
  EXPECT_EQ(edenet::decBands(30), 6);
  EXPECT_EQ(edenet::decBands(7), 7);
  EXPECT_EQ(edenet::decSegments(100), 25);
  EXPECT_EQ(edenet::decSegments(64), 16);
  EXPECT_EQ(edenet::decSegments(97), 1);
}

TEST(DescriptorConfig, WeightRangeAndCanonicalName) {
  edenet::DescriptorConfig c;
  EXPECT_EQ(c.validate(), "");
  EXPECT_EQ(c.canonical(64, 100), "edenet");  // the name of every map before the fusion
  c.dec_weight = 0.3;
  EXPECT_EQ(c.canonical(64, 100), "edenet*dec(weight=0.3,bands=8,segments=25)");
  for (double bad : {-0.1, 1.0, std::nan("")}) {
    c.dec_weight = bad;
    EXPECT_NE(c.validate().find("descriptor_dec_weight"), std::string::npos) << bad;
  }
}

TEST(PlaceDescriber, FusedViewsShareTheCurvesOfTheColumnsAsRecorded) {
  const edenet::EdenetArch a = edenet::random_weights::smallArch();  // 11 x 64 x 100, d = 64
  const auto w = edenet::parseWeightsFile(
      "fixture", edenet::random_weights::randomWeightsBytes(a, 3));
  edenet::EngineRequest r;
  r.channels = a.channels;
  r.depth_bins = a.depth_bins;
  r.length = a.length;
  edenet::DescriptorConfig alone, fused;
  fused.dec_weight = 0.36;
  edenet::PlaceDescriber plain(w, r, alone, {0.0, 1.5}), both(w, r, fused, {0.0, 1.5});
  DecCurves dec(a.channels, a.depth_bins, a.length, true);
  ASSERT_EQ(plain.dim(), 64);
  ASSERT_EQ(both.dim(), 64 + dec.dim());
  ASSERT_EQ(edenet::PlaceDescriber::dimFor(w, r, fused), both.dim());
  std::vector<float> col(11 * 64), p(2 * plain.dim()), f(2 * both.dim()), curves(dec.dim());
  bool produced = false;
  for (int t = 0; t < 105; ++t) {
    for (size_t k = 0; k < col.size(); ++k) col[k] = std::cos(0.05f * k * (1 + t % 3) + t) + 0.02f * (k % 64);
    const bool x = plain.pushColumn(col.data(), p.data());
    ASSERT_EQ(x, both.pushColumn(col.data(), f.data()));
    dec.pushColumn(col.data());
    produced = x;
  }
  ASSERT_TRUE(produced);
  ASSERT_TRUE(dec.describe(curves.data()));
  for (int v = 0; v < 2; ++v) {
    const float* e = &p[v * plain.dim()];
    const float* g = &f[v * both.dim()];
    for (int i = 0; i < 64; ++i) EXPECT_NEAR(g[i], 0.8f * e[i], 1e-6) << v << " " << i;
    for (int i = 0; i < dec.dim(); ++i) EXPECT_NEAR(g[64 + i], 0.6f * curves[i], 1e-6) << v << " " << i;
  }
  // The shifted view's EDENet part differs from the unshifted one's: the views are distinct.
  double differ = 0.0;
  for (int i = 0; i < 64; ++i) differ = std::max(differ, std::fabs(static_cast<double>(p[i]) - p[plain.dim() + i]));
  EXPECT_GT(differ, 1e-4);
}

TEST(PlaceDescriber, AChannelShiftedViewIsThePlainViewOfTheShiftedColumns) {
  const edenet::EdenetArch a = edenet::random_weights::smallArch();  // 11 x 64 x 100
  const auto w = edenet::parseWeightsFile("fixture", edenet::random_weights::randomWeightsBytes(a, 5));
  edenet::EngineRequest r;
  r.channels = a.channels;
  r.depth_bins = a.depth_bins;
  r.length = a.length;
  const edenet::DescriptorConfig alone;
  // Views: depth 0, depth 1.5 bins, then channels +2 and -1.
  edenet::PlaceDescriber views(w, r, alone, {0.0, 1.5}, {2, -1}), plain(w, r, alone, {0.0});
  edenet::PlaceDescriber right(w, r, alone, {0.0}), left(w, r, alone, {0.0});
  ASSERT_EQ(views.views(), 4);
  const int d = views.dim();
  std::vector<float> col(11 * 64), moved(col.size()), out(4 * d), p(d), pr(d), pl(d);
  bool produced = false;
  for (int t = 0; t < 103; ++t) {
    for (size_t k = 0; k < col.size(); ++k) col[k] = std::sin(0.07f * k + 0.3f * t) + 0.01f * (k / 64);
    produced = views.pushColumn(col.data(), out.data());
    ASSERT_EQ(produced, plain.pushColumn(col.data(), p.data()));
    edenet::shiftChannels(col.data(), 11, 64, 2, moved.data());
    right.pushColumn(moved.data(), pr.data());
    edenet::shiftChannels(col.data(), 11, 64, -1, moved.data());
    left.pushColumn(moved.data(), pl.data());
  }
  ASSERT_TRUE(produced);
  for (int i = 0; i < d; ++i) {
    EXPECT_EQ(out[i], p[i]) << i;
    EXPECT_EQ(out[2 * d + i], pr[i]) << i;
    EXPECT_EQ(out[3 * d + i], pl[i]) << i;
  }
  // A shift the array cannot take is refused with the key a user sets.
  for (const int bad : {0, 11, -11}) {
    try {
      edenet::PlaceDescriber x(w, r, alone, {0.0}, {bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("search_channel_shifts"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
