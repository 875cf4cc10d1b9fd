// The scan core end to end: validation, preprocessing, resampling, resets.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "edenet_localization/core/scan_pipeline.hpp"
#include "sweep_fixtures.hpp"

using edenet::PreprocessConfig;
using edenet::ResetReason;
using edenet::ScanPipeline;
using edenet::Sweep;
using edenet::SweepFault;
using edenet::WindowConfig;
using edenet::testing::makeSweep;

namespace {

constexpr int kBins = 64;

PreprocessConfig linearPreprocessing() {
  // Every step linear in the data, so blending sweeps and preprocessing commute.
  // Bins of 0.47 ns and a dewow window of 8 ns keep echoes with periods of 1-8 ns.
  PreprocessConfig p;
  p.dewow_window_ns = 8.0;
  p.time_zero_mode = edenet::TimeZeroMode::kFixed;
  p.time_zero_ns = 1.0;
  p.crop_end_ns = 30.0;
  p.depth_bins = kBins;
  p.gain_linear_per_ns = 0.1;
  p.gain_exp_db_per_ns = 0.0;
  return p;
}

WindowConfig timeWindow(int length) {
  WindowConfig w;
  w.length = length;
  w.spacing_m = 0.0;
  return w;
}

WindowConfig distanceWindow(int length, double spacing) {
  WindowConfig w;
  w.length = length;
  w.spacing_m = spacing;
  return w;
}

// The ground seen at along-track position x (metres): smooth features, 3 x 369.
Sweep groundAt(double x, double stamp, bool linear) {
  return makeSweep(3, 369, 0.1, stamp, [x, linear](int c, int d) {
    // Linear in x (not in depth): preprocessing, itself linear, commutes with blending.
    if (linear) return static_cast<float>(std::sin(0.2 * d + c) + 0.3 * x * std::cos(0.13 * d));
    return static_cast<float>(std::sin(0.8 * x + 0.05 * d + c) + 0.5 * std::cos(0.3 * x * (c + 1) - 0.02 * d));
  });
}

// Drives over [0, x_end] at `speed` (m/s) with sweeps at `rate` Hz; stops as soon as the
// column at x_end has entered the window.
void drive(ScanPipeline& pipe, double speed, double rate, double x_end, bool linear) {
  for (int i = 0;; ++i) {
    const double t = i / rate, x = speed * t;
    pipe.push(groundAt(x, t, linear), x);
    const auto& w = pipe.window();
    if (w.size() > 0 && w.distance(w.size() - 1) >= x_end - 1e-9) return;
    ASSERT_LT(x, x_end + 1.0) << "never reached the end";
  }
}

}  // namespace

TEST(ScanPipeline, TimeModeFillsWithPreprocessedSweeps) {
  ScanPipeline pipe(linearPreprocessing(), timeWindow(100));
  edenet::Preprocessor reference(linearPreprocessing());
  std::vector<float> expected(3 * kBins);
  for (int i = 0; i < 100; ++i) {
    const Sweep s = groundAt(0.05 * i, i / 126.0, false);
    const edenet::PushResult r = pipe.push(s);
    ASSERT_TRUE(r.accepted);
    EXPECT_EQ(r.columns_added, 1);
    EXPECT_EQ(r.reset, ResetReason::kNone);
    EXPECT_EQ(pipe.ready(), i == 99);
    reference.apply(s, expected.data());
    const float* newest = pipe.window().column(pipe.window().size() - 1);
    for (size_t k = 0; k < expected.size(); ++k) ASSERT_FLOAT_EQ(newest[k], expected[k]);
  }
  std::vector<float> tensor(3 * kBins * 100);
  pipe.copyWindow(tensor.data());  // z-scored by default
  double mean = 0;
  for (float v : tensor) mean += v;
  EXPECT_NEAR(mean / tensor.size(), 0.0, 1e-5);
}

TEST(ScanPipeline, SweepStrideKeepsEveryNth) {
  WindowConfig w = timeWindow(10);
  w.sweep_stride = 3;
  ScanPipeline pipe(linearPreprocessing(), w);
  int added = 0;
  for (int i = 0; i < 12; ++i) added += pipe.push(groundAt(i, i * 0.01, true)).columns_added;
  EXPECT_EQ(added, 4);  // sweeps 0, 3, 6, 9
  EXPECT_DOUBLE_EQ(pipe.window().stamp(1), 0.03);
}

// The core promise of distance resampling: the same ground gives the same window at any
// speed. With ground linear in x the blend is exact; with smooth ground it is close.
TEST(ScanPipeline, DistanceResamplingGivesSameWindowAtTwoSpeeds) {
  for (bool linear : {true, false}) {
    ScanPipeline slow(linearPreprocessing(), distanceWindow(100, 0.05));
    ScanPipeline fast(linearPreprocessing(), distanceWindow(100, 0.05));
    drive(slow, 1.0, 126.0, 10.0, linear);   // 7.9 mm per sweep
    drive(fast, 5.3, 126.0, 10.0, linear);   // 42 mm per sweep
    ASSERT_TRUE(slow.ready());
    ASSERT_TRUE(fast.ready());
    double worst = 0, scale = 0;
    for (int i = 0; i < 100; ++i) {
      EXPECT_NEAR(slow.window().distance(i), 5.05 + 0.05 * i, 1e-9);
      EXPECT_NEAR(fast.window().distance(i), slow.window().distance(i), 1e-9);
      for (int k = 0; k < 3 * kBins; ++k) {
        const float a = slow.window().column(i)[k], b = fast.window().column(i)[k];
        worst = std::max(worst, static_cast<double>(std::fabs(a - b)));
        scale = std::max(scale, static_cast<double>(std::fabs(a)));
      }
    }
    EXPECT_GT(scale, 0.5);  // the windows hold real contrast, not preprocessed-away zeros
    if (linear) {
      EXPECT_LT(worst, 1e-4 * scale) << "linear ground";
    } else {
      EXPECT_LT(worst, 0.02 * scale) << "smooth ground";
    }
  }
  // Without distance resampling the two speeds put different ground in the window.
  ScanPipeline slow(linearPreprocessing(), timeWindow(100));
  ScanPipeline fast(linearPreprocessing(), timeWindow(100));
  for (int i = 0; i < 100; ++i) {
    slow.push(groundAt(i / 126.0, i / 126.0, false));
    fast.push(groundAt(5.3 * i / 126.0, i / 126.0, false));
  }
  double differs = 0;
  for (int k = 0; k < 3 * kBins; ++k) differs += std::fabs(slow.window().column(99)[k] - fast.window().column(99)[k]);
  EXPECT_GT(differs, 1.0);
}

