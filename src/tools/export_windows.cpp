// export_windows: a survey bag -> the scan core's output, for training and analysis.
//
// Every column the rolling window receives (after validation, preprocessing and
// along-track resampling by the C++ scan core, the one implementation) is written with
// its stamp, travelled distance, window segment and ground-truth pose; training code
// slices windows out of these columns instead of preprocessing anything itself. A few
// complete windows as the C++ core normalises them are stored too, so the Python side
// can prove it assembles identical windows.
//
// Usage: export_windows --help.
#include <string>

#include "edenet_localization/offline/tool_options.hpp"
#include "edenet_localization/offline/window_export.hpp"

namespace {

using namespace edenet::offline;

struct Args {
  std::string bag, out;
  CommonArgs common;
  edenet::offline::WindowExportOptions options;
};

Args parse(int argc, char** argv) {
  Args a;
  ToolOptions options("export_windows", "--bag BAG --out OUT.h5 [options]",
                      "a survey bag -> the scan core's columns and reference windows (HDF5), for training and analysis");
  options.add()
      ("bag", po::value(&a.bag)->value_name("BAG")->required(), "the survey bag to read")
      ("out", po::value(&a.out)->value_name("OUT.h5")->required(), "the file to write")
      ("references", withDefault(&a.options.references, "N"), "complete windows stored as the C++ core normalises them")
      ("reverse", po::bool_switch(&a.options.reverse), "the run as if driven the other way (sweeps newest first, channels mirrored), as build_map --both-directions maps it")
      ("depth-shifts", po::bool_switch(&a.options.depth_shifts), "also the columns moved along depth by each non-zero search_depth_shifts_ns of the config, as the localizer searches them (dataset shifted_columns)");
  options.addCommon(&a.common);
  options.parse(argc, argv);
  a.options.quiet = a.common.quiet;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  return runTool("export_windows", [&] {
    exportWindows(loadConfig(args.common), args.bag, args.common.topics, args.out, args.options);
    return 0;
  });
}
