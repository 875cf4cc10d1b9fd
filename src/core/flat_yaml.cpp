#include "edenet_localization/core/flat_yaml.hpp"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdlib>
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

}  // namespace

FlatYaml FlatYaml::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot read configuration file " + path);
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

FlatYaml FlatYaml::parse(const std::string& text, const std::string& where) {
  FlatYaml y;
  y.where_ = where;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    auto fail = [&](const std::string& why) {
      throw ConfigError(where + ":" + std::to_string(number) + ": " + why + ": '" + trim(line) + "'");
    };
    // Strip a comment: a '#' outside quotes.
    bool in_quote = false;
    char quote = 0;
    size_t cut = line.size();
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (in_quote) {
        if (c == quote) in_quote = false;
      } else if (c == '"' || c == '\'') {
        in_quote = true;
        quote = c;
      } else if (c == '#') {
        cut = i;
        break;
      }
    }
    if (in_quote) fail("unterminated quote");
    const std::string body = line.substr(0, cut);
    if (trim(body).empty()) continue;
    if (std::isspace(static_cast<unsigned char>(body[0]))) fail("nested values are not supported (flat key: value only)");
    const size_t colon = body.find(':');
    if (colon == std::string::npos) fail("expected 'key: value'");
    const std::string key = trim(body.substr(0, colon));
    std::string value = trim(body.substr(colon + 1));
    if (!validKey(key)) fail("'" + key + "' is not a valid key");
    if (value.empty()) fail("key '" + key + "' has no value (nested maps are not supported)");
    if (value[0] == '[' || value[0] == '{' || (value[0] == '-' && value.size() > 1 && value[1] == ' ')) {
      fail("lists and maps are not supported");
    }
    if (y.values_.count(key)) fail("duplicate key '" + key + "'");
    Scalar s;
    if ((value[0] == '"' || value[0] == '\'') && value.size() >= 2 && value.back() == value[0]) {
      s.text = value.substr(1, value.size() - 2);
      s.quoted = true;
    } else {
      s.text = value;
    }
    y.values_[key] = s;
  }
  return y;
}

void FlatYaml::set(const std::string& key, const std::string& value) {
  if (!validKey(key)) throw ConfigError("'" + key + "' is not a valid parameter name");
  values_[key] = Scalar{trim(value), false};
}

void FlatYaml::overlay(const FlatYaml& other) {
  for (const auto& kv : other.values_) values_[kv.first] = kv.second;
  where_ += " + " + other.where_;
}

bool FlatYaml::getBool(const std::string& key, bool* value) const {
  const Scalar& s = values_.at(key);
  if (s.quoted) return false;
  if (s.text == "true" || s.text == "True" || s.text == "TRUE") return *value = true, true;
  if (s.text == "false" || s.text == "False" || s.text == "FALSE") return *value = false, true;
  return false;
}

bool FlatYaml::getInt(const std::string& key, int* value) const {
  const Scalar& s = values_.at(key);
  if (s.quoted || s.text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || v < INT_MIN || v > INT_MAX) return false;
  *value = static_cast<int>(v);
  return true;
}

bool FlatYaml::getDouble(const std::string& key, double* value) const {
  const Scalar& s = values_.at(key);
  if (s.quoted || s.text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.text.c_str(), &end);
  if (*end != '\0' || errno == ERANGE) return false;
  *value = v;
  return true;
}

bool FlatYaml::getString(const std::string& key, std::string* value) const {
  *value = values_.at(key).text;
  return true;
}

std::vector<std::string> FlatYaml::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : values_) out.push_back(kv.first);
  return out;
}

}  // namespace edenet
