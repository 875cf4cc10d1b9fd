// EDENet engine benchmark on ONE core for the GROUNDED shape (11 channels, D' = 64,
// L = 100) with the default architecture and random weights: full forward per window,
// incremental update per new column (p50 / p99 over 3000 pushes), their ratio, MACs and
// the GMAC/s they imply. Run: make bench (or build_x/devel/lib/edenet_localization/bench_edenet).
// EDENET_BENCH_WEIGHTS=path benchmarks that weights file instead (e.g. the trained default).
// BM_ParseWeightsFile: the weights-file reader on the default-size random weights.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include "edenet_localization/model/edenet.hpp"
#include "edenet_localization/model/random_weights.hpp"

namespace {

edenet::EdenetArch defaultArch() {
  edenet::EdenetArch a = edenet::random_weights::smallArch("gabor", true, 2);
  a.descriptor_dim = 256;  // = scripts/edenet/config.py defaults
  return a;
}

edenet::WeightsFile benchWeights() {
  const char* path = std::getenv("EDENET_BENCH_WEIGHTS");
  if (path && *path) return edenet::readWeightsFile(path);
  return edenet::parseWeightsFile("random default", edenet::random_weights::randomWeightsBytes(defaultArch(), 1));
}

struct Setup {
  edenet::WeightsFile weights = benchWeights();
  edenet::EdenetArch arch = weights.arch;
  edenet::EngineRequest request{arch.channels, arch.depth_bins, arch.length, nullptr, "", 0};
  std::vector<std::vector<float>> columns;
  std::vector<float> window;
  Setup() {
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0.0f, 1.0f);
    for (int t = 0; t < 256; ++t) {
      columns.emplace_back(static_cast<size_t>(arch.channels) * arch.depth_bins);
      for (float& v : columns.back()) v = n(rng);
    }
    window.resize(static_cast<size_t>(arch.channels) * arch.depth_bins * arch.length);
    for (float& v : window) v = n(rng);
  }
};

Setup& setup() {
  static Setup s;
  return s;
}

void BM_FullForward(benchmark::State& state) {
  Setup& s = setup();
  edenet::EdenetEngine engine(s.weights, s.request);
  std::vector<float> d(engine.descriptorDim());
  for (auto _ : state) {
    engine.forward(s.window.data(), d.data());
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_FullForward)->Unit(benchmark::kMicrosecond);

void BM_IncrementalPush(benchmark::State& state) {
  Setup& s = setup();
  edenet::EdenetEngine engine(s.weights, s.request);
  std::vector<float> d(engine.descriptorDim());
  for (int t = 0; t < s.arch.length; ++t) engine.pushColumn(s.columns[t].data(), d.data());
  std::size_t t = 0;
  for (auto _ : state) {
    engine.pushColumn(s.columns[t++ % s.columns.size()].data(), d.data());
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_IncrementalPush)->Unit(benchmark::kMicrosecond);

// The weights load as the localizer does it (header JSON, SHA-256 fingerprint, every
// tensor checked), from bytes in memory: the reader's own cost, not the disk's.
void BM_ParseWeightsFile(benchmark::State& state) {
  static const std::vector<std::uint8_t> bytes = edenet::random_weights::randomWeightsBytes(defaultArch(), 1);
  for (auto _ : state) benchmark::DoNotOptimize(edenet::parseWeightsFile("bench", bytes));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_ParseWeightsFile)->Unit(benchmark::kMillisecond);

double nowUs() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// This thread's CPU time: on a shared machine the wall-clock tail is other processes'
// time slices; the CPU-time tail is the engine's own.
double cpuUs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

void summary() {
  Setup& s = setup();
  edenet::EdenetEngine engine(s.weights, s.request);
  std::vector<float> d(engine.descriptorDim());
  for (int t = 0; t < s.arch.length; ++t) engine.pushColumn(s.columns[t].data(), d.data());
  std::vector<double> push, full, push_cpu, full_cpu;
  for (int i = 0; i < 3000; ++i) {
    const double t0 = nowUs(), c0 = cpuUs();
    engine.pushColumn(s.columns[i % s.columns.size()].data(), d.data());
    push_cpu.push_back(cpuUs() - c0);
    push.push_back(nowUs() - t0);
  }
  for (int i = 0; i < 300; ++i) {
    const double t0 = nowUs(), c0 = cpuUs();
    engine.forward(s.window.data(), d.data());
    full_cpu.push_back(cpuUs() - c0);
    full.push_back(nowUs() - t0);
  }
  for (auto* v : {&push, &full, &push_cpu, &full_cpu}) std::sort(v->begin(), v->end());
  auto pct = [](const std::vector<double>& v, double p) { return v[static_cast<size_t>(p * (v.size() - 1))]; };
  const edenet::EdenetMacs macs = edenet::countMacs(s.arch);
  std::printf("\nEDENet engine, one core, input %d x %d x %d, weights: %s\n", s.arch.channels,
              s.arch.depth_bins, s.arch.length, s.weights.path.c_str());
  std::printf("  full forward per window : p50 %8.1f us  p99 %8.1f us  (%lld MACs, %.2f GMAC/s)\n",
              pct(full, 0.5), pct(full, 0.99), macs.window, macs.window / pct(full, 0.5) * 1e-3);
  std::printf("  incremental per column  : p50 %8.1f us  p99 %8.1f us  (%lld MACs, %.2f GMAC/s)\n",
              pct(push, 0.5), pct(push, 0.99), macs.column, macs.column / pct(push, 0.5) * 1e-3);
  std::printf("  thread CPU time          : full p50 %.1f us p99 %.1f us; incremental p50 %.1f us p99 %.1f us\n",
              pct(full_cpu, 0.5), pct(full_cpu, 0.99), pct(push_cpu, 0.5), pct(push_cpu, 0.99));
  std::printf("  ratio full / incremental (p50): %.2f x   (MAC ratio %.2f x)\n",
              pct(full, 0.5) / pct(push, 0.5), static_cast<double>(macs.window) / macs.column);
  std::printf("  one core at 126 sweeps/s: incremental uses %.1f %% (CPU p50), %.1f %% (wall p99)\n",
              pct(push_cpu, 0.5) * 126.0 * 1e-4, pct(push, 0.99) * 126.0 * 1e-4);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  summary();
  return 0;
}
