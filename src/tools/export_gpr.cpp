// export_gpr: a GprScan bag -> a folder of .npy arrays + meta.json for Python tools.
// Usage: export_gpr IN.bag OUT_DIR  (layout in docs/importers.md).
#include <iostream>
#include <string>

#include "edenet_localization/offline/recording_bag.hpp"
#include "edenet_localization/io/array_export.hpp"

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: export_gpr IN.bag OUT_DIR\n"
                 "  writes OUT_DIR/{data.npy [N,C,D] f4, stamps.npy [N] f8, positions.npy [N,5] f8, meta.json}\n";
    return argc == 2 ? 0 : 2;
  }
  try {
    const edenet::io::GprRecording rec = edenet::offline::readRecordingBag(argv[1]);
    edenet::io::writeArrayExport(argv[2], rec);
    std::cout << argv[2] << ": " << rec.sweeps.size() << " sweeps, " << rec.validPositions() << " positions\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "export_gpr: " << e.what() << "\n";
    return 1;
  }
}
