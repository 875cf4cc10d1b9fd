// The NumPy .npy format (versions 1-3), read and written directly: header dictionary,
// dtype and shape checked against the file size before any element is touched.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/io/byte_buffer.hpp"

namespace edenet::io {

class NpyArray {
 public:
  /// Reads and checks `path`; throws ImportError naming the header field at fault.
  static NpyArray load(const std::string& path);
  static NpyArray parse(ByteBuffer bytes);

  const std::string& descr() const { return descr_; }  ///< e.g. "<f4", "|u1"
  const std::vector<size_t>& shape() const { return shape_; }
  bool fortranOrder() const { return fortran_; }
  size_t size() const { return count_; }
  /// Element at C-order multi-index `index` (one entry per dimension) as a double.
  double at(const std::vector<size_t>& index) const;
  /// Element number `flat` in C order.
  double atFlat(size_t flat) const;

 private:
  NpyArray(ByteBuffer bytes) : bytes_(std::move(bytes)) {}
  ByteBuffer bytes_;
  std::string descr_;
  char kind_ = 0;  // 'f', 'i', 'u'
  size_t item_ = 0, offset_ = 0, count_ = 0;
  bool fortran_ = false;
  std::vector<size_t> shape_;
};

/// Writes a C-order little-endian array (descr "<f4" or "<f8") with a version 1.0 header.
/// Throws std::runtime_error when the file cannot be written completely.
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const std::vector<float>& data);
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const std::vector<double>& data);
/// Same for raw bytes of any supported descr (used by tests to write other dtypes).
void writeNpyRaw(const std::string& path, const std::string& descr, const std::vector<size_t>& shape,
                 const void* data, size_t bytes, bool fortran_order = false);

}  // namespace edenet::io
