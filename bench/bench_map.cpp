// Map scale (1M entries: build, write, load, k-NN, recall), plain timings because each phase runs once:
//  1. a 1M-entry map of 256-dim descriptors, synthetic but shaped like a real map: a
//     random walk on the unit sphere along a route (neighbouring places look alike, far
//     ones do not: 0.5 m strides over 5 m windows overlap by 90 %), mapped in 4 runs with
//     their own noise; queries are a fifth run in another condition, noisier than the
//     step between places, so several map entries compete for the nearest neighbour.
//     (iid uniform data in 256 dimensions would be the k-d tree's worst case and unlike a
//     map; query noise well below the step would make every index look perfect.)
//     Index build, map write, map load (file + checksum + stored index), k-NN (k = 10)
//     per query and recall@10 of the exact nearest neighbour (from the linear index) for
//     several `checks`.
//  2. the real pipeline: build_map on a gpr_simulate bag, sweeps/s and x real time (126 Hz).
// Usage: bench_map [--entries N] [--queries Q] [--step S] [--run-noise S] [--query-noise S]
//                  [--sim-length M] [--no-pipeline]   (S: distances on the unit sphere)
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/map/file_seal.hpp"
#include "edenet_localization/map/map_file.hpp"
#include "edenet_localization/util/sha256.hpp"
#include "sha256_handwritten.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr int kDim = 256;  // descriptor_dim of config/weights/edenet_grounded_v2.edenet
constexpr int kRuns = 4;
constexpr double kSweepRateHz = 126.0;

void normalize(float* v) {
  double s = 0.0;
  for (int j = 0; j < kDim; ++j) s += double(v[j]) * v[j];
  const float inv = static_cast<float>(1.0 / std::sqrt(s));
  for (int j = 0; j < kDim; ++j) v[j] *= inv;
}

// Place descriptors along the route: each place ~`distance` from the previous one.
std::vector<float> routePlaces(size_t places, double distance, std::mt19937& rng) {
  std::normal_distribution<float> g;
  const float step = static_cast<float>(distance / std::sqrt(double(kDim)));
  std::vector<float> p(places * kDim);
  for (int j = 0; j < kDim; ++j) p[j] = g(rng);
  normalize(p.data());
  for (size_t i = 1; i < places; ++i) {
    for (int j = 0; j < kDim; ++j) p[i * kDim + j] = p[(i - 1) * kDim + j] + step * g(rng);
    normalize(&p[i * kDim]);
  }
  return p;
}

// One run's (or query's) view of place i: the place plus noise of norm ~`distance`.
void observe(const std::vector<float>& places, size_t i, double distance, std::mt19937& rng, float* out) {
  std::normal_distribution<float> g;
  const float noise = static_cast<float>(distance / std::sqrt(double(kDim)));
  for (int j = 0; j < kDim; ++j) out[j] = places[i * kDim + j] + noise * g(rng);
  normalize(out);
}

struct Options {
  size_t entries = 1000000;
  int queries = 200;
  double step = 0.05, run_noise = 0.1, query_noise = 0.2;
  int sim_length_m = 400;
  bool pipeline = true;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--entries" && i + 1 < argc) o.entries = std::stoul(argv[++i]);
    else if (a == "--queries" && i + 1 < argc) o.queries = std::stoi(argv[++i]);
    else if (a == "--step" && i + 1 < argc) o.step = std::stod(argv[++i]);
    else if (a == "--run-noise" && i + 1 < argc) o.run_noise = std::stod(argv[++i]);
    else if (a == "--query-noise" && i + 1 < argc) o.query_noise = std::stod(argv[++i]);
    else if (a == "--sim-length" && i + 1 < argc) o.sim_length_m = std::stoi(argv[++i]);
    else if (a == "--no-pipeline") o.pipeline = false;
    else {
      std::fprintf(stderr, "usage: bench_map [--entries N] [--queries Q] [--step S] [--run-noise S] "
                           "[--query-noise S] [--sim-length M] [--no-pipeline]\n");
      std::exit(2);
    }
  }
  return o;
}

