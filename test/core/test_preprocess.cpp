// Each preprocessing step on hand-made sweeps whose answers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "edenet_localization/core/preprocess.hpp"
#include "edenet_localization/core/scan_pipeline.hpp"
#include "sweep_fixtures.hpp"

using edenet::PreprocessConfig;
using edenet::Preprocessor;
using edenet::TimeZeroMode;
using edenet::testing::makeSweep;

namespace {

// Everything off: no DC, no dewow, fixed time zero, no gain.
PreprocessConfig plain(int bins, double crop_end_ns, double time_zero_ns) {
  PreprocessConfig c;
  c.remove_dc = false;
  c.dewow_window_ns = 0.0;
  c.time_zero_mode = TimeZeroMode::kFixed;
  c.time_zero_ns = time_zero_ns;
  c.crop_start_ns = 0.0;
  c.crop_end_ns = crop_end_ns;
  c.depth_bins = bins;
  c.first_break_offset_ns = 0.0;
  c.gain_linear_per_ns = 0.0;
  c.gain_exp_db_per_ns = 0.0;
  return c;
}

std::vector<float> run(const PreprocessConfig& config, const edenet::Sweep& sweep,
                       std::vector<double>* t0 = nullptr) {
  Preprocessor p(config);
  std::vector<float> out(static_cast<size_t>(sweep.channels) * config.depth_bins);
  p.apply(sweep, out.data(), t0);
  return out;
}

}  // namespace

// Sample k stands for [k - 1/2, k + 1/2) * dt: with time zero at dt / 2 and one bin per
// sample, bin j covers exactly sample j + 1.
TEST(Preprocess, ResampleAtSampleRateSelectsSamples) {
  const double dt = 0.1;
  const edenet::Sweep s = makeSweep(2, 10, dt, 0.0, [](int c, int d) { return 100.0f * c + d; });
  const std::vector<float> out = run(plain(9, 9 * dt, dt / 2), s);
  for (int c = 0; c < 2; ++c)
    for (int j = 0; j < 9; ++j) EXPECT_NEAR(out[c * 9 + j], 100.0f * c + j + 1, 1e-4) << c << "," << j;
}

TEST(Preprocess, ResampleAveragesWhenShrinking) {
  const double dt = 0.1;
  const edenet::Sweep s = makeSweep(1, 9, dt, 0.0, [](int, int d) { return d * d; });
  // 4 bins of 2 samples each, starting at sample 1: bin j = mean(x[2j+1], x[2j+2]).
  const std::vector<float> out = run(plain(4, 8 * dt, dt / 2), s);
  for (int j = 0; j < 4; ++j) {
    const float a = (2 * j + 1) * (2 * j + 1), b = (2 * j + 2) * (2 * j + 2);
    EXPECT_NEAR(out[j], 0.5f * (a + b), 1e-3) << j;
  }
}

TEST(Preprocess, TimeBeyondTheRecordReadsZero) {
  const edenet::Sweep s = makeSweep(1, 10, 1.0, 0.0, [](int, int) { return 3.0f; });
  // Record covers [-0.5, 9.5) ns; bins of 2 ns from 0.5 ns: the last ones fall outside.
  const std::vector<float> out = run(plain(8, 16.0, 0.5), s);
  EXPECT_NEAR(out[0], 3.0f, 1e-5);
  EXPECT_NEAR(out[3], 3.0f, 1e-5);   // [6.5, 8.5): inside
  EXPECT_NEAR(out[4], 1.5f, 1e-5);   // [8.5, 10.5): half inside
  EXPECT_NEAR(out[5], 0.0f, 1e-5);
  EXPECT_NEAR(out[7], 0.0f, 1e-5);
}

