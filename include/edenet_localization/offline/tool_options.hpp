// The one command-line convention of the package's tools, on boost::program_options. A tool
// declares its own options (and takes the shared ones with addCommon / addWeights /
// addQuiet); parse() then treats --help / -h and every usage error the same way in every
// tool: --help prints the usage (generated from the option descriptions) on stdout and exits
// 0; a bad or missing argument prints "<tool>: <error naming the flag>" and the usage on
// stderr and exits 2. Runtime errors stay the tool's (exit 1, runTool).
#pragma once

#include <deque>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <boost/program_options.hpp>

namespace edenet::offline {

namespace po = boost::program_options;
struct CommonArgs;

class ToolOptions {
 public:
  /// `synopsis`: what follows the tool's name on the usage line; `summary`: what the tool
  /// does, in one line.
  ToolOptions(std::string tool, std::string synopsis, std::string summary);
  ToolOptions(const ToolOptions&) = delete;  // parse() writes through pointers into *this
  ToolOptions& operator=(const ToolOptions&) = delete;

  /// The tool's own options: add()("out", po::value(&out)->value_name("FILE"), "...").
  po::options_description_easy_init add();
  /// More of its own options, printed under `caption`.
  po::options_description_easy_init group(const std::string& caption);
  /// The next positional argument, NAME in the usage; a required one missing is a usage error.
  void positional(const char* name, std::string* target, const char* description, bool required = true);
  /// `old` is another spelling of option `name` (a renamed flag that callers may still use).
  void alias(const char* old, const char* name, const char* value_name);
  /// `many` takes a space-separated list, each item one `name` in its place on the line (a
  /// launch-file argument carries one string): --bags "a b" is --bag a --bag b.
  void spaceSeparated(const char* many, const char* name, const char* value_name);

  /// --config, --overlay, --set, --scan-topic / --odom-topic / --pose-topic / --fix-topic and
  /// --quiet into *common: the tools over survey bags.
  void addCommon(CommonArgs* common);
  /// --weights into common->weights, among the tool's own options: the tools that run the model.
  void addWeights(CommonArgs* common);
  /// --quiet alone, for a tool without the rest of addCommon.
  void addQuiet(bool* quiet);

  /// Parses argv; ROS remapping arguments (name:=value, which roslaunch appends) are skipped.
  /// A flag given twice: the last one wins (so a launch file's `extra` argument can override
  /// a flag the launch file passes already); a list flag collects every one.
  po::variables_map parse(int argc, char** argv);
  /// A usage error the tool finds after parse(): prints it and the usage, exits 2.
  [[noreturn]] void fail(const std::string& error) const;
  std::string usage() const;

 private:
  std::string tool_, synopsis_, summary_;
  po::options_description own_, common_, hidden_;
  std::deque<po::options_description> groups_;  ///< deque: group() hands out references into it
  std::vector<std::string> group_captions_;     ///< options_description keeps its caption private
  po::positional_options_description positional_;
  struct Positional {
    std::string name, description;
    const std::string* target;
    bool required;
  };
  std::vector<Positional> positionals_;
  struct Alias {
    std::string from, to;
    bool split;
  };
  std::vector<Alias> aliases_;
  CommonArgs* common_target_ = nullptr;
  std::vector<std::string> sets_;  ///< --set texts, split into common_target_->sets by parse()

  po::options_description everything() const;  ///< what the parser knows, hidden ones too
  po::options_description visible() const;     ///< what the usage lists
};

/// A value option showing its target's initial value (the one default, the struct's) in the
/// usage: add()("length", withDefault(&run.length_m, "M"), "distance driven").
template <class T>
po::typed_value<T>* withDefault(T* target, const char* value_name) {
  std::ostringstream text;
  text.precision(15);
  text << *target;
  return po::value(target)->value_name(value_name)->default_value(*target, text.str());
}
inline po::typed_value<std::string>* withDefault(std::string* target, const char* value_name) {
  po::typed_value<std::string>* v = po::value(target)->value_name(value_name);
  return target->empty() ? v : v->default_value(*target);
}

}  // namespace edenet::offline
