// export_windows: a survey bag -> the scan core's output, for training and analysis.
//
// Every column the rolling window receives (after validation, preprocessing and
// along-track resampling by the C++ scan core, the one implementation) is written with
// its stamp, travelled distance, window segment and ground-truth pose; training code
// slices windows out of these columns instead of preprocessing anything itself. A few
// complete windows as the C++ core normalises them are stored too, so the Python side
// can prove it assembles identical windows.
//
// Usage: rosrun edenet_localization export_windows --bag run.bag --out run_windows.h5
//          [--references 8] [--config config/localizer.yaml] [--set key=value]...
//          [--scan-topic T] [--odom-topic T] [--pose-topic T] [--fix-topic T] [--quiet]
#include <cstdio>
#include <iostream>
#include <string>

#include "edenet_localization/offline/window_export.hpp"

namespace {

using namespace edenet::offline;

struct Args {
  std::string bag, out;
  CommonArgs common;
  int references = 8;
};

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "export_windows: " << error << "\n"
            << "usage: export_windows --bag BAG --out OUT.h5 [--references N]\n         " << kCommonUsage << "\n";
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  parseFlags(argc, argv, &a.common, [&a](const std::string& flag, const std::function<std::string()>& value) {
    if (flag == "--bag") a.bag = value();
    else if (flag == "--out") a.out = value();
    else if (flag == "--references") a.references = std::stoi(value());
    else return false;
    return true;
  }, usage);
  if (a.bag.empty() || a.out.empty()) usage("--bag and --out are required");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  return runTool("export_windows", [&] {
    exportWindows(loadConfig(args.common), args.bag, args.common.topics, args.out, args.references, args.common.quiet);
    return 0;
  });
}