TEST(Preprocess, DcRemovalSubtractsTraceMean) {
  const double dt = 0.1;
  const edenet::Sweep s = makeSweep(1, 10, dt, 0.0, [](int, int d) { return 32768.0f + (d % 2 ? 1.0f : -1.0f); });
  PreprocessConfig c = plain(9, 9 * dt, dt / 2);
  c.remove_dc = true;
  const std::vector<float> out = run(c, s);
  for (int j = 0; j < 9; ++j) EXPECT_NEAR(out[j], (j + 1) % 2 ? 1.0f : -1.0f, 1e-4) << j;
}

// A linear ramp is its own centred running mean: dewow leaves zero away from the ends,
// while an oscillation at the record's own frequency survives.
TEST(Preprocess, DewowRemovesRampKeepsOscillation) {
  const double dt = 0.1;
  const int D = 60;
  PreprocessConfig c = plain(D - 1, (D - 1) * dt, dt / 2);
  c.dewow_window_ns = 1.0;  // 10 samples: half width 5
  const edenet::Sweep ramp = makeSweep(1, D, dt, 0.0, [](int, int d) { return 2.0f * d - 7.0f; });
  const std::vector<float> flat = run(c, ramp);
  for (int j = 5; j < D - 7; ++j) EXPECT_NEAR(flat[j], 0.0f, 1e-3) << j;
  EXPECT_LT(flat[0], -1.0f);  // at the start the clipped window sits above the ramp

  const edenet::Sweep wave = makeSweep(1, D, dt, 0.0, [](int, int d) { return d % 2 ? 1.0f : -1.0f; });
  const std::vector<float> kept = run(c, wave);
  for (int j = 5; j < D - 7; ++j) EXPECT_NEAR(std::fabs(kept[j]), 1.0f, 0.1f) << j;
}

TEST(Preprocess, FirstBreakPicksOnsetMinusOffset) {
  const double dt = 0.5;
  // A weak precursor at 10, the direct wave at 20 (amplitude 10).
  const edenet::Sweep s = makeSweep(1, 100, dt, 0.0, [](int, int d) {
    return d == 10 ? 3.0f : (d == 20 ? 10.0f : (d == 21 ? -8.0f : 0.0f));
  });
  PreprocessConfig c = plain(10, 10.0, 0.0);
  c.time_zero_mode = TimeZeroMode::kFirstBreak;
  c.first_break_threshold = 0.5;
  c.first_break_offset_ns = 1.0;
  std::vector<double> t0;
  run(c, s, &t0);
  ASSERT_EQ(t0.size(), 1u);
  EXPECT_DOUBLE_EQ(t0[0], 20 * dt - 1.0);
  c.first_break_threshold = 0.25;  // now the precursor counts
  run(c, s, &t0);
  EXPECT_DOUBLE_EQ(t0[0], 10 * dt - 1.0);
}

// Channels whose pulses arrive at different samples line up after per-channel picking.
TEST(Preprocess, FirstBreakPerChannelAligns) {
  const double dt = 0.5;
  const edenet::Sweep s = makeSweep(3, 100, dt, 0.0, [](int c, int d) { return d == 20 + 4 * c ? 5.0f : 0.0f; });
  PreprocessConfig c = plain(20, 10.0, 0.0);
  c.time_zero_mode = TimeZeroMode::kFirstBreak;
  c.first_break_offset_ns = 2.0;
  std::vector<double> t0;
  const std::vector<float> out = run(c, s, &t0);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_DOUBLE_EQ(t0[ch], (20 + 4 * ch) * dt - 2.0);
    // Pulse cell spans [t0 + 1.75, t0 + 2.25) ns: bins of 0.5 ns put it across bins 3 and 4.
    EXPECT_NEAR(out[ch * 20 + 3], 2.5f, 1e-4) << ch;
    EXPECT_NEAR(out[ch * 20 + 4], 2.5f, 1e-4) << ch;
  }
}

