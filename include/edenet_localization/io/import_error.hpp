// The one error every reader throws: which file, which field, what is wrong with it.
#pragma once

#include <stdexcept>
#include <string>

namespace edenet::io {

/// Thrown for any malformed, truncated or inconsistent input. what() reads
/// "<file>: <field>: <fault>" so a user can find the byte or line that is wrong.
class ImportError : public std::runtime_error {
 public:
  ImportError(const std::string& file, const std::string& field, const std::string& fault)
      : std::runtime_error(file + ": " + field + ": " + fault), file_(file), field_(field), fault_(fault) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& fault() const { return fault_; }

 private:
  std::string file_, field_, fault_;
};

}  // namespace edenet::io
