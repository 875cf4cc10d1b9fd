// Writes a copy of a map padded to N entries with distractor runs (padded_map.hpp) and
// its FLANN index, so the soak (make soak) and load measurements run on a 1M-entry map
// file made from the rostests' map. Usage: pad_map --map IN.h5 --out OUT.h5 [--entries N]
#include <chrono>
#include <cstdio>
#include <string>

#include "edenet_localization/map/descriptor_index.hpp"
#include "edenet_localization/map/map_file.hpp"
#include "padded_map.hpp"

int main(int argc, char** argv) {
  std::string in, out;
  size_t entries = 1000000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--map") in = argv[i + 1];
    else if (a == "--out") out = argv[i + 1];
    else if (a == "--entries") entries = std::stoul(argv[i + 1]);
  }
  if (in.empty() || out.empty()) {
    std::fprintf(stderr, "usage: pad_map --map IN.h5 --out OUT.h5 [--entries N]\n");
    return 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    edenet::DescriptorMap map = edenet::readMapFile(in);
    edenet::bench::padMap(&map, entries, 7);
    if (map.meta.index.type != "linear") {
      map.index_blob = edenet::DescriptorIndex(map.descriptorData(), map.size(), map.dim, map.meta.index).serialize();
    }
    edenet::writeMapFile(out, map);
    std::printf("pad_map: %s -> %s, %zu entries (%s index) in %.1f s\n", in.c_str(), out.c_str(), map.size(),
                map.meta.index.type.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pad_map: %s\n", e.what());
    return 1;
  }
  return 0;
}