TEST(Preprocess, FirstBreakCommonUsesMedianPick) {
  const double dt = 0.5;
  // Channel 2 carries an interference spike at sample 3 that fools its own pick.
  const edenet::Sweep s = makeSweep(3, 100, dt, 0.0, [](int c, int d) {
    if (c == 2 && d == 3) return 50.0f;
    return d == 20 ? 10.0f : 0.0f;
  });
  PreprocessConfig c = plain(10, 10.0, 0.0);
  c.time_zero_mode = TimeZeroMode::kFirstBreak;
  std::vector<double> t0;
  run(c, s, &t0);
  EXPECT_DOUBLE_EQ(t0[2], 3 * dt);
  c.time_zero_mode = TimeZeroMode::kFirstBreakCommon;
  run(c, s, &t0);
  for (double t : t0) EXPECT_DOUBLE_EQ(t, 20 * dt);
}

TEST(Preprocess, GainFollowsFormulaAndCap) {
  PreprocessConfig c = plain(4, 40.0, 0.0);
  c.gain_linear_per_ns = 0.1;
  Preprocessor linear(c);
  EXPECT_NEAR(linear.gainAt(10.0), 2.0, 1e-12);
  EXPECT_NEAR(linear.gainAt(0.0), 1.0, 1e-12);

  c.gain_linear_per_ns = 0.0;
  c.gain_exp_db_per_ns = 20.0 * std::log10(2.0);  // doubles every ns
  c.gain_max = 5.0;
  Preprocessor exponential(c);
  EXPECT_NEAR(exponential.gainAt(1.0), 2.0, 1e-9);
  EXPECT_NEAR(exponential.gainAt(2.0), 4.0, 1e-9);
  EXPECT_NEAR(exponential.gainAt(3.0), 5.0, 1e-9);  // capped

  // Applied at the bin centres: a constant trace comes out as the gain curve.
  c = plain(4, 40.0, 0.0);
  c.gain_linear_per_ns = 0.1;
  const edenet::Sweep s = makeSweep(1, 500, 0.1, 0.0, [](int, int) { return 1.0f; });
  const std::vector<float> out = run(c, s);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(out[j], 1.0 + 0.1 * (5.0 + 10.0 * j), 1e-4) << j;
}

TEST(PreprocessConfig, ValidateNamesTheParameter) {
  PreprocessConfig c;
  EXPECT_EQ(c.validate(), "");
  c.depth_bins = 1;
  EXPECT_NE(c.validate().find("depth_bins = 1"), std::string::npos);
  c = PreprocessConfig();
  c.crop_end_ns = c.crop_start_ns;
  EXPECT_NE(c.validate().find("crop_end_ns"), std::string::npos);
  c = PreprocessConfig();
  c.first_break_threshold = 1.5;
  EXPECT_NE(c.validate().find("first_break_threshold"), std::string::npos);
  c = PreprocessConfig();
  c.gain_max = 0.5;
  EXPECT_THROW({ Preprocessor p(c); }, std::invalid_argument);
}

// Finite but absurd values were accepted (gain_exp_db_per_ns = 1e308 from a weights file
// gave degenerate descriptors): each is refused naming the field.
TEST(PreprocessConfig, AbsurdValuesAreRefusedByName) {
  const std::vector<std::pair<const char*, void (*)(PreprocessConfig&)>> cases = {
      {"gain_exp_db_per_ns", [](PreprocessConfig& c) { c.gain_exp_db_per_ns = 1e308; }},
      {"gain_linear_per_ns", [](PreprocessConfig& c) { c.gain_linear_per_ns = 1e300; }},
      {"gain_max", [](PreprocessConfig& c) { c.gain_max = 1e30; }},
      {"crop_end_ns", [](PreprocessConfig& c) { c.crop_end_ns = 1e300; }},
      {"dewow_window_ns", [](PreprocessConfig& c) { c.dewow_window_ns = 1e300; }},
      {"time_zero_ns", [](PreprocessConfig& c) { c.time_zero_ns = 1e300; }},
      {"first_break_offset_ns", [](PreprocessConfig& c) { c.first_break_offset_ns = 1e300; }},
  };
  for (const auto& [name, spoil] : cases) {
    PreprocessConfig c;
    spoil(c);
    EXPECT_NE(c.validate().find(name), std::string::npos) << name << ": " << c.validate();
  }
}