void benchSynthetic(const Options& o) {
  const size_t places = o.entries / kRuns;
  std::mt19937 rng(7);
  auto t0 = Clock::now();
  const std::vector<float> route = routePlaces(places, o.step, rng);
  edenet::DescriptorMap map;
  map.dim = kDim;
  map.meta.utm_zone = 19;
  map.meta.weights_fingerprint = "bench";
  map.meta.preprocessing = "bench";
  map.meta.window_length = 100;
  map.meta.window_spacing_m = 0.05;
  map.meta.runs = {"run0", "run1", "run2", "run3"};
  map.meta.build_time = "bench";
  map.meta.builder = "bench_map";
  map.descriptors.reserve(places * kRuns * kDim);
  std::vector<float> d(kDim);
  for (int r = 0; r < kRuns; ++r) {
    for (size_t i = 0; i < places; ++i) {
      observe(route, i, o.run_noise, rng, d.data());
      map.add(d.data(), 300000.0 + 0.5 * i, 4650000.0 + 3.5 * r, 0.0f, static_cast<uint16_t>(r), 1e9 + i / 16.0);
    }
  }
  std::printf("synthetic map: %zu entries x %d dims (%.2f GB of descriptors; place step %.2f, run noise %.2f, "
              "query noise %.2f), generated in %.1f s\n",
              map.size(), kDim, map.descriptors.size() * 4.0 / 1e9, o.step, o.run_noise, o.query_noise, since(t0));

  t0 = Clock::now();
  const edenet::DescriptorIndex kdtree(map.descriptors.data(), map.size(), kDim, map.meta.index);
  const double build_s = since(t0);
  map.index_blob = kdtree.serialize();
  std::printf("index build: kdtree, %d trees: %.1f s (stored index %.0f MB)\n", map.meta.index.trees, build_s,
              map.index_blob.size() / 1e6);

  const std::string path = "/tmp/bench_map_" + std::to_string(getpid()) + ".h5";
  t0 = Clock::now();
  edenet::writeMapFile(path, map);
  const double write_s = since(t0);
  // As the localizer loads a map: the seal checked over the whole file (two threads),
  // then the datasets and the stored index (MapExpectations::load_index).
  edenet::MapExpectations with_index;
  with_index.load_index = true;
  t0 = Clock::now();
  const edenet::DescriptorMap loaded = edenet::readMapFile(path, with_index);
  const double full_load_s = since(t0);
  if (!loaded.index) throw std::runtime_error("readMapFile did not load the stored index");
  // The parts alone: the seal check, the read without the index, then the index by itself.
  t0 = Clock::now();
  (void)edenet::openSealed(path, "EDENET-MAP-SEAL\n");
  const double seal_s = since(t0);
  t0 = Clock::now();
  const edenet::DescriptorMap plain = edenet::readMapFile(path);
  const double read_s = since(t0);
  t0 = Clock::now();
  const edenet::DescriptorIndex separate(plain.descriptorData(), plain.size(), kDim, plain.meta.index,
                                         plain.index_blob);
  const double index_load_s = since(t0);
  // SHA-256 of the descriptors in memory: OpenSSL (what the package uses) against the
  // former hand-written code, SHA extensions and portable, on the same bytes.
  const std::size_t n = loaded.descriptorCount() * sizeof(float);
  const double bytes = static_cast<double>(n);
  auto mbPerS = [&](const std::function<edenet::Sha256Digest()>& hash, edenet::Sha256Digest* digest) {
    const Clock::time_point start = Clock::now();
    *digest = hash();
    return bytes / 1e6 / since(start);
  };
  edenet::Sha256Digest openssl_digest, ni_digest, portable_digest;
  const double openssl_mbs = mbPerS([&] { return edenet::sha256(loaded.descriptorData(), n); }, &openssl_digest);
  const double ni_mbs = mbPerS(
      [&] { return edenet::bench::handwrittenSha256(loaded.descriptorData(), n, true); }, &ni_digest);
  const double portable_mbs = mbPerS(
      [&] { return edenet::bench::handwrittenSha256(loaded.descriptorData(), n, false); }, &portable_digest);
  if (ni_digest != openssl_digest || portable_digest != openssl_digest)
    throw std::runtime_error("the hand-written SHA-256 disagrees with OpenSSL's");
  std::remove(path.c_str());
  std::printf("map write: %.2f s; map load (seal checked, stored index loaded): %.2f s (target <= 2 s: %s); "
              "the parts alone: seal check %.2f s, read without the index %.2f s, stored index %.2f s\n"
              "  SHA-256 of the descriptors in memory: OpenSSL %.0f MB/s; the former hand-written code %.0f MB/s "
              "(%s; OpenSSL %.2fx), portable %.0f MB/s (OpenSSL %.2fx)\n",
              write_s, full_load_s, full_load_s <= 2.0 ? "met" : "MISSED", seal_s, read_s, index_load_s, openssl_mbs,
              ni_mbs, edenet::bench::handwrittenShaNi() ? "SHA extensions" : "no SHA extensions: portable",
              openssl_mbs / ni_mbs, portable_mbs, openssl_mbs / portable_mbs);

  // Queries: a fifth run over random places; the exact neighbour from the linear index.
  edenet::IndexConfig linear_config;
  linear_config.type = "linear";
  const edenet::DescriptorIndex linear(loaded.descriptorData(), loaded.size(), kDim, linear_config);
  std::uniform_int_distribution<size_t> pick(0, places - 1);
  std::vector<float> queries(static_cast<size_t>(o.queries) * kDim);
  std::vector<uint32_t> exact(o.queries);
  std::vector<edenet::Neighbor> nn;
  t0 = Clock::now();
  for (int q = 0; q < o.queries; ++q) {
    observe(route, pick(rng), o.query_noise, rng, &queries[q * kDim]);
    linear.knn(&queries[q * kDim], 1, &nn);
    exact[q] = nn[0].index;
  }
  const double linear_ms = since(t0) * 1e3 / o.queries;
  std::printf("linear k-NN: %.1f ms per query (ground truth for recall)\n", linear_ms);

  std::printf("%8s %14s %10s %12s\n", "checks", "ms per query", "recall@10", "vs linear");
  for (int checks : {32, 64, 128, 256, 512, 1024}) {
    edenet::IndexConfig c = loaded.meta.index;
    c.checks = checks;
    const edenet::DescriptorIndex probe(loaded.descriptorData(), loaded.size(), kDim, c, loaded.index_blob);
    int found = 0;
    t0 = Clock::now();
    for (int q = 0; q < o.queries; ++q) {
      probe.knn(&queries[q * kDim], 10, &nn);
      for (const edenet::Neighbor& n : nn) found += n.index == exact[q];
    }
    const double ms = since(t0) * 1e3 / o.queries;
    const double recall = double(found) / o.queries;
    std::printf("%8d %14.3f %10.3f %11.0fx  (targets: <= 1 ms %s, >= 0.95 %s)\n", checks, ms, recall, linear_ms / ms,
                ms <= 1.0 ? "met" : "MISSED", recall >= 0.95 ? "met" : "MISSED");
  }
}

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

