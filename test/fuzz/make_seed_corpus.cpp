// Writes the seed corpus of every fuzz target: small valid inputs of each kind, from the
// independent format writers of the tests (never from the shared real recordings, which
// may not be copied into the repository). Run once when a target is added:
//   build/devel/lib/edenet_localization/fuzz_make_seed_corpus test/fuzz/corpus
// libFuzzer then grows the corpus from these (make fuzz merges what it finds).
#include <sys/stat.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "../io/format_writers.hpp"
#include "edenet_localization/model/random_weights.hpp"
#include "edenet_localization/map/descriptor_index.hpp"
#include "edenet_localization/map/map_file.hpp"

namespace {

std::string root;

void put(const std::string& target, const std::string& name, const std::string& bytes) {
  mkdir((root + "/" + target).c_str(), 0755);
  std::ofstream(root + "/" + target + "/seed_" + name, std::ios::binary) << bytes;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The multi-file layout splitInput() reads: each part but the last behind its uint32 length.
std::string joinParts(const std::vector<std::string>& parts) {
  std::string out;
  for (size_t k = 0; k < parts.size(); ++k) {
    if (k + 1 < parts.size()) {
      const uint32_t n = static_cast<uint32_t>(parts[k].size());
      out.append(reinterpret_cast<const char*>(&n), 4);
    }
    out += parts[k];
  }
  return out;
}

std::string mapSeed(const std::string& type, const std::string& scratch) {
  edenet::DescriptorMap m;
  m.dim = 8;
  m.meta.utm_zone = 19;
  m.meta.weights_fingerprint = "seed";
  m.meta.preprocessing = "seed";
  m.meta.window_length = 100;
  m.meta.window_spacing_m = 0.05;
  m.meta.runs = {"a.bag"};
  m.meta.index.type = type;
  std::mt19937 rng(1);
  std::normal_distribution<float> g;
  std::vector<float> d(8);
  for (int i = 0; i < 40; ++i) {
    for (float& v : d) v = g(rng);
    m.add(d.data(), 330000.0 + i, 4690000.0, 0.0f, 0, 1000.0 + i);
  }
  if (type != "linear") m.index_blob = edenet::DescriptorIndex(m.descriptors.data(), m.size(), m.dim, m.meta.index).serialize();
  edenet::writeMapFile(scratch, m);
  return fileBytes(scratch);
}

std::string sweepSeed(int16_t channels, int16_t samples, double interval, double spacing, int count) {
  std::string out;
  for (int k = 0; k < count; ++k) {
    const double stamp = 100.0 + 0.01 * k, distance = 0.06 * k;
    out.append(reinterpret_cast<const char*>(&channels), 2);
    out.append(reinterpret_cast<const char*>(&samples), 2);
    for (double v : {interval, spacing, stamp, distance}) out.append(reinterpret_cast<const char*>(&v), 8);
    for (int i = 0; i < channels * samples; ++i) {
      const float v = std::sin(0.3f * i + k);
      out.append(reinterpret_cast<const char*>(&v), 4);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " CORPUS_DIR CONFIG_DIR\n";
    return 2;
  }
  root = argv[1];
  const std::string config = argv[2];
  mkdir(root.c_str(), 0755);
  edenet::test::TempDir tmp;

  const edenet::EdenetArch arch = [] {
    edenet::EdenetArch a = edenet::random_weights::smallArch();
    a.descriptor_dim = 8;
    return a;
  }();
  const auto w = edenet::random_weights::randomWeightsBytes(arch, 1);
  put("weights", "small", std::string(w.begin(), w.end()));

  put("map", "kdtree", mapSeed("kdtree", tmp.file("kdtree.h5")));
  put("map", "kmeans", mapSeed("kmeans", tmp.file("kmeans.h5")));
  put("map", "linear", mapSeed("linear", tmp.file("linear.h5")));

  put("yaml", "localizer", fileBytes(config + "/localizer.yaml"));
  put("yaml", "cmu_overlay", fileBytes(config + "/localizer_cmu.yaml"));

  put("sweep", "array", sweepSeed(11, 32, 0.1, 0.075, 6));
  put("sweep", "single", sweepSeed(1, 64, 0.25, 0.0, 6));

  edenet::test::writeDt1(tmp.file("line"), {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}}, 8.0, 0.05, "metres", 100.0, 0.1);
  put("dt1", "line", joinParts({fileBytes(tmp.file("line.DT1")), fileBytes(tmp.file("line.HD"))}));

  edenet::test::DztSpec dzt;
  dzt.scans = {{32768, 32800, 32700, 32768, 32768, 32900, 32600, 32768}, {32768, 32768, 32768, 32768, 32768, 32768, 32768, 32768}};
  const auto dzt_bytes = edenet::test::dztBytes(dzt);
  put("dzt", "one_channel", joinParts({std::string(dzt_bytes.begin(), dzt_bytes.end()),
                                      "$GPGGA,120000.00,4222.0,N,07105.0,W,4,10,0.9,10.0,M,0.0,M,,*4C\n"}));

  std::string rd3;
  for (int16_t v : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}) rd3.append(reinterpret_cast<const char*>(&v), 2);
  put("mala", "line", joinParts({rd3, "SAMPLES:4\nFREQUENCY:1000.0\nTIME INTERVAL: 0.5\nLAST TRACE:3\n",
                                 "1\t2020-01-02\t12:00:00\t42.3\tN\t-71.1\tW\t10.0\tM\t1\n"}));

  put("cmu", "sequence", joinParts({"1.0,1,2,3,4\n1.05,2,3,4,5\n1.10,3,4,5,6\n", "1.0,0,0,0\n1.1,0.1,0,0\n",
                                    "1.0,0.0\n1.1,0.1\n"}));

  edenet::io::writeNpyRaw(tmp.file("run.npy"), "|u1", {3, 4, 2}, std::vector<uint8_t>(24, 7).data(), 24);
  edenet::io::writeNpy(tmp.file("run_UTM_point.npy"), {3, 2, 2}, std::vector<double>(12, 330000.0));
  put("npy", "pair", joinParts({fileBytes(tmp.file("run.npy")), fileBytes(tmp.file("run_UTM_point.npy"))}));
  edenet::test::IprSpec ipr;
  ipr.traces = {{1, -2, 3, -4}, {5, -6, 7, -8}, {9, -10, 11, -12}};
  edenet::test::writeIpr(tmp.file("wheel_0"), ipr);
  put("ipr", "wheel16", joinParts({fileBytes(tmp.file("wheel_0.iprh")), fileBytes(tmp.file("wheel_0.iprb"))}));
  ipr.bits = 32;
  ipr.trigger = "time";
  edenet::test::writeIpr(tmp.file("time_0"), ipr);
  put("ipr", "time32", joinParts({fileBytes(tmp.file("time_0.iprh")), fileBytes(tmp.file("time_0.iprb"))}));
  std::cout << "seed corpus written under " << root << "\n";
  return 0;
}