TEST(PreprocessConfig, CanonicalTextTellsConfigsApart) {
  PreprocessConfig a, b;
  EXPECT_EQ(a.canonical(), b.canonical());
  b.crop_end_ns += 1e-9;
  EXPECT_NE(a.canonical(), b.canonical());
  b = a;
  b.time_zero_mode = TimeZeroMode::kFirstBreak;
  EXPECT_NE(a.canonical(), b.canonical());
  TimeZeroMode mode;
  EXPECT_TRUE(edenet::parseTimeZeroMode("first_break_common", &mode));
  EXPECT_EQ(mode, TimeZeroMode::kFirstBreakCommon);
  EXPECT_FALSE(edenet::parseTimeZeroMode("sometimes", &mode));
}

TEST(PreprocessConfig, CanonicalDifferencesNameEachKeyWithBothValues) {
  PreprocessConfig a, b;
  EXPECT_EQ(edenet::canonicalDifferences(a.canonical(), b.canonical(), "the file", "requested"), "");
  b.crop_end_ns = 40.0;
  b.background_window = 300;
  EXPECT_EQ(edenet::canonicalDifferences(a.canonical(), b.canonical(), "the file", "requested"),
            "crop_end_ns: 32 in the file, 40 requested; background_window: 0 in the file, 300 requested");
  b = a;
  b.agc_window_ns = 20.0;  // named only when on: the other text lacks the AGC's keys
  EXPECT_EQ(edenet::canonicalDifferences(a.canonical(), b.canonical(), "the map", "this build"),
            "agc_window_ns: off in the map, 20 this build; agc_max_gain: off in the map, 10 this build");
}

// --- Background (mean-trace) removal -------------------------------------------------

TEST(BackgroundRemover, ConstantColumnsAreRemovedToZero) {
  edenet::BackgroundRemover bg(3);
  for (int n = 0; n < 6; ++n) {
    std::vector<float> col = {5.0f, -2.0f, 7.5f};
    bg.apply(col.data(), col.size());
    for (float v : col) EXPECT_FLOAT_EQ(v, 0.0f) << "column " << n;
  }
}

TEST(BackgroundRemover, AScattererOnTopSurvivesWithKnownAmplitude) {
  // Window 4: after three background columns a, a column a + s (s = 8 in bin 1) keeps
  // s - s / 4 = 6 in that bin and 0 elsewhere; the next background column is then
  // a - (3a + a + s) / 4 = -s / 4 = -2 in bin 1 (the scatterer is in its window).
  edenet::BackgroundRemover bg(4);
  const std::vector<float> a = {1.0f, 3.0f, -4.0f};
  std::vector<float> col;
  for (int n = 0; n < 3; ++n) {
    col = a;
    bg.apply(col.data(), col.size());
  }
  col = a;
  col[1] += 8.0f;
  bg.apply(col.data(), col.size());
  EXPECT_FLOAT_EQ(col[0], 0.0f);
  EXPECT_FLOAT_EQ(col[1], 6.0f);
  EXPECT_FLOAT_EQ(col[2], 0.0f);
  col = a;
  bg.apply(col.data(), col.size());
  EXPECT_FLOAT_EQ(col[1], -2.0f);
  // Four more background columns push the scatterer out of the window: back to 0.
  for (int n = 0; n < 4; ++n) {
    col = a;
    bg.apply(col.data(), col.size());
  }
  for (float v : col) EXPECT_FLOAT_EQ(v, 0.0f);
}

