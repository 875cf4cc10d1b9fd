// localize_bag: the online localizer replayed offline, straight from a bag (no master, no
// playback, as fast as the CPU allows): one CSV row per estimate with the bag's ground
// truth beside it (edenet::offline::replayBag). Score the CSV with scripts/score_replay.py.
//
// Usage: rosrun edenet_localization localize_bag --map MAP.h5 --bag Q.bag --out OUT.csv
//          [--weights W.edenet] [--config YAML] [--overlay YAML]... [--set key=value]... [--quiet]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "edenet_localization/offline/bag_replay.hpp"

namespace {

using namespace edenet::offline;

struct Args {
  std::string bag, out;
  CommonArgs common;
};

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "localize_bag: " << error << "\n"
            << "usage: localize_bag --map MAP.h5 --bag QUERY.bag --out OUT.csv [--weights W.edenet]\n         "
            << kCommonUsage << "\n";
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  parseFlags(argc, argv, &a.common, [&a](const std::string& flag, const std::function<std::string()>& value) {
    if (flag == "--bag") a.bag = value();
    else if (flag == "--out") a.out = value();
    else if (flag == "--map") a.common.sets.emplace_back("map", value());
    else if (flag == "--weights") a.common.sets.emplace_back("weights", value());
    else return false;
    return true;
  }, usage);
  if (a.bag.empty() || a.out.empty()) usage("--bag and --out are required");
  return a;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(p / 100.0 * (v.size() - 1) + 0.5)))];
}

int run(const Args& args) {
  const ReplayStats s = replayBag(loadConfig(args.common), args.bag, args.common.topics, args.out, args.common.quiet);
  std::printf("localize_bag: %s: %zu sweeps (%zu rejected, %zu resets), %zu estimates, %zu tracking (%.1f%%)\n",
              args.bag.c_str(), s.input.sweeps, s.input.rejected, s.input.resets, s.outputs, s.tracking,
              s.outputs ? 100.0 * s.tracking / s.outputs : 0.0);
  if (s.fixes > 0) std::printf("localize_bag: GPS prior from %zu of %zu fixes\n", s.fixes_used, s.fixes);
  std::printf("localize_bag: per-sweep time p50 %.3f ms, p99 %.3f ms (%lu global searches) -> %s"
              " (errors: scripts/score_replay.py %s)\n",
              percentile(s.push_ms, 50), percentile(s.push_ms, 99), static_cast<unsigned long>(s.global_searches),
              args.out.c_str(), args.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  return runTool("localize_bag", [&] { return run(args); });
}
