#include "edenet_localization/core/flat_yaml.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <fstream>
#include <sstream>

#include "edenet_localization/util/text.hpp"

namespace edenet {

namespace {

bool validKey(const std::string& k) {
  if (k.empty() || !(std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_')) return false;
  for (char c : k) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// "<where>:<line>: <why>: '<the line>'", the line counted from 1 as editors do.
class Locator {
 public:
  Locator(const std::string& text, const std::string& where) : where_(where) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines_.push_back(trim(line));
  }
  [[noreturn]] void fail(int line0, const std::string& why) const {
    if (line0 < 0 || lines_.empty()) throw ConfigError(where_ + ": " + why);
    const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(line0), lines_.size() - 1);
    throw ConfigError(where_ + ":" + std::to_string(n + 1) + ": " + why + ": '" + lines_[n] + "'");
  }

 private:
  std::string where_;
  std::vector<std::string> lines_;
};

// Where the second document starts, if there is one. yaml-cpp 0.7's LoadAll never returns
// on some malformed files (a ',' before the first key is never consumed: every call yields
// one more empty document), so the documents are counted here, two at the most.
class SecondDocument : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark at = YAML::Mark::null_mark();
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) at = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

YAML::Node loadDocument(const std::string& text, const Locator& at) {
  // yaml-cpp 0.7 takes a quote left open before the final line break as closed by the
  // end of the input; a comment line after it makes the scalar run into the end of the
  // input, where yaml-cpp reports it. Line numbers are unchanged.
  const std::string input = text + "\n#";
  try {
    std::istringstream in(input);
    YAML::Parser parser(in);
    SecondDocument count;
    if (parser.HandleNextDocument(count) && parser.HandleNextDocument(count)) {
      at.fail(count.at.line, "more than one yaml document, or text outside the 'key: value' lines");
    }
    return YAML::Load(input);
  } catch (const YAML::ParserException& e) {
    if (e.msg == YAML::ErrorMsg::EOF_IN_SCALAR) at.fail(-1, "unterminated quote: a quoted value runs to the end of the file");
    at.fail(e.mark.line, e.msg);
  } catch (const YAML::Exception& e) {
    at.fail(e.mark.line, e.msg);
  }
}

}  // namespace

FlatYaml FlatYaml::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot read configuration file " + path);
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

FlatYaml FlatYaml::parse(const std::string& text, const std::string& where) {
  const Locator at(text, where);
  const YAML::Node root = loadDocument(text, at);
  FlatYaml y;
  y.where_ = where;
  if (root.IsNull()) return y;  // empty, or comments only
  if (!root.IsMap()) at.fail(root.Mark().line, "expected 'key: value' lines, found a single value or a list");
  for (const auto& entry : root) {
    const int line = entry.first.Mark().line;
    if (!entry.first.IsScalar()) at.fail(line, "a key must be a name");
    const std::string key = entry.first.Scalar();
    if (!validKey(key)) at.fail(line, "'" + key + "' is not a valid key");
    // rosparam would get `on:` or `null:` as a boolean or a null, not a parameter name.
    if (entry.first.Tag() == "?" && resolveYamlScalar(key, "?").type != YamlScalar::Type::kString)
      at.fail(line, "key '" + key + "' is not a string to YAML 1.1 (rosparam): quote or rename it");
    if (y.values_.count(key)) at.fail(line, "duplicate key '" + key + "'");
    const YAML::Node& node = entry.second;
    if (node.IsSequence() || node.IsMap())
      at.fail(line, "key '" + key + "': lists and maps are not supported (flat key: value only)");
    if (node.IsNull()) at.fail(line, "key '" + key + "' has no value");  // `a:`, `a: ~`, `a: null`
    YamlScalar value = resolveYamlScalar(node.Scalar(), node.Tag());
    if (value.type == YamlScalar::Type::kNull) at.fail(line, "key '" + key + "' has no value");
    y.values_[key] = std::move(value);
  }
  return y;
}

void FlatYaml::set(const std::string& key, const std::string& value) {
  if (!validKey(key)) throw ConfigError("'" + key + "' is not a valid parameter name");
  const std::string text = trim(value);
  if (text.empty()) {  // "--set map=": no map, as the empty string in a file says
    values_[key] = resolveYamlScalar("", "!");
    return;
  }
  if (text.find('\n') != std::string::npos) throw ConfigError("--set " + key + ": one line expected");
  const FlatYaml one = parse(key + ": " + text, "--set " + key + "=" + text);
  values_[key] = one.values_.at(key);
}

void FlatYaml::overlay(const FlatYaml& other) {
  for (const auto& kv : other.values_) values_[kv.first] = kv.second;
  where_ += " + " + other.where_;
}

// The getters as RosParamSource reads the parameter server: a number takes an integer, an
// integer no float, a string only a string. Integers beyond 32 bits cannot reach the
// server (XML-RPC refuses them), so they are no number here either.
namespace {
bool int32(const YamlScalar& s) {
  return s.type == YamlScalar::Type::kInt && s.integer >= INT_MIN && s.integer <= INT_MAX;
}
}  // namespace

bool FlatYaml::getBool(const std::string& key, bool* value) const {
  const YamlScalar& s = values_.at(key);
  if (s.type != YamlScalar::Type::kBool) return false;
  *value = s.boolean;
  return true;
}

bool FlatYaml::getInt(const std::string& key, int* value) const {
  const YamlScalar& s = values_.at(key);
  if (!int32(s)) return false;
  *value = static_cast<int>(s.integer);
  return true;
}

bool FlatYaml::getDouble(const std::string& key, double* value) const {
  const YamlScalar& s = values_.at(key);
  if (s.type == YamlScalar::Type::kFloat) *value = s.real;
  else if (int32(s)) *value = static_cast<double>(s.integer);
  else return false;
  return true;
}

bool FlatYaml::getString(const std::string& key, std::string* value) const {
  const YamlScalar& s = values_.at(key);
  if (s.type != YamlScalar::Type::kString) return false;
  *value = s.text;
  return true;
}

std::vector<std::string> FlatYaml::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : values_) out.push_back(kv.first);
  return out;
}

}  // namespace edenet