TEST(BackgroundRemover, IsCausalAndWarmsUpOverTheColumnsItHas) {
  // Columns 0, 2, 4, 6 (one value), window 3: means of the columns so far (at most 3):
  // 0, 1, 2, 4 -> outputs 0, 1, 2, 2. A later column never changes an earlier output.
  edenet::BackgroundRemover bg(3);
  const float expected[] = {0.0f, 1.0f, 2.0f, 2.0f};
  for (int n = 0; n < 4; ++n) {
    float v = 2.0f * n;
    bg.apply(&v, 1);
    EXPECT_FLOAT_EQ(v, expected[n]) << n;
  }
  bg.reset();  // forgets: the next column is its own mean
  float v = 100.0f;
  bg.apply(&v, 1);
  EXPECT_FLOAT_EQ(v, 0.0f);
}

TEST(BackgroundRemover, ZeroWindowPassesThroughAndAnotherSizeStartsAfresh) {
  edenet::BackgroundRemover off(0);
  std::vector<float> col = {1.0f, 2.0f};
  off.apply(col.data(), col.size());
  EXPECT_EQ(col, (std::vector<float>{1.0f, 2.0f}));
  edenet::BackgroundRemover bg(5);
  float one = 3.0f;
  bg.apply(&one, 1);
  std::vector<float> two = {4.0f, 6.0f};  // another column size: no stale state
  bg.apply(two.data(), two.size());
  EXPECT_FLOAT_EQ(two[0], 0.0f);
  EXPECT_FLOAT_EQ(two[1], 0.0f);
  EXPECT_THROW(edenet::BackgroundRemover(-1), std::invalid_argument);
}

TEST(BackgroundRemover, RunsInTheScanPipelineOnEveryColumn) {
  // A repeated sweep (ringing that every trace holds) leaves nothing in the window; a
  // scatterer in one sweep leaves exactly s (1 - 1/N) in its bin of that column.
  PreprocessConfig p = plain(8, 0.8, 0.05);  // one bin per sample of 0.1 ns
  p.background_window = 4;
  edenet::WindowConfig w;
  w.length = 6;
  w.spacing_m = 0.0;  // one column per sweep
  edenet::ScanPipeline pipe(p, w);
  auto ringing = [](int, int d) { return 10.0f * std::cos(0.7f * d); };
  for (int n = 0; n < 5; ++n) pipe.push(makeSweep(1, 9, 0.1, 0.01 * n, ringing));
  pipe.push(makeSweep(1, 9, 0.1, 0.05, [&](int c, int d) { return ringing(c, d) + (d == 4 ? 8.0f : 0.0f); }));
  ASSERT_TRUE(pipe.ready());
  const edenet::RollingWindow& win = pipe.window();
  for (int i = 1; i < 5; ++i)
    for (int j = 0; j < 8; ++j) EXPECT_NEAR(win.column(i)[j], 0.0f, 1e-4) << i << "," << j;
  for (int j = 0; j < 8; ++j) EXPECT_NEAR(win.column(5)[j], j == 3 ? 6.0f : 0.0f, 1e-4) << j;
  pipe.reset();  // the pipeline's reset empties the background too
  pipe.push(makeSweep(1, 9, 0.1, 1.0, ringing));
  for (int j = 0; j < 8; ++j) EXPECT_NEAR(pipe.window().column(0)[j], 0.0f, 1e-5);
}

TEST(PreprocessConfig, BackgroundWindowIsValidatedAndInTheCanonicalText) {
  PreprocessConfig a, b;
  EXPECT_EQ(a.background_window, 0);  // off unless configured
  b.background_window = 20;
  EXPECT_NE(a.canonical(), b.canonical());
  EXPECT_NE(b.canonical().find(";background_window=20;"), std::string::npos);
  b.background_window = -1;
  EXPECT_NE(b.validate().find("background_window = -1"), std::string::npos);
}

// --- Automatic gain control ------------------------------------------------------------

