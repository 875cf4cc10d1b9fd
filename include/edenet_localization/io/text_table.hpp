// Small text formats shared by the readers: "KEY = value" / "KEY:value" headers and
// numeric tables (comma, tab or space separated), parsed strictly.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace edenet::io {

/// Keys upper-cased and trimmed; a later duplicate key overwrites. Lines without the
/// separator are kept under "#<line number>" (the HD file's free text lines).
std::map<std::string, std::string> parseKeyValues(const std::string& text, char separator);

/// The whole string as a finite double, or throws ImportError(file, field, ...).
double parseNumber(const std::string& text, const std::string& file, const std::string& field);

/// Looks `key` up and parses it; throws naming the key when absent or not a number.
double requireNumber(const std::map<std::string, std::string>& kv, const std::string& key,
                     const std::string& file);

struct NumericTable {
  std::vector<std::vector<double>> rows;
  std::vector<int> line_numbers;  ///< 1-based source line of each row (for messages)
  bool had_header = false;
  std::vector<std::string> header;  ///< the header line's fields, when had_header
};

/// Every non-empty line must hold `columns` numbers (columns <= 0: as many as the first
/// row). A first line that is not numeric is taken as a column header. Throws naming the
/// line and column on anything else.
NumericTable parseNumericTable(const std::string& text, const std::string& file, int columns);

}  // namespace edenet::io
