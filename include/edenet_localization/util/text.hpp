// Small text helpers shared by the config parser and the vendor-format readers.
#pragma once

#include <algorithm>
#include <cctype>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace edenet {

/// `s` without leading and trailing whitespace.
inline std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

/// Parses all of `s` as a number (std::stod's syntax: "inf" and "nan" included): false
/// when it is empty, not a number, or followed by anything else ("4abc").
inline bool parseWholeNumber(const std::string& s, double* out) {
  size_t used = 0;
  try {
    *out = std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

/// The items of a list written with spaces or commas between them ("0 -1, 0.5"); none
/// for an empty or blank text.
inline std::vector<std::string> listItems(const std::string& text) {
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream in(spaced);
  std::vector<std::string> items;
  for (std::string item; in >> item;) items.push_back(item);
  return items;
}

}  // namespace edenet