TEST(ScanPipeline, StandingStillAddsNoColumns) {
  ScanPipeline pipe(linearPreprocessing(), distanceWindow(10, 0.1));
  EXPECT_EQ(pipe.push(groundAt(0, 0.0, true), 0.0).columns_added, 1);  // on the grid
  for (int i = 1; i < 20; ++i) EXPECT_EQ(pipe.push(groundAt(0, i * 0.01, true), 0.0).columns_added, 0);
  EXPECT_EQ(pipe.push(groundAt(0.25, 0.2, true), 0.25).columns_added, 2);  // 0.1 and 0.2
}

TEST(ScanPipeline, RejectsBadSweepsWithoutTouchingTheWindow) {
  ScanPipeline pipe(linearPreprocessing(), timeWindow(10));
  pipe.push(groundAt(0, 0.0, true));
  Sweep bad = groundAt(0, 0.01, true);
  bad.data.resize(10);
  const edenet::PushResult r = pipe.push(bad);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.fault, SweepFault::kSizeMismatch);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(pipe.window().size(), 1);

  ScanPipeline by_distance(linearPreprocessing(), distanceWindow(10, 0.1));
  const edenet::PushResult missing = by_distance.push(groundAt(0, 0.0, true));
  EXPECT_FALSE(missing.accepted);
  EXPECT_EQ(missing.fault, SweepFault::kMissingDistance);
}

// Every reset cause: the window empties, the offending sweep starts the new window and
// the result says why.
TEST(ScanPipeline, EveryResetCauseIsReported) {
  struct Case {
    const char* name;
    ResetReason reason;
    std::function<void(Sweep&, double&)> spoil;
  };
  const std::vector<Case> cases = {
      {"channels", ResetReason::kShapeChange, [](Sweep& s, double&) { s = makeSweep(4, 369, 0.1, s.stamp, [](int, int) { return 1.0f; }); }},
      {"samples", ResetReason::kShapeChange, [](Sweep& s, double&) { s = makeSweep(3, 200, 0.1, s.stamp, [](int, int) { return 1.0f; }); }},
      {"interval", ResetReason::kShapeChange, [](Sweep& s, double&) { s.sample_interval_ns = 0.2; }},
      {"backwards", ResetReason::kBackwardsStamp, [](Sweep& s, double&) { s.stamp -= 1.0; }},
      {"repeated", ResetReason::kBackwardsStamp, [](Sweep& s, double&) { s.stamp -= 0.01; }},
      {"gap", ResetReason::kTimeGap, [](Sweep& s, double&) { s.stamp += 0.6; }},
      {"odometry reset", ResetReason::kDistanceBackwards, [](Sweep&, double& x) { x -= 1.0; }},
      {"odometry jump", ResetReason::kDistanceJump, [](Sweep&, double& x) { x += 5.0; }},
  };
  for (const Case& c : cases) {
    ScanPipeline pipe(linearPreprocessing(), distanceWindow(50, 0.01));
    for (int i = 0; i < 20; ++i) ASSERT_EQ(pipe.push(groundAt(0.02 * i, 0.01 * i, true), 0.02 * i).reset, ResetReason::kNone);
    ASSERT_EQ(pipe.window().size(), 39) << c.name;
    Sweep next = groundAt(0.4, 0.2, true);
    double x = 0.4;
    c.spoil(next, x);
    const edenet::PushResult r = pipe.push(next, x);
    EXPECT_TRUE(r.accepted) << c.name;
    EXPECT_EQ(r.reset, c.reason) << c.name << ": " << edenet::resetReasonName(r.reset);
    EXPECT_FALSE(r.message.empty()) << c.name;
    EXPECT_LE(pipe.window().size(), 1) << c.name;
    EXPECT_EQ(pipe.window().channels(), next.channels) << c.name;
  }
  ScanPipeline pipe(linearPreprocessing(), timeWindow(5));
  pipe.push(groundAt(0, 0.0, true));
  pipe.reset();
  EXPECT_EQ(pipe.window().size(), 0);
  EXPECT_EQ(pipe.push(groundAt(0, 0.01, true)).reset, ResetReason::kNone);  // a fresh start
}

TEST(WindowConfig, ValidateNamesTheParameter) {
  WindowConfig w;
  EXPECT_EQ(w.validate(), "");
  w.length = 1;
  EXPECT_NE(w.validate().find("window_length = 1"), std::string::npos);
  w = WindowConfig();
  w.spacing_m = 3.0;  // larger than the distance-jump limit
  EXPECT_NE(w.validate().find("window_max_distance_jump_m"), std::string::npos);
  EXPECT_THROW(ScanPipeline(PreprocessConfig(), w), std::invalid_argument);
}
