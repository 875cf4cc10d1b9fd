// export_gpr: a GprScan bag -> a folder of .npy arrays + meta.json for Python tools.
// Usage: export_gpr --help (layout in docs/importers.md).
#include <iostream>
#include <string>

#include "edenet_localization/io/array_export.hpp"
#include "edenet_localization/offline/recording_bag.hpp"
#include "edenet_localization/offline/tool_options.hpp"

int main(int argc, char** argv) {
  std::string in, out;
  edenet::offline::ToolOptions options(
      "export_gpr", "IN.bag OUT_DIR",
      "a GprScan bag -> OUT_DIR/{data.npy [N,C,D] f4, stamps.npy [N] f8, positions.npy [N,5] f8, meta.json}");
  options.positional("IN.bag", &in, "the bag to read");
  options.positional("OUT_DIR", &out, "the folder to create (refused when it exists)");
  options.parse(argc, argv);
  try {
    const edenet::io::GprRecording rec = edenet::offline::readRecordingBag(in);
    edenet::io::writeArrayExport(out, rec);
    std::cout << out << ": " << rec.sweeps.size() << " sweeps, " << rec.validPositions() << " positions\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "export_gpr: " << e.what() << "\n";
    return 1;
  }
}