void benchPipeline(const Options& o) {
  const std::string dir = "/tmp/bench_map_sim_" + std::to_string(getpid());
  const std::string bag = dir + "/sim.bag", log = dir + "/build.log", src = EDENET_SOURCE_DIR;
  if (sh("mkdir -p " + dir) != 0 ||
      sh(std::string(EDENET_GPR_SIMULATE) + " --world-seed 1 --sensor grounded --condition sunny --quiet --length " +
         std::to_string(o.sim_length_m) + " --out " + bag) != 0) {
    std::printf("pipeline: gpr_simulate failed\n");
    return;
  }
  const auto t0 = Clock::now();
  const int rc = sh(std::string(EDENET_BUILD_MAP) + " --bag " + bag + " --weights " + src +
                    "/config/weights/edenet_grounded_v2.edenet --config " + src +
                    "/config/localizer.yaml --set window_spacing_m=0.05 --utm-zone 19N --quiet --out " + dir +
                    "/map.h5 > " + log + " 2>&1");
  const double s = since(t0);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string out = text.str();
  size_t sweeps = 0;  // build_map prints "build_map: <bag>: <N> sweeps -> ..."
  const size_t at = out.find(bag + ": ");
  if (rc != 0 || at == std::string::npos || std::sscanf(out.c_str() + at + bag.size() + 2, "%zu", &sweeps) != 1) {
    std::printf("pipeline: build_map failed:\n%s", out.c_str());
  } else {
    const double rate = sweeps / s;
    std::printf("pipeline: build_map on a %d m gpr_simulate bag (%zu sweeps = %.1f s at 126 Hz): %.2f s wall, "
                "validation and checksums included -> %.0f sweeps/s = %.1fx real time (target >= 10x: %s)\n",
                o.sim_length_m, sweeps, sweeps / kSweepRateHz, s, rate, rate / kSweepRateHz,
                rate / kSweepRateHz >= 10.0 ? "met" : "MISSED");
  }
  sh("rm -rf " + dir);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each figure as soon as it is measured
  const Options o = parse(argc, argv);
  benchSynthetic(o);
  if (o.pipeline) benchPipeline(o);
  return 0;
}
