// localize_bag: the online localizer replayed offline, straight from a bag (no master, no
// playback, as fast as the CPU allows): one CSV row per estimate with the bag's ground
// truth beside it (edenet::offline::replayBag). Score the CSV with scripts/score_replay.py.
//
// Usage: localize_bag --help.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "edenet_localization/offline/bag_replay.hpp"
#include "edenet_localization/offline/tool_options.hpp"

namespace {

using namespace edenet::offline;

struct Args {
  std::string bag, out;
  CommonArgs common;
};

Args parse(int argc, char** argv) {
  Args a;
  std::string map;
  ToolOptions options("localize_bag", "[--map MAP.h5] --bag QUERY.bag --out OUT.csv [options]",
                      "the online localizer replayed from a bag -> one CSV row per estimate, with the bag's ground truth");
  options.add()
      ("map", po::value(&map)->value_name("MAP.h5"), "the map file (default: the configuration's map key)")
      ("bag", po::value(&a.bag)->value_name("QUERY.bag")->required(), "the query bag to replay")
      ("out", po::value(&a.out)->value_name("OUT.csv")->required(), "the CSV to write (score it: scripts/score_replay.py)");
  options.addWeights(&a.common);
  options.addCommon(&a.common);
  options.parse(argc, argv);
  if (!map.empty()) a.common.sets.insert(a.common.sets.begin(), {"map", map});  // as the first --set: a --set still wins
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
