#include "edenet_localization/offline/tool_options.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <set>
#include <typeinfo>

#include "edenet_localization/offline/tool_common.hpp"

namespace edenet::offline {

namespace {

// Prefix guessing off: a misspelt or shortened flag is an error, not another flag's value.
constexpr int kStyle = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;

bool isList(const po::option_description& d) {
  const auto* typed = dynamic_cast<const po::typed_value_base*>(d.semantic().get());
  return typed != nullptr && typed->value_type() == typeid(std::vector<std::string>);
}

void quietOption(po::options_description& group, bool* quiet) {
  group.add_options()("quiet", po::bool_switch(quiet), "no progress bar or report");
}

}  // namespace

ToolOptions::ToolOptions(std::string tool, std::string synopsis, std::string summary)
    : tool_(std::move(tool)),
      synopsis_(std::move(synopsis)),
      summary_(std::move(summary)),
      own_("Options"),
      common_("Configuration, bag topics and output (the same in every tool)") {}

po::options_description_easy_init ToolOptions::add() { return own_.add_options(); }

po::options_description_easy_init ToolOptions::group(const std::string& caption) {
  for (size_t i = 0; i < groups_.size(); ++i) {
    if (group_captions_[i] == caption) return groups_[i].add_options();
  }
  groups_.emplace_back(caption);
  group_captions_.push_back(caption);
  return groups_.back().add_options();
}

void ToolOptions::positional(const char* name, std::string* target, const char* description, bool required) {
  hidden_.add_options()(name, po::value(target));
  positional_.add(name, 1);
  positionals_.push_back({name, description, target, required});
}

void ToolOptions::alias(const char* old, const char* name, const char* value_name) {
  own_.add_options()(old, po::value<std::string>()->value_name(value_name),
                     ("older name of --" + std::string(name)).c_str());
  aliases_.push_back({old, name, false});
}

void ToolOptions::spaceSeparated(const char* many, const char* name, const char* value_name) {
  own_.add_options()(many, po::value<std::string>()->value_name(value_name),
                     ("several --" + std::string(name) + " in one space-separated argument").c_str());
  aliases_.push_back({many, name, true});
}

void ToolOptions::addCommon(CommonArgs* common) {
  common_target_ = common;
  SurveyTopics& t = common->topics;
  common_.add_options()
      ("config", po::value(&common->config)->value_name("YAML"),
       "the localizer configuration (default: the package's config/localizer.yaml)")
      ("overlay", po::value(&common->overlays)->value_name("YAML"),
       "a partial configuration whose keys override the config's (repeatable, applied in order)")
      ("set", po::value(&sets_)->value_name("KEY=VALUE"), "one configuration key, over the config and overlays (repeatable)")
      ("scan-topic", withDefault(&t.scan, "T"), "GprScan sweeps in the bag")
      ("odom-topic", withDefault(&t.odom, "T"), "odometry: the travelled distance ('': none)")
      ("pose-topic", withDefault(&t.pose, "T"), "poses in a metric frame ('': poses from the GPS fixes)")
      ("fix-topic", withDefault(&t.fix, "T"), "GPS fixes, used when there is no pose topic");
  quietOption(common_, &common->quiet);
}

void ToolOptions::addWeights(CommonArgs* common) {
  own_.add_options()("weights", po::value(&common->weights)->value_name("W.edenet"),
                     "EDENet weights (default: the configuration's weights key)");
}

void ToolOptions::addQuiet(bool* quiet) { quietOption(own_, quiet); }

po::variables_map ToolOptions::parse(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {  // before any check: help works on a broken line too
      std::cout << usage();
      std::exit(0);
    }
    if (arg.find(":=") == std::string::npos) args.push_back(arg);  // what ros::removeROSArgs drops
  }
  // Positional arguments past the tool's own are caught to be named in the error.
  std::vector<std::string> unexpected;
  po::options_description all = everything();
  all.add_options()("unexpected-argument", po::value(&unexpected));
  po::positional_options_description positional = positional_;
  positional.add("unexpected-argument", -1);
  po::variables_map vm;
  try {
    po::parsed_options parsed = po::command_line_parser(args).options(all).positional(positional).style(kStyle).run();
    // Walking back from the last flag: old spellings renamed, lists split, earlier repeats dropped.
    std::vector<po::option> kept;
    std::set<std::string> seen;
    for (auto it = parsed.options.rbegin(); it != parsed.options.rend(); ++it) {
      const auto alias = std::find_if(aliases_.begin(), aliases_.end(),
                                      [&](const Alias& a) { return a.from == it->string_key; });
      if (alias != aliases_.end() && alias->split) {
        std::vector<std::string> items;
        std::istringstream in(it->value.empty() ? "" : it->value.front());
        for (std::string item; in >> item;) items.push_back(item);
        for (auto item = items.rbegin(); item != items.rend(); ++item) {
          po::option one = *it;
          one.string_key = alias->to;
          one.value = {*item};
          kept.push_back(one);
        }
        continue;
      }
      if (alias != aliases_.end()) it->string_key = alias->to;
      const po::option_description* d = all.find_nothrow(it->string_key, false);
      const bool list = it->position_key >= 0 || (d != nullptr && isList(*d));
      if (list || seen.insert(it->string_key).second) kept.push_back(*it);
    }
    parsed.options.assign(kept.rbegin(), kept.rend());
    po::store(parsed, vm);
    po::notify(vm);
  } catch (const po::error& e) {
    fail(e.what());
  }
  if (!unexpected.empty()) fail("unexpected argument '" + unexpected.front() + "'");
  for (const Positional& p : positionals_) {
    if (p.required && p.target->empty()) fail(p.name + " is required");
  }
  if (common_target_ != nullptr) {
    for (const std::string& kv : sets_) {
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) fail("--set takes key=value, got '" + kv + "'");
      common_target_->sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    }
  }
  return vm;
}

void ToolOptions::fail(const std::string& error) const {
  std::cerr << tool_ << ": " << error << "\n\n" << usage();
  std::exit(2);
}

po::options_description ToolOptions::visible() const {
  po::options_description help(own_.options().empty() ? "Options" : "");
  help.add_options()("help,h", "print this usage and exit");
  po::options_description all;
  if (!own_.options().empty()) all.add(own_);
  for (const po::options_description& g : groups_) all.add(g);
  if (!common_.options().empty()) all.add(common_);
  all.add(help);
  return all;
}

po::options_description ToolOptions::everything() const {
  po::options_description all = visible();
  all.add(hidden_);
  return all;
}

std::string ToolOptions::usage() const {
  std::ostringstream out;
  out << tool_ << ": " << summary_ << "\nusage: " << tool_ << " " << synopsis_ << "\n";
  if (!positionals_.empty()) out << "\nArguments:\n";
  for (const Positional& p : positionals_) {
    // NAME, then the description wrapped at 80 columns beside it (as the options' are).
    constexpr size_t kColumn = 14, kWidth = 80;
    std::string line = "  " + p.name;
    std::istringstream words(p.description);
    bool first = true;
    for (std::string word; words >> word; first = false) {
      if (!first && line.size() + 1 + word.size() > kWidth) {
        out << line << "\n";
        line.clear();
      }
      line.resize(std::max(line.size() + (line.size() >= kColumn ? 1 : 0), kColumn), ' ');
      line += word;
    }
    out << line << "\n";
  }
  out << visible();  // its first group starts with a blank line
  return out.str();
}

}  // namespace edenet::offline
