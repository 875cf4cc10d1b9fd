// Simulator speed: sweeps per second on one core and the real-time factor (sweeps/s over
// the sensor's sweep rate) for each preset and condition, full physics and noise, no bag
// writing. Target: grounded >= 20x real time = 2520 sweeps/s of 11 x 369.
#include <benchmark/benchmark.h>

#include <memory>

#include "edenet_localization/sim/run.hpp"

namespace {

const edenet::sim::World& world() {
  static const edenet::sim::World w([] {
    edenet::sim::WorldConfig c;
    c.seed = 1;
    return c;
  }());
  return w;
}

void runPreset(benchmark::State& state, const char* sensor, const char* condition) {
  edenet::sim::RunConfig c;
  c.sensor = sensor;
  c.condition = condition;
  c.motion.length_m = 5500;
  auto sim = std::make_unique<edenet::sim::RunSimulator>(world(), c);
  edenet::sim::SimStep st;
  for (auto _ : state) {
    if (!sim->next(&st)) {
      state.PauseTiming();
      sim = std::make_unique<edenet::sim::RunSimulator>(world(), c);
      state.ResumeTiming();
      sim->next(&st);
    }
    benchmark::DoNotOptimize(st.sweep.data.data());
  }
  const double rate = sim->sensor().sweep_rate_hz;
  state.counters["sweeps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["realtime_x"] = benchmark::Counter(state.iterations() / rate, benchmark::Counter::kIsRate);
}

void BM_GroundedSunny(benchmark::State& s) { runPreset(s, "grounded", "sunny"); }
void BM_GroundedRainy(benchmark::State& s) { runPreset(s, "grounded", "rainy"); }
void BM_GroundedSnowy(benchmark::State& s) { runPreset(s, "grounded", "snowy"); }
void BM_CmuSunny(benchmark::State& s) { runPreset(s, "cmu", "sunny"); }

void BM_WorldGeneration(benchmark::State& state) {
  for (auto _ : state) {
    edenet::sim::WorldConfig c;
    c.seed = 2;
    edenet::sim::World w(c);
    benchmark::DoNotOptimize(&w);
  }
}

BENCHMARK(BM_GroundedSunny)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_GroundedRainy)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_GroundedSnowy)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_CmuSunny)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_WorldGeneration)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