// A trace whose amplitude falls by 10x halfway down comes out level: each bin over the RMS
// of its own window, times the trace's RMS; the cap holds a quiet part below the loud one.
TEST(Preprocess, AgcLevelsAStepInAmplitudeUpToItsCap) {
  // One bin per ns, time zero at dt / 2: bin j is exactly samples 10 j + 1 .. 10 j + 10.
  PreprocessConfig c = plain(8, 8.0, 0.05);
  c.agc_window_ns = 0.8;  // half window 0.4 bins -> 0: the bin itself
  c.agc_max_gain = 1e6;
  // Alternating +-A per bin: A = 10 in bins 0-3, 1 in bins 4-7.
  const edenet::Sweep s = makeSweep(1, 81, 0.1, 0.0, [](int, int d) {
    const int bin = std::max(d - 1, 0) / 10;
    return (bin % 2 ? -1.0f : 1.0f) * (bin < 4 ? 10.0f : 1.0f);
  });
  const double rms = std::sqrt((4 * 100.0 + 4 * 1.0) / 8.0);
  std::vector<float> out = run(c, s);
  for (int j = 0; j < 8; ++j) EXPECT_NEAR(out[j], (j % 2 ? -1.0 : 1.0) * rms, 1e-3 * rms) << j;

  c.agc_max_gain = 2.0;  // the quiet half's envelope (1) is below rms / 2: floored there
  out = run(c, s);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(std::fabs(out[j]), rms, 1e-3 * rms) << j;
  for (int j = 4; j < 8; ++j) EXPECT_NEAR(std::fabs(out[j]), 2.0, 1e-3) << j;
}

// Off by default, zeros stay zeros (a silent trace, the time past the record's end), and the
// window averages the envelope: a 3-bin window over 10 / 1 / 10 gives the middle bin its
// window's RMS, sqrt(67).
TEST(Preprocess, AgcIsOffByDefaultKeepsZerosAndAveragesOverItsWindow) {
  EXPECT_EQ(PreprocessConfig().agc_window_ns, 0.0);
  PreprocessConfig c = plain(3, 3.0, 0.05);
  c.agc_window_ns = 3.0;  // half window 1.5 bins -> 2 (round half away): every bin sees all 3
  c.agc_max_gain = 1e6;
  const edenet::Sweep silent = makeSweep(2, 30, 0.1, 0.0, [](int, int) { return 0.0f; });
  for (float v : run(c, silent)) EXPECT_EQ(v, 0.0f);
  c.agc_window_ns = 2.0;  // half window 1 bin
  const edenet::Sweep s =
      makeSweep(1, 31, 0.1, 0.0, [](int, int d) { return std::max(d - 1, 0) / 10 == 1 ? 1.0f : 10.0f; });
  const std::vector<float> out = run(c, s);
  const double rms = std::sqrt(201.0 / 3.0);
  EXPECT_NEAR(out[1], 1.0 * rms / std::sqrt(201.0 / 3.0), 1e-4);
  EXPECT_NEAR(out[0], 10.0 * rms / std::sqrt(101.0 / 2.0), 1e-3);
  EXPECT_NEAR(out[2], 10.0 * rms / std::sqrt(101.0 / 2.0), 1e-3);
}

TEST(PreprocessConfig, AgcIsValidatedAndNamedInTheCanonicalTextOnlyWhenOn) {
  PreprocessConfig a, b;
  EXPECT_EQ(a.canonical().find("agc"), std::string::npos);  // old maps' fingerprints hold
  b.agc_max_gain = 3.0;                                      // moot while the AGC is off
  EXPECT_EQ(a.canonical(), b.canonical());
  b.agc_window_ns = 20.0;
  EXPECT_NE(b.canonical().find(";agc_window_ns=20;agc_max_gain=3;"), std::string::npos);
  b.agc_window_ns = -1.0;
  EXPECT_NE(b.validate().find("agc_window_ns = -1"), std::string::npos);
  b.agc_window_ns = 20.0;
  b.agc_max_gain = 0.5;
  EXPECT_NE(b.validate().find("agc_max_gain = 0.5"), std::string::npos);
  EXPECT_THROW({ Preprocessor p(b); }, std::invalid_argument);
}
