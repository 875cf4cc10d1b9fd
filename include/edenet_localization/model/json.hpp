// A minimal JSON reader for the weights-file header: objects, arrays, strings (with the
// standard escapes; \u limited to the basic plane), numbers, true/false/null. Strict:
// trailing garbage, a depth over 64 or a malformed token throws std::runtime_error with
// the byte offset, so a corrupted header is reported rather than half-read.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace edenet {

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::map<std::string, JsonValue> object;

  bool isNumber() const { return kind == Kind::kNumber; }
  bool isString() const { return kind == Kind::kString; }
  bool isBool() const { return kind == Kind::kBool; }
  bool isArray() const { return kind == Kind::kArray; }
  bool isObject() const { return kind == Kind::kObject; }
  /// Member `key` of an object, or nullptr when absent (or this is not an object).
  const JsonValue* find(const std::string& key) const;
};

JsonValue parseJson(const std::string& text);

}  // namespace edenet
