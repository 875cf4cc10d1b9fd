// Small HDF5 helpers shared by the package's files (map files, exported training
// windows): typed datasets and attributes, an atomic writer, and a reader whose every
// failure names the file and the item.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/util/atomic_file.hpp"

namespace edenet {

class H5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Closes an HDF5 handle on scope exit.
class H5Handle {
 public:
  H5Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~H5Handle() {
    if (id_ >= 0) close_(id_);
  }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// Writes a new HDF5 file atomically (edenet::AtomicPath): commit() flushes it and
/// renames it over `path`. Destroyed without commit() (an exception,
/// a crash), the temporary is removed and `path` is untouched.
class H5Writer {
 public:
  /// `userblock`: bytes reserved before the HDF5 data (0, or a power of two >= 512) for
  /// the caller to fill in commit()'s `before_rename` (the map file's seal).
  explicit H5Writer(const std::string& path, std::size_t userblock = 0);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  void attr(const char* name, const std::string& value);
  void attr(const char* name, double value);
  void dataset(const char* name, const std::vector<float>& v, const std::vector<hsize_t>& dims);
  /// `v`: as many floats as `dims` holds.
  void dataset(const char* name, const float* v, const std::vector<hsize_t>& dims);
  void dataset(const char* name, const std::vector<double>& v, const std::vector<hsize_t>& dims);
  void dataset(const char* name, const std::vector<uint16_t>& v, const std::vector<hsize_t>& dims);
  void dataset(const char* name, const std::vector<int32_t>& v, const std::vector<hsize_t>& dims);
  void dataset(const char* name, const std::vector<uint8_t>& v, const std::vector<hsize_t>& dims);
  /// Closes the temporary, runs `before_rename(temporary path)` if given, fsyncs and
  /// renames it over the target.
  void commit(const std::function<void(const std::string&)>& before_rename = {});

  const std::string& path() const { return path_.target(); }

 private:
  void write(const char* name, hid_t file_type, hid_t mem_type, const void* data, const std::vector<hsize_t>& dims);
  AtomicPath path_;
  hid_t file_ = -1;
};

/// Reads an HDF5 file; every failure is an H5Error "<what> <path>: <fault>".
class H5Reader {
 public:
  /// `what` names the kind of file in messages ("map file", "window file").
  H5Reader(const std::string& path, const std::string& what);
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  [[noreturn]] void fail(const std::string& fault) const;
  std::string text(const char* name) const;
  double number(const char* name) const;
  bool hasDataset(const char* name) const;
  bool hasAttr(const char* name) const;
  /// The dataset's dimensions (fails when missing).
  std::vector<hsize_t> dims(const char* name) const;
  /// Reads a dataset whose shape must equal `expected` (rank and every extent).
  std::vector<float> floats(const char* name, const std::vector<hsize_t>& expected) const;
  std::vector<double> doubles(const char* name, const std::vector<hsize_t>& expected) const;
  std::vector<uint16_t> uint16s(const char* name, const std::vector<hsize_t>& expected) const;
  std::vector<int32_t> int32s(const char* name, const std::vector<hsize_t>& expected) const;
  std::vector<uint8_t> bytes(const char* name, const std::vector<hsize_t>& expected) const;
  /// The byte offset in the file of a float dataset of shape `expected` stored in the
  /// memory layout (contiguous, uncompressed: what H5Writer writes), SIZE_MAX when it is
  /// stored otherwise; fails when its bytes would lie past the end of the file. The map
  /// reader views such descriptors in place in its mapping of the (sealed) file.
  std::size_t floatsOffset(const char* name, const std::vector<hsize_t>& expected) const;

 private:
  template <typename T>
  std::vector<T> read(const char* name, hid_t mem_type, const std::vector<hsize_t>& expected) const;
  /// Reads `size` bytes of a contiguous dataset straight from the file into `out`;
  /// false when the dataset is not stored so (the caller falls back to H5Dread).
  bool readDirect(const char* name, hid_t set, hid_t mem_type, void* out, std::size_t size) const;
  /// Where a dataset stored so lies: its file offset and HDF5's file descriptor; false when
  /// it is not stored in the memory layout; fails when it lies past the end of the file.
  bool directRegion(const char* name, hid_t set, hid_t mem_type, std::size_t size, haddr_t* offset, int* fd) const;
  std::string path_, what_;
  hid_t file_ = -1;
};

}  // namespace edenet
