#include "edenet_localization/core/yaml_scalar.hpp"

#include <cctype>
#include <cstdlib>
#include <limits>
#include <vector>

namespace edenet {
namespace {

// PyYAML's implicit resolvers (yaml/resolver.py), one matcher each. Written as scanners,
// not std::regex: libstdc++'s regex recurses per character, and a fuzzed file holds scalars
// of any length. Every pattern is deterministic, so no backtracking is needed.
class Scan {
 public:
  explicit Scan(const std::string& s) : s_(s) {}
  bool done() const { return i_ == s_.size(); }
  bool eat(char c) {
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  bool eatIf(bool (*pred)(char)) {
    if (i_ < s_.size() && pred(s_[i_])) return ++i_, true;
    return false;
  }
  void eatAll(bool (*pred)(char)) {
    while (eatIf(pred)) {
    }
  }
  bool eatWord(const char* const* words) {  // one of `words` (nullptr-terminated)
    for (; *words; ++words) {
      const std::string w(*words);
      if (s_.compare(i_, w.size(), w) == 0) return i_ += w.size(), true;
    }
    return false;
  }
  char peek(std::size_t ahead = 0) const { return i_ + ahead < s_.size() ? s_[i_ + ahead] : '\0'; }

 private:
  const std::string& s_;
  std::size_t i_ = 0;
};

bool digit(char c) { return c >= '0' && c <= '9'; }
bool digitOr_(char c) { return digit(c) || c == '_'; }
bool octalOr_(char c) { return (c >= '0' && c <= '7') || c == '_'; }
bool binaryOr_(char c) { return c == '0' || c == '1' || c == '_'; }
bool hexOr_(char c) { return std::isxdigit(static_cast<unsigned char>(c)) || c == '_'; }
bool nonZero(char c) { return c >= '1' && c <= '9'; }
bool blank(char c) { return c == ' ' || c == '\t'; }

// (?::[0-5]?[0-9])+ : base-60 groups.
bool eatSexagesimal(Scan& s) {
  int groups = 0;
  while (s.peek() == ':') {
    const bool two = s.peek(1) >= '0' && s.peek(1) <= '5' && digit(s.peek(2));
    if (!digit(s.peek(1))) return false;
    s.eat(':');
    s.eatIf(digit);
    if (two) s.eatIf(digit);
    ++groups;
  }
  return groups > 0;
}

bool eatSign(Scan& s) { return s.eat('-') || s.eat('+'); }

bool isBool(const std::string& t, bool* value) {
  static const char* const kTrue[] = {"yes", "Yes", "YES", "true", "True", "TRUE", "on", "On", "ON"};
  static const char* const kFalse[] = {"no", "No", "NO", "false", "False", "FALSE", "off", "Off", "OFF"};
  for (const char* w : kTrue)
    if (t == w) return *value = true, true;
  for (const char* w : kFalse)
    if (t == w) return *value = false, true;
  return false;
}

bool isNull(const std::string& t) { return t.empty() || t == "~" || t == "null" || t == "Null" || t == "NULL"; }

bool isInt(const std::string& t) {
  auto whole = [&](auto&& body) {
    Scan s(t);
    eatSign(s);
    return body(s) && s.done();
  };
  return whole([](Scan& s) { return s.eat('0') && s.eat('b') && s.eatIf(binaryOr_) && (s.eatAll(binaryOr_), true); }) ||
         whole([](Scan& s) { return s.eat('0') && s.eatIf(octalOr_) && (s.eatAll(octalOr_), true); }) ||
         whole([](Scan& s) { return s.eat('0'); }) ||
         whole([](Scan& s) { return s.eatIf(nonZero) && (s.eatAll(digitOr_), true); }) ||
         whole([](Scan& s) { return s.eat('0') && s.eat('x') && s.eatIf(hexOr_) && (s.eatAll(hexOr_), true); }) ||
         whole([](Scan& s) { return s.eatIf(nonZero) && (s.eatAll(digitOr_), eatSexagesimal(s)); });
}

bool isFloat(const std::string& t) {
  auto exponent = [](Scan& s) {  // (?:[eE][-+][0-9]+)?
    if (!(s.eat('e') || s.eat('E'))) return true;
    return eatSign(s) && s.eatIf(digit) && (s.eatAll(digit), true);
  };
  auto whole = [&](bool sign, auto&& body) {
    Scan s(t);
    if (sign) eatSign(s);
    return body(s) && s.done();
  };
  static const char* const kInf[] = {"inf", "Inf", "INF", nullptr};
  static const char* const kNan[] = {"nan", "NaN", "NAN", nullptr};
  return whole(true, [&](Scan& s) {
           return s.eatIf(digit) && (s.eatAll(digitOr_), s.eat('.')) && (s.eatAll(digitOr_), exponent(s));
         }) ||
         whole(false, [&](Scan& s) { return s.eat('.') && s.eatIf(digit) && (s.eatAll(digitOr_), exponent(s)); }) ||
         whole(true, [](Scan& s) {
           return s.eatIf(digit) && (s.eatAll(digitOr_), eatSexagesimal(s)) && s.eat('.') && (s.eatAll(digitOr_), true);
         }) ||
         whole(true, [](Scan& s) { return s.eat('.') && s.eatWord(kInf); }) ||
         whole(false, [](Scan& s) { return s.eat('.') && s.eatWord(kNan); });
}

bool isTimestamp(const std::string& t) {
  auto digits = [](Scan& s, int n) {
    for (int k = 0; k < n; ++k)
      if (!s.eatIf(digit)) return false;
    return true;
  };
  {  // 2001-12-14
    Scan s(t);
    if (digits(s, 4) && s.eat('-') && digits(s, 2) && s.eat('-') && digits(s, 2) && s.done()) return true;
  }
  // 2001-12-14t21:59:43.10-05:00, 2001-12-14 21:59:43.10 -5
  Scan s(t);
  if (!(digits(s, 4) && s.eat('-') && s.eatIf(digit))) return false;
  s.eatIf(digit);
  if (!(s.eat('-') && s.eatIf(digit))) return false;
  s.eatIf(digit);
  if (!(s.eat('T') || s.eat('t'))) {
    if (!s.eatIf(blank)) return false;
    s.eatAll(blank);
  }
  if (!s.eatIf(digit)) return false;
  s.eatIf(digit);
  if (!(s.eat(':') && digits(s, 2) && s.eat(':') && digits(s, 2))) return false;
  if (s.eat('.')) s.eatAll(digit);
  if (s.done()) return true;
  s.eatAll(blank);
  if (s.eat('Z')) return s.done();
  if (!(eatSign(s) && s.eatIf(digit))) return false;
  s.eatIf(digit);
  if (s.eat(':') && !digits(s, 2)) return false;
  return s.done();
}

// The constructors (yaml/constructor.py: construct_yaml_int, construct_yaml_float).
std::string withoutUnderscores(const std::string& t) {
  std::string out;
  for (char c : t)
    if (c != '_') out += c;
  return out;
}

bool parseBase(const std::string& digits, int base, long long sign, long long* out) {
  if (digits.empty()) return false;  // "0b_": Python's int() refuses it
  long long v = 0;
  for (char c : digits) {
    const int d = digit(c) ? c - '0' : std::tolower(static_cast<unsigned char>(c)) - 'a' + 10;
    if (__builtin_mul_overflow(v, base, &v) || __builtin_add_overflow(v, sign * d, &v)) return false;
  }
  *out = v;
  return true;
}

// Splits "1:30:05" into its base-60 parts, most significant first.
std::vector<std::string> sexagesimalParts(const std::string& t) {
  std::vector<std::string> parts(1);
  for (char c : t) {
    if (c == ':') parts.emplace_back();
    else parts.back() += c;
  }
  return parts;
}

YamlScalar constructInt(const std::string& text) {
  YamlScalar r;
  r.text = text;
  std::string v = withoutUnderscores(text);
  const long long sign = v[0] == '-' ? -1 : 1;
  if (v[0] == '-' || v[0] == '+') v.erase(0, 1);
  bool ok = true;
  if (v == "0") r.integer = 0;
  else if (v.compare(0, 2, "0b") == 0) ok = parseBase(v.substr(2), 2, sign, &r.integer);
  else if (v.compare(0, 2, "0x") == 0) ok = parseBase(v.substr(2), 16, sign, &r.integer);
  else if (v[0] == '0') ok = parseBase(v, 8, sign, &r.integer);
  else if (v.find(':') != std::string::npos) {
    long long total = 0;
    for (const std::string& part : sexagesimalParts(v)) {
      long long p = 0;
      ok = ok && parseBase(part, 10, sign, &p) && !__builtin_mul_overflow(total, 60, &total) &&
           !__builtin_add_overflow(total, p, &total);
    }
    r.integer = total;
  } else {
    ok = parseBase(v, 10, sign, &r.integer);
  }
  if (!ok) {
    r.type = YamlScalar::Type::kOther;
    r.other = "an integer beyond 64 bits or without digits";
    return r;
  }
  r.type = YamlScalar::Type::kInt;
  return r;
}

YamlScalar constructFloat(const std::string& text) {
  YamlScalar r;
  r.type = YamlScalar::Type::kFloat;
  r.text = text;
  std::string v = withoutUnderscores(text);
  for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const double sign = v[0] == '-' ? -1.0 : 1.0;
  if (v[0] == '-' || v[0] == '+') v.erase(0, 1);
  if (v == ".inf") {
    r.real = sign * std::numeric_limits<double>::infinity();
  } else if (v == ".nan") {
    r.real = std::numeric_limits<double>::quiet_NaN();
  } else if (v.find(':') != std::string::npos) {
    double total = 0.0;
    for (const std::string& part : sexagesimalParts(v)) total = total * 60.0 + std::strtod(part.c_str(), nullptr);
    r.real = sign * total;
  } else {
    r.real = sign * std::strtod(v.c_str(), nullptr);  // the matcher admitted only what strtod reads whole
  }
  return r;
}

YamlScalar other(const std::string& text, const std::string& what) {
  YamlScalar r;
  r.type = YamlScalar::Type::kOther;
  r.text = text;
  r.other = what;
  return r;
}

YamlScalar string(const std::string& text) {
  YamlScalar r;
  r.text = text;
  return r;
}

YamlScalar implicit(const std::string& text) {
  YamlScalar r;
  r.text = text;
  if (isBool(text, &r.boolean)) {
    r.type = YamlScalar::Type::kBool;
    return r;
  }
  if (isFloat(text)) return constructFloat(text);
  if (isInt(text)) return constructInt(text);
  if (isNull(text)) {
    r.type = YamlScalar::Type::kNull;
    return r;
  }
  if (isTimestamp(text)) return other(text, "a timestamp");
  if (text == "=" || text == "<<") return other(text, "a YAML 1.1 special key");
  return r;
}

}  // namespace

YamlScalar resolveYamlScalar(const std::string& text, const std::string& tag) {
  static const std::string kCore = "tag:yaml.org,2002:";
  if (tag == "?") return implicit(text);
  if (tag == "!" || tag == kCore + "str") return string(text);
  if (tag == kCore + "int") return isInt(text) ? constructInt(text) : other(text, "not an integer (tagged !!int)");
  if (tag == kCore + "float") {
    if (isFloat(text)) return constructFloat(text);
    if (!isInt(text)) return other(text, "not a number (tagged !!float)");
    YamlScalar r = constructInt(text);
    if (r.type == YamlScalar::Type::kInt) r.real = static_cast<double>(r.integer), r.type = YamlScalar::Type::kFloat;
    return r;
  }
  if (tag == kCore + "bool") {  // construct_yaml_bool: yes/no/true/false/on/off in any case
    std::string lower;
    for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    YamlScalar r = string(text);
    if (!isBool(lower, &r.boolean)) return other(text, "not a boolean (tagged !!bool)");
    r.type = YamlScalar::Type::kBool;
    return r;
  }
  if (tag == kCore + "null") {
    YamlScalar r;
    r.type = YamlScalar::Type::kNull;
    r.text = text;
    return r;
  }
  return other(text, "tagged " + tag);
}

}  // namespace edenet
