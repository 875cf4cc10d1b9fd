#include "edenet_localization/offline/build_map_args.hpp"

#include <stdexcept>

#include "edenet_localization/offline/tool_options.hpp"
#include "edenet_localization/util/text.hpp"

namespace edenet::offline {

namespace {

double number(const std::string& flag, const std::string& text) {
  double v = 0.0;
  if (!parseWholeNumber(text, &v)) throw std::invalid_argument(flag + " '" + text + "': not a number");
  return v;
}

int integer(const std::string& flag, const std::string& text) {
  const double v = number(flag, text);
  if (v != static_cast<int>(v)) throw std::invalid_argument(flag + " '" + text + "': not an integer");
  return static_cast<int>(v);
}

}  // namespace

edenet::IndexConfig indexConfig(const edenet::IndexConfig& base, const std::map<std::string, std::string>& flags) {
  edenet::IndexConfig c = base;
  for (const auto& kv : flags) {
    const std::string flag = "--index-" + kv.first;
    if (kv.first == "type") c.type = kv.second;
    else if (kv.first == "trees") c.trees = integer(flag, kv.second);
    else if (kv.first == "checks") c.checks = integer(flag, kv.second);
    else if (kv.first == "branching") c.branching = integer(flag, kv.second);
    else if (kv.first == "iterations") c.iterations = integer(flag, kv.second);
    else throw std::invalid_argument("unknown index flag " + flag);
  }
  const std::string error = c.validate();  // "index_trees = 0: must be in [1, 64]"
  if (!error.empty()) {
    const std::string key = error.substr(0, error.find(' '));
    std::string flag = "--" + key;
    for (char& ch : flag) ch = ch == '_' ? '-' : ch;
    throw std::invalid_argument(flag + ": " + error);
  }
  return c;
}

BuildMapArgs parseBuildMapArgs(int argc, char** argv) {
  BuildMapArgs a;
  ToolOptions options("build_map", "--bag BAG [--bag BAG]... --out MAP.h5 [options]",
                      "mapping-run bags -> a descriptor map file (validated first, written atomically)");
  // The --index-* values stay text here: indexConfig() checks them, naming the flag.
  auto index = [&a](const char* field) {
    return po::value<std::string>()->value_name("N")->notifier(
        [&a, field](const std::string& v) { a.index_flags[field] = v; });
  };
  const edenet::IndexConfig index_default;
  options.add()
      ("bag", po::value(&a.bags)->value_name("BAG"), "a mapping-run bag (repeatable: one run each)");
  options.spaceSeparated("bags", "bag", "\"B1 B2\"");
  options.add()
      ("out", po::value(&a.out)->value_name("MAP.h5"), "the map file to write (required unless --validate-only)")
      ("extend", po::value(&a.extend)->value_name("OLD.h5"), "append the bags as new runs to this map, keeping its entries")
      ("utm-zone", po::value(&a.utm_zone)->value_name("ZONE"),
       "the map's UTM zone, e.g. 19N (needed for poses from the pose topic; default: the first GPS bag's)")
      ("stride", withDefault(&a.stride_m, "M"), "metres of travel between map entries")
      ("both-directions", po::bool_switch(&a.both_directions),
       "also map each bag driven the other way (a run '<bag> reversed': sweeps newest first, channels mirrored), "
       "so a vehicle driving the road against the mapping run's direction is found");
  options.alias("stride-m", "stride", "M");
  options.addWeights(&a.common);
  options.add()
      ("validate-only", po::bool_switch(&a.validate_only), "print each bag's validation report and exit (0: no fatal problem)")
      ("max-scan-gap-s", po::value(&a.max_scan_gap_s)->value_name("S"),
       "validation: a longer gap between sweeps is reported (default: the config's window_max_gap_s)")
      ("max-fix-gap-s", withDefault(&a.max_fix_gap_s, "S"), "validation: a longer time without a usable GPS fix is reported")
      ("index-type", po::value<std::string>()->value_name("TYPE")->notifier(
           [&a](const std::string& v) { a.index_flags["type"] = v; }),
       ("descriptor index: linear | kdtree | kmeans (default " + index_default.type +
        "; with --extend every --index-* default is the map's own)").c_str())
      ("index-trees", index("trees"), ("kdtree: randomised trees (default " + std::to_string(index_default.trees) + ")").c_str())
      ("index-checks", index("checks"),
       ("leaves visited per query (default " + std::to_string(index_default.checks) + ")").c_str())
      ("index-branching", index("branching"),
       ("kmeans: branching factor (default " + std::to_string(index_default.branching) + ")").c_str())
      ("index-iterations", index("iterations"),
       ("kmeans: clustering iterations (default " + std::to_string(index_default.iterations) + ")").c_str());
  options.addCommon(&a.common);
  options.parse(argc, argv);
  try {
    indexConfig({}, a.index_flags);  // refuse a bad index setting before reading any bag
  } catch (const std::invalid_argument& e) {
    options.fail(e.what());
  }
  if (a.bags.empty()) options.fail("--bag is required");
  if (!a.validate_only && a.out.empty()) options.fail("--out is required");
  if (!(a.stride_m > 0)) options.fail("--stride must be > 0");
  if (!(a.max_fix_gap_s > 0)) options.fail("--max-fix-gap-s must be > 0");
  return a;
}

}  // namespace edenet::offline
