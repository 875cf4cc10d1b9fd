#include "edenet_localization/offline/build_map_args.hpp"

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace edenet::offline {

namespace {

[[noreturn]] void usage(const std::string& error) {
  std::cerr << "build_map: " << error << "\n" << kBuildMapUsage << kCommonUsage << "\n";
  std::exit(2);
}

double number(const std::string& flag, const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw std::invalid_argument(flag + " '" + text + "': not a number");
  return v;
}

int integer(const std::string& flag, const std::string& text) {
  const double v = number(flag, text);
  if (v != static_cast<int>(v)) throw std::invalid_argument(flag + " '" + text + "': not an integer");
  return static_cast<int>(v);
}

// --bags "a.bag b.bag": the one string a launch-file argument can carry.
void splitInto(const std::string& list, std::vector<std::string>* out) {
  std::istringstream in(list);
  for (std::string item; in >> item;) out->push_back(item);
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
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag.find(":=") != std::string::npos) continue;  // ROS remapping (roslaunch adds __name:=)
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) usage(flag + " needs a value");
        return argv[++i];
      };
      if (parseCommonFlag(flag, value, &a.common)) continue;
      if (flag == "--bag") a.bags.push_back(value());
      else if (flag == "--bags") splitInto(value(), &a.bags);
      else if (flag == "--weights") a.weights = value();
      else if (flag == "--out") a.out = value();
      else if (flag == "--extend") a.extend = value();
      else if (flag == "--utm-zone") a.utm_zone = value();
      else if (flag == "--stride-m") a.stride_m = number(flag, value());
      else if (flag == "--validate-only") a.validate_only = true;
      else if (flag == "--max-scan-gap-s") a.max_scan_gap_s = number(flag, value());
      else if (flag == "--max-fix-gap-s") a.max_fix_gap_s = number(flag, value());
      else if (flag.rfind("--index-", 0) == 0) a.index_flags[flag.substr(8)] = value();
      else usage("unknown argument '" + flag + "'");
    }
    indexConfig({}, a.index_flags);  // refuse a bad index setting before reading any bag
  } catch (const std::invalid_argument& e) {
    usage(e.what());
  }
  if (a.bags.empty()) usage("--bag is required");
  if (!a.validate_only && a.out.empty()) usage("--out is required");
  if (!(a.stride_m > 0)) usage("--stride-m must be > 0");
  if (!(a.max_fix_gap_s > 0)) usage("--max-fix-gap-s must be > 0");
  return a;
}

}  // namespace edenet::offline
