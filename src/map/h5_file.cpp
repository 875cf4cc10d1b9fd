#include "edenet_localization/map/h5_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <sstream>
#include <thread>

namespace edenet {

namespace {
// Errors become exceptions with our messages instead of HDF5's stderr dumps.
void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string shape(const std::vector<hsize_t>& d) {
  std::ostringstream s;
  s << "[";
  for (size_t i = 0; i < d.size(); ++i) s << (i ? ", " : "") << d[i];
  s << "]";
  return s.str();
}

// Fresh memory is expensive to touch for the first time on a VM that backs guest memory
// lazily (~2 s per GB here with 4 KiB pages). For a large buffer (reserved, not yet
// written): ask for transparent huge pages (512x fewer faults) and fault it in from two
// threads. Advice only: where the kernel refuses, the first write faults as usual.
void prepareLargeBuffer(void* data, std::size_t size) {
  constexpr std::size_t kLarge = 32u << 20, kHuge = 2u << 20;
  if (size < kLarge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~std::uintptr_t(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + size) & ~std::uintptr_t(kHuge - 1);
  if (end <= begin) return;
  auto* p = reinterpret_cast<char*>(begin);
  const std::size_t n = end - begin;
#ifdef MADV_HUGEPAGE
  madvise(p, n, MADV_HUGEPAGE);
#endif
#ifdef MADV_POPULATE_WRITE
  const std::size_t half = (n / 2) & ~(kHuge - 1);
  std::thread other([p, half] { madvise(p, half, MADV_POPULATE_WRITE); });
  madvise(p + half, n - half, MADV_POPULATE_WRITE);
  other.join();
#endif
}

// Reads exactly `size` bytes at `offset`; false on an error or a short file.
bool preadAll(int fd, char* out, std::size_t size, off_t offset) {
  while (size > 0) {
    const ssize_t got = pread(fd, out, size, offset);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    out += got;
    size -= static_cast<std::size_t>(got);
    offset += got;
  }
  return true;
}

}  // namespace

H5Writer::H5Writer(const std::string& path, std::size_t userblock)
    : path_(path) {
  quiet();
  H5Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  if (!fcpl.ok() || (userblock > 0 && H5Pset_userblock(fcpl, userblock) < 0)) {
    throw H5Error("cannot reserve a user block of " + std::to_string(userblock) + " bytes for " + path);
  }
  file_ = H5Fcreate(path_.temporary().c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  if (file_ < 0) throw H5Error("cannot create " + path_.temporary() + " (is the directory writable?)");
}

H5Writer::~H5Writer() {
  if (file_ >= 0) H5Fclose(file_);  // before path_ removes the temporary
}

void H5Writer::attr(const char* name, const std::string& value) {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle a(H5Acreate2(file_, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.ok() || H5Awrite(a, type, value.c_str()) < 0) throw H5Error(std::string("cannot write attribute ") + name);
}

void H5Writer::attr(const char* name, double value) {
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle a(H5Acreate2(file_, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.ok() || H5Awrite(a, H5T_NATIVE_DOUBLE, &value) < 0) throw H5Error(std::string("cannot write attribute ") + name);
}

void H5Writer::write(const char* name, hid_t file_type, hid_t mem_type, const void* data, const std::vector<hsize_t>& dims) {
  H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  H5Handle set(H5Dcreate2(file_, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  if (!set.ok() || (count > 0 && H5Dwrite(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)) {
    throw H5Error(std::string("cannot write dataset ") + name);
  }
}

void H5Writer::dataset(const char* name, const std::vector<float>& v, const std::vector<hsize_t>& dims) {
  write(name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, v.data(), dims);
}
void H5Writer::dataset(const char* name, const float* v, const std::vector<hsize_t>& dims) {
  write(name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, v, dims);
}
void H5Writer::dataset(const char* name, const std::vector<double>& v, const std::vector<hsize_t>& dims) {
  write(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), dims);
}
void H5Writer::dataset(const char* name, const std::vector<uint16_t>& v, const std::vector<hsize_t>& dims) {
  write(name, H5T_STD_U16LE, H5T_NATIVE_UINT16, v.data(), dims);
}
void H5Writer::dataset(const char* name, const std::vector<int32_t>& v, const std::vector<hsize_t>& dims) {
  write(name, H5T_STD_I32LE, H5T_NATIVE_INT32, v.data(), dims);
}
void H5Writer::dataset(const char* name, const std::vector<uint8_t>& v, const std::vector<hsize_t>& dims) {
  write(name, H5T_STD_U8LE, H5T_NATIVE_UINT8, v.data(), dims);
}

void H5Writer::commit(const std::function<void(const std::string&)>& before_rename) {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0 || H5Fclose(file_) < 0) {
    file_ = -1;
    throw H5Error("cannot flush " + path_.temporary());
  }
  file_ = -1;
  if (before_rename) before_rename(path_.temporary());
  try {
    path_.commit();
  } catch (const std::runtime_error& e) {
    throw H5Error(e.what());
  }
}

H5Reader::H5Reader(const std::string& path, const std::string& what) : path_(path), what_(what) {
  quiet();
  if (access(path.c_str(), R_OK) != 0) fail("cannot be read (missing?)");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail("not an HDF5 file (truncated or corrupt?)");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail("cannot be opened as HDF5 (truncated or corrupt?)");
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5Reader::fail(const std::string& fault) const { throw H5Error(what_ + " " + path_ + ": " + fault); }

std::string H5Reader::text(const char* name) const {
  if (H5Aexists(file_, name) <= 0) fail(std::string("attribute '") + name + "' is missing");
  H5Handle a(H5Aopen(file_, name, H5P_DEFAULT), H5Aclose);
  H5Handle type(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(type) != H5T_STRING) fail(std::string("attribute '") + name + "' is not text");
  const size_t size = H5Tget_size(type);
  if (size > (64u << 20)) fail(std::string("attribute '") + name + "' is implausibly large");
  std::vector<char> buf(size + 1, '\0');
  H5Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem, size + 1);
  if (H5Aread(a, mem, buf.data()) < 0) fail(std::string("cannot read attribute '") + name + "'");
  return std::string(buf.data());
}

double H5Reader::number(const char* name) const {
  if (H5Aexists(file_, name) <= 0) fail(std::string("attribute '") + name + "' is missing");
  H5Handle a(H5Aopen(file_, name, H5P_DEFAULT), H5Aclose);
  H5Handle type(H5Aget_type(a), H5Tclose);
  double v = 0;
  if (H5Tget_class(type) != H5T_FLOAT || H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) {
    fail(std::string("attribute '") + name + "' is not a number");
  }
  return v;
}

bool H5Reader::hasDataset(const char* name) const { return H5Lexists(file_, name, H5P_DEFAULT) > 0; }

bool H5Reader::hasAttr(const char* name) const { return H5Aexists(file_, name) > 0; }

std::vector<hsize_t> H5Reader::dims(const char* name) const {
  if (!hasDataset(name)) fail(std::string("dataset '") + name + "' is missing");
  H5Handle set(H5Dopen2(file_, name, H5P_DEFAULT), H5Dclose);
  H5Handle space(H5Dget_space(set), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0 || rank > 8) fail(std::string("dataset '") + name + "' has an unreadable shape");
  std::vector<hsize_t> d(rank);
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  return d;
}

bool H5Reader::directRegion(const char* name, hid_t set, hid_t mem_type, std::size_t size, haddr_t* offset_out,
                            int* fd_out) const {
  // Only a dataset whose bytes lie in the file exactly as they will lie in memory.
  H5Handle dcpl(H5Dget_create_plist(set), H5Pclose);
  if (!dcpl.ok() || H5Pget_layout(dcpl) != H5D_CONTIGUOUS || H5Pget_nfilters(dcpl) != 0) return false;
  H5Handle type(H5Dget_type(set), H5Tclose);
  if (!type.ok() || H5Tequal(type, mem_type) <= 0) return false;
  // H5Dget_offset counts from the start of the file, a user block included.
  const haddr_t offset = H5Dget_offset(set);
  if (offset == HADDR_UNDEF || H5Dget_storage_size(set) != size) return false;

  // HDF5's own descriptor (the default sec2 driver), not the path opened again: the bytes
  // come from the very file whose metadata was read, even if the path is renamed over.
  H5Handle fapl(H5Fget_access_plist(file_), H5Pclose);
  if (!fapl.ok() || H5Pget_driver(fapl) != H5FD_SEC2) return false;
  int* handle = nullptr;
  if (H5Fget_vfd_handle(file_, H5P_DEFAULT, reinterpret_cast<void**>(&handle)) < 0 || handle == nullptr) return false;
  const int fd = *handle;
  struct stat st;
  if (fd < 0 || fstat(fd, &st) != 0) return false;
  if (offset > static_cast<haddr_t>(st.st_size) || size > static_cast<haddr_t>(st.st_size) - offset) {
    fail(std::string("dataset '") + name + "' extends past the end of the file (truncated?)");
  }
  *offset_out = offset;
  *fd_out = fd;
  return true;
}

bool H5Reader::readDirect(const char* name, hid_t set, hid_t mem_type, void* out, std::size_t size) const {
  haddr_t offset = 0;
  int fd = -1;
  if (!directRegion(name, set, mem_type, size, &offset, &fd)) return false;
  if (!preadAll(fd, static_cast<char*>(out), size, static_cast<off_t>(offset))) {
    fail(std::string("cannot read dataset '") + name + "' (truncated or corrupt?)");
  }
  return true;
}

template <typename T>
std::vector<T> H5Reader::read(const char* name, hid_t mem_type, const std::vector<hsize_t>& expected) const {
  const std::vector<hsize_t> d = dims(name);
  if (d != expected) fail(std::string("dataset '") + name + "' has shape " + shape(d) + ", expected " + shape(expected));
  hsize_t count = 1;
  for (hsize_t x : d) count *= x;
  H5Handle set(H5Dopen2(file_, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) fail(std::string("cannot open dataset '") + name + "'");
  std::vector<T> v;
  v.reserve(count);
  prepareLargeBuffer(v.data(), count * sizeof(T));
  v.resize(count);
  if (count == 0) return v;
  if (readDirect(name, set, mem_type, v.data(), count * sizeof(T))) return v;
  if (H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    fail(std::string("cannot read dataset '") + name + "' (truncated or corrupt?)");
  }
  return v;
}

std::size_t H5Reader::floatsOffset(const char* name, const std::vector<hsize_t>& expected) const {
  const std::vector<hsize_t> d = dims(name);
  if (d != expected) fail(std::string("dataset '") + name + "' has shape " + shape(d) + ", expected " + shape(expected));
  hsize_t count = 1;
  for (hsize_t x : d) count *= x;
  if (count == 0 || count > SIZE_MAX / sizeof(float)) return SIZE_MAX;
  H5Handle set(H5Dopen2(file_, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) fail(std::string("cannot open dataset '") + name + "'");
  haddr_t offset = 0;
  int fd = -1;
  if (!directRegion(name, set, H5T_NATIVE_FLOAT, static_cast<std::size_t>(count) * sizeof(float), &offset, &fd)) {
    return SIZE_MAX;
  }
  return static_cast<std::size_t>(offset);
}

std::vector<float> H5Reader::floats(const char* n, const std::vector<hsize_t>& e) const { return read<float>(n, H5T_NATIVE_FLOAT, e); }
std::vector<double> H5Reader::doubles(const char* n, const std::vector<hsize_t>& e) const { return read<double>(n, H5T_NATIVE_DOUBLE, e); }
std::vector<uint16_t> H5Reader::uint16s(const char* n, const std::vector<hsize_t>& e) const { return read<uint16_t>(n, H5T_NATIVE_UINT16, e); }
std::vector<int32_t> H5Reader::int32s(const char* n, const std::vector<hsize_t>& e) const { return read<int32_t>(n, H5T_NATIVE_INT32, e); }
std::vector<uint8_t> H5Reader::bytes(const char* n, const std::vector<hsize_t>& e) const { return read<uint8_t>(n, H5T_NATIVE_UINT8, e); }

}  // namespace edenet
