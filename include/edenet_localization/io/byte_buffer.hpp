// A whole file in memory with bounds-checked little-endian reads: every offset a header
// hands us is checked here, so a reader cannot index past the end of what was read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "edenet_localization/io/import_error.hpp"

namespace edenet::io {

/// Files above this are refused rather than read whole (a recording of several GB
/// should be split; see docs/importers.md).
constexpr size_t kMaxFileBytes = size_t(2) << 30;

class ByteBuffer {
 public:
  /// Reads `path` whole; throws ImportError when it cannot be opened or is too large.
  static ByteBuffer load(const std::string& path);
  ByteBuffer(std::string name, std::vector<uint8_t> bytes) : name_(std::move(name)), bytes_(std::move(bytes)) {}

  const std::string& name() const { return name_; }
  size_t size() const { return bytes_.size(); }
  const uint8_t* data() const { return bytes_.data(); }

  /// Throws unless [offset, offset + count) lies inside the file.
  void require(size_t offset, size_t count, const std::string& field) const;

  template <typename T>
  T read(size_t offset, const std::string& field) const {
    require(offset, sizeof(T), field);
    T value;
    std::memcpy(&value, bytes_.data() + offset, sizeof(T));  // host is little-endian (x86/ARM)
    return value;
  }

  [[noreturn]] void fail(const std::string& field, const std::string& fault) const {
    throw ImportError(name_, field, fault);
  }

 private:
  std::string name_;
  std::vector<uint8_t> bytes_;
};

/// `count` little-endian signed integer samples of `bytes` (2: int16, 4: int32) each from
/// `p` into `out` (int32 is exact in float up to 2^24). The caller has checked the range.
void readSignedSamples(const uint8_t* p, size_t bytes, size_t count, float* out);

/// Whole text file (same size limit); throws ImportError when it cannot be read.
std::string loadText(const std::string& path);

}  // namespace edenet::io
