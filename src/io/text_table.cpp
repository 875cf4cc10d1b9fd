#include "edenet_localization/io/text_table.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "edenet_localization/util/text.hpp"
#include "edenet_localization/io/import_error.hpp"

namespace edenet::io {

namespace {
using edenet::trim;

// Any run of separators splits: a CSV here never has empty cells, so "1, 2" and "1\t2"
// read the same.
std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string cur;
  for (char ch : line) {
    if (ch == ',' || ch == ';' || ch == '\t' || ch == ' ' || ch == '\r') {
      if (!cur.empty()) fields.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) fields.push_back(cur);
  return fields;
}

bool tryNumber(const std::string& text, double* out) {
  if (text.empty() || text.size() > 64) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return false;
  *out = v;
  return true;
}
}  // namespace

std::map<std::string, std::string> parseKeyValues(const std::string& text, char separator) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t pos = line.find(separator);
    if (pos == std::string::npos) {
      if (!trim(line).empty()) kv["#" + std::to_string(number)] = trim(line);
      continue;
    }
    std::string key = trim(line.substr(0, pos));
    for (char& ch : key) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    kv[key] = trim(line.substr(pos + 1));
  }
  return kv;
}

double parseNumber(const std::string& text, const std::string& file, const std::string& field) {
  double v = 0.0;
  if (!tryNumber(trim(text), &v)) throw ImportError(file, field, "'" + text.substr(0, 40) + "' is not a finite number");
  return v;
}

double requireNumber(const std::map<std::string, std::string>& kv, const std::string& key, const std::string& file) {
  const auto it = kv.find(key);
  if (it == kv.end()) throw ImportError(file, key, "missing");
  return parseNumber(it->second, file, key);
}

NumericTable parseNumericTable(const std::string& text, const std::string& file, int columns) {
  NumericTable table;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> fields = splitFields(line);
    if (fields.empty()) continue;
    std::vector<double> row(fields.size());
    bool numeric = true;
    for (size_t k = 0; k < fields.size() && numeric; ++k) numeric = tryNumber(fields[k], &row[k]);
    if (!numeric) {
      if (table.rows.empty() && !table.had_header) {
        table.had_header = true;  // a column header such as "E N Z"
        table.header = fields;
        continue;
      }
      throw ImportError(file, "line " + std::to_string(number), "holds a value that is not a finite number");
    }
    if (columns <= 0) columns = static_cast<int>(row.size());
    if (static_cast<int>(row.size()) != columns)
      throw ImportError(file, "line " + std::to_string(number),
                        std::to_string(row.size()) + " columns, expected " + std::to_string(columns));
    table.rows.push_back(std::move(row));
    table.line_numbers.push_back(number);
  }
  return table;
}

}  // namespace edenet::io
