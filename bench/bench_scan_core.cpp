// Scan-core benchmarks: per-sweep preprocessing and window push for a GROUNDED-style
// 11 x 369 sweep, against a naive baseline that shifts the whole window tensor per sweep.
// Prints Google Benchmark's table, then ratios and the sweep-rate headroom at 126 Hz.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "edenet_localization/core/scan_pipeline.hpp"

namespace {

edenet::Sweep groundedSweep(int i) {
  edenet::Sweep s;
  s.channels = 11;
  s.samples = 369;
  s.sample_interval_ns = 0.1;
  s.channel_spacing_m = 0.075;
  s.stamp = i / 126.0;
  s.data.resize(11 * 369);
  for (int c = 0; c < 11; ++c)
    for (int d = 0; d < 369; ++d)
      s.data[c * 369 + d] = static_cast<float>((d == 25 ? 500.0 : 0.0) + 20.0 * std::sin(0.31 * d + 0.1 * i + c));
  return s;
}

edenet::PreprocessConfig shippedPreprocessing() {
  edenet::PreprocessConfig p;  // as config/localizer.yaml
  p.dewow_window_ns = 5.0;
  p.time_zero_mode = edenet::TimeZeroMode::kFirstBreakCommon;
  p.first_break_offset_ns = 1.0;
  p.crop_end_ns = 32.0;
  p.gain_linear_per_ns = 0.1;
  p.gain_exp_db_per_ns = 0.3;
  p.gain_max = 100.0;
  return p;
}

void BM_Preprocess(benchmark::State& state) {
  edenet::Preprocessor pre(shippedPreprocessing());
  const edenet::Sweep s = groundedSweep(0);
  std::vector<float> out(11 * 64);
  for (auto _ : state) {
    pre.apply(s, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Preprocess);

// Full scan core per sweep: validate + preprocess + push (time mode).
void BM_PipelinePush(benchmark::State& state) {
  edenet::WindowConfig w;
  w.length = static_cast<int>(state.range(0));
  edenet::ScanPipeline pipe(shippedPreprocessing(), w);
  std::vector<edenet::Sweep> sweeps;
  for (int i = 0; i < 64; ++i) sweeps.push_back(groundedSweep(i));
  double t = 0;
  size_t i = 0;
  for (auto _ : state) {
    edenet::Sweep& s = sweeps[i++ % sweeps.size()];
    s.stamp = (t += 1.0 / 126.0);
    benchmark::DoNotOptimize(pipe.push(s).columns_added);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PipelinePush)->Arg(100)->Arg(1000);

// Window push alone: ring buffer vs shifting a [C][D'][L] tensor by one column.
void BM_RingPush(benchmark::State& state) {
  const int L = static_cast<int>(state.range(0));
  edenet::RollingWindow w(L, 11, 64);
  std::vector<float> col(11 * 64, 1.0f);
  double t = 0;
  for (auto _ : state) w.push(col.data(), t += 1.0, 0.0);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RingPush)->Arg(100)->Arg(1000);

void BM_BaselineShiftPush(benchmark::State& state) {
  const int L = static_cast<int>(state.range(0));
  const int K = 11 * 64;
  std::vector<float> tensor(static_cast<size_t>(K) * L, 0.0f), col(K, 1.0f);
  for (auto _ : state) {
    for (int k = 0; k < K; ++k) {
      float* row = &tensor[static_cast<size_t>(k) * L];
      std::copy(row + 1, row + L, row);
      row[L - 1] = col[k];
    }
    benchmark::DoNotOptimize(tensor.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BaselineShiftPush)->Arg(100)->Arg(1000);

// Collects each benchmark's time per iteration for the ratio lines.
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) ns[r.benchmark_name()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto& t = reporter.ns;
  auto ratio = [&](const std::string& a, const std::string& b) {
    if (t.count(a) && t.count(b)) std::printf("  %-28s / %-28s = %6.2fx\n", b.c_str(), a.c_str(), t[b] / t[a]);
  };
  std::printf("\nRatios (baseline / ours; > 1 means ours is faster):\n");
  ratio("BM_RingPush/100", "BM_BaselineShiftPush/100");
  ratio("BM_RingPush/1000", "BM_BaselineShiftPush/1000");
  std::printf("Window length dependence (1.0 = independent of L):\n");
  ratio("BM_RingPush/100", "BM_RingPush/1000");
  ratio("BM_PipelinePush/100", "BM_PipelinePush/1000");
  if (t.count("BM_PipelinePush/100")) {
    const double us = t["BM_PipelinePush/100"] / 1e3;
    std::printf("Scan core per 11x369 sweep: %.1f us -> %.0f sweeps/s on one core, %.0fx the 126 Hz sweep rate\n",
                us, 1e6 / us, 1e6 / us / 126.0);
  }
  return 0;
}
