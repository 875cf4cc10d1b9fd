#include "edenet_localization/map/map_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <vector>

#include "edenet_localization/core/sha256.hpp"

namespace edenet {
namespace {

constexpr const char* kFormat = "edenet_map";

// Closes an HDF5 handle on scope exit.
class H5 {
 public:
  H5(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~H5() { if (id_ >= 0) close_(id_); }
  H5(const H5&) = delete;
  H5& operator=(const H5&) = delete;
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Every metadata field as one canonical text: hashed into the checksum.
std::string metadataText(const DescriptorMap& m) {
  std::ostringstream s;
  s.precision(17);
  s << "format=" << kFormat << "\nversion=" << kMapFormatVersion << "\ndim=" << m.dim
    << "\nentries=" << m.size() << "\nutm_zone=" << m.meta.utm_zone << "\nnorthern=" << m.meta.northern
    << "\nweights_fingerprint=" << m.meta.weights_fingerprint << "\npreprocessing=" << m.meta.preprocessing
    << "\nwindow_length=" << m.meta.window_length << "\nwindow_spacing_m=" << m.meta.window_spacing_m
    << "\nruns=" << joinLines(m.meta.runs) << "\nsources=" << joinLines(m.meta.sources)
    << "\nbuild_time=" << m.meta.build_time << "\nbuilder=" << m.meta.builder
    << "\nindex_type=" << m.meta.index.type << "\nindex_trees=" << m.meta.index.trees
    << "\nindex_branching=" << m.meta.index.branching << "\nindex_iterations=" << m.meta.index.iterations
    << "\nindex_checks=" << m.meta.index.checks << "\nindex_seed=" << m.meta.index.seed;
  return s.str();
}

template <typename T>
Sha256Digest digestOf(const std::vector<T>& v) {
  return sha256(v.data(), v.size() * sizeof(T));
}

std::string checksum(const DescriptorMap& m) {
  std::vector<uint8_t> all;
  auto append = [&all](const Sha256Digest& d) { all.insert(all.end(), d.begin(), d.end()); };
  append(digestOf(m.descriptors));
  append(digestOf(m.easting));
  append(digestOf(m.northing));
  append(digestOf(m.heading));
  append(digestOf(m.run));
  append(digestOf(m.stamp));
  append(digestOf(m.index_blob));
  const std::string meta = metadataText(m);
  append(sha256(meta.data(), meta.size()));
  return toHex(sha256(all.data(), all.size()));
}

// ---- writing ---------------------------------------------------------------------------

void writeAttr(hid_t file, const char* name, const std::string& value) {
  H5 type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5 space(H5Screate(H5S_SCALAR), H5Sclose);
  H5 attr(H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr, type, value.empty() ? "" : value.c_str()) < 0) {
    throw MapFileError(std::string("cannot write attribute ") + name);
  }
}

void writeAttr(hid_t file, const char* name, double value) {
  H5 space(H5Screate(H5S_SCALAR), H5Sclose);
  H5 attr(H5Acreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) < 0) {
    throw MapFileError(std::string("cannot write attribute ") + name);
  }
}

template <typename T>
void writeDataset(hid_t file, const char* name, hid_t file_type, hid_t mem_type, const std::vector<T>& v,
                  hsize_t rows, hsize_t cols = 0) {
  const hsize_t dims[2] = {rows, cols};
  H5 space(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose);
  H5 set(H5Dcreate2(file, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!set.ok() || (!v.empty() && H5Dwrite(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)) {
    throw MapFileError(std::string("cannot write dataset ") + name);
  }
}

void writeContents(hid_t file, const DescriptorMap& m) {
  const hsize_t n = m.size();
  writeDataset(file, "descriptors", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, m.descriptors, n, m.dim);
  writeDataset(file, "easting", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, m.easting, n);
  writeDataset(file, "northing", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, m.northing, n);
  writeDataset(file, "heading", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, m.heading, n);
  writeDataset(file, "run", H5T_STD_U16LE, H5T_NATIVE_UINT16, m.run, n);
  writeDataset(file, "stamp", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, m.stamp, n);
  if (!m.index_blob.empty()) {
    writeDataset(file, "index", H5T_STD_U8LE, H5T_NATIVE_UINT8, m.index_blob, m.index_blob.size());
  }
  const MapMetadata& meta = m.meta;
  writeAttr(file, "format", kFormat);
  writeAttr(file, "version", kMapFormatVersion);
  writeAttr(file, "utm_zone", meta.utm_zone);
  writeAttr(file, "northern", meta.northern ? 1.0 : 0.0);
  writeAttr(file, "weights_fingerprint", meta.weights_fingerprint);
  writeAttr(file, "preprocessing", meta.preprocessing);
  writeAttr(file, "window_length", meta.window_length);
  writeAttr(file, "window_spacing_m", meta.window_spacing_m);
  writeAttr(file, "runs", joinLines(meta.runs));
  writeAttr(file, "sources", joinLines(meta.sources));
  writeAttr(file, "build_time", meta.build_time);
  writeAttr(file, "builder", meta.builder);
  writeAttr(file, "index_type", meta.index.type);
  writeAttr(file, "index_trees", meta.index.trees);
  writeAttr(file, "index_branching", meta.index.branching);
  writeAttr(file, "index_iterations", meta.index.iterations);
  writeAttr(file, "index_checks", meta.index.checks);
  writeAttr(file, "index_seed", meta.index.seed);
  writeAttr(file, "checksum", checksum(m));
}

void checkShape(const DescriptorMap& m) {
  const size_t n = m.size();
  if (m.dim < 1 || m.descriptors.size() != n * static_cast<size_t>(m.dim) || m.northing.size() != n ||
      m.heading.size() != n || m.run.size() != n || m.stamp.size() != n) {
    throw MapFileError("map arrays disagree in length (descriptors, poses, runs, stamps)");
  }
  for (uint16_t r : m.run) {
    if (r >= m.meta.runs.size()) throw MapFileError("map entry names run " + std::to_string(r) + ", not in meta.runs");
  }
}

// ---- reading ---------------------------------------------------------------------------

class Reader {
 public:
  Reader(const std::string& path, hid_t file) : path_(path), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const { throw MapFileError("map file " + path_ + ": " + what); }

  std::string text(const char* name) const {
    if (H5Aexists(file_, name) <= 0) fail(std::string("attribute '") + name + "' is missing");
    H5 attr(H5Aopen(file_, name, H5P_DEFAULT), H5Aclose);
    H5 type(H5Aget_type(attr), H5Tclose);
    if (H5Tget_class(type) != H5T_STRING) fail(std::string("attribute '") + name + "' is not text");
    const size_t size = H5Tget_size(type);
    if (size > (64u << 20)) fail(std::string("attribute '") + name + "' is implausibly large");
    std::vector<char> buf(size + 1, '\0');
    H5 mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, size + 1);
    if (H5Aread(attr, mem, buf.data()) < 0) fail(std::string("cannot read attribute '") + name + "'");
    return std::string(buf.data());
  }

  double number(const char* name) const {
    if (H5Aexists(file_, name) <= 0) fail(std::string("attribute '") + name + "' is missing");
    H5 attr(H5Aopen(file_, name, H5P_DEFAULT), H5Aclose);
    H5 type(H5Aget_type(attr), H5Tclose);
    double v = 0;
    if (H5Tget_class(type) != H5T_FLOAT || H5Aread(attr, H5T_NATIVE_DOUBLE, &v) < 0) {
      fail(std::string("attribute '") + name + "' is not a number");
    }
    return v;
  }

  template <typename T>
  std::vector<T> dataset(const char* name, hid_t mem_type, size_t rows, size_t cols, bool optional = false) const {
    if (H5Lexists(file_, name, H5P_DEFAULT) <= 0) {
      if (optional) return {};
      fail(std::string("dataset '") + name + "' is missing");
    }
    H5 set(H5Dopen2(file_, name, H5P_DEFAULT), H5Dclose);
    H5 space(H5Dget_space(set), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    hsize_t dims[2] = {0, 0};
    if (rank != (cols ? 2 : 1) || H5Sget_simple_extent_dims(space, dims, nullptr) < 0) {
      fail(std::string("dataset '") + name + "' has the wrong rank");
    }
    if ((rows != SIZE_MAX && dims[0] != rows) || (cols && dims[1] != cols)) {
      std::ostringstream s;
      s << "dataset '" << name << "' has shape [" << dims[0] << (cols ? ", " + std::to_string(dims[1]) : "")
        << "], expected [" << rows << (cols ? ", " + std::to_string(cols) : "") << "]";
      fail(s.str());
    }
    std::vector<T> v(dims[0] * (cols ? cols : 1));
    if (!v.empty() && H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
      fail(std::string("cannot read dataset '") + name + "' (truncated or corrupt?)");
    }
    return v;
  }

  size_t rows(const char* name) const {
    if (H5Lexists(file_, name, H5P_DEFAULT) <= 0) fail(std::string("dataset '") + name + "' is missing");
    H5 set(H5Dopen2(file_, name, H5P_DEFAULT), H5Dclose);
    H5 space(H5Dget_space(set), H5Sclose);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space) != 2 || H5Sget_simple_extent_dims(space, dims, nullptr) < 0) {
      fail(std::string("dataset '") + name + "' is not a matrix");
    }
    return dims[0];
  }

  int cols(const char* name) const {
    H5 set(H5Dopen2(file_, name, H5P_DEFAULT), H5Dclose);
    H5 space(H5Dget_space(set), H5Sclose);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    return static_cast<int>(dims[1]);
  }

 private:
  std::string path_;
  hid_t file_;
};

}  // namespace

void writeMapFile(const std::string& path, const DescriptorMap& map) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr dumps
  checkShape(map);
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  try {
    {
      H5 file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
      if (!file.ok()) throw MapFileError("cannot create " + tmp);
      writeContents(file, map);
      if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw MapFileError("cannot flush " + tmp);
    }
    // The rename is atomic only once the bytes are on disk.
    const int fd = open(tmp.c_str(), O_RDONLY);
    if (fd < 0 || fsync(fd) != 0) {
      if (fd >= 0) close(fd);
      throw MapFileError("cannot sync " + tmp);
    }
    close(fd);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw MapFileError("cannot rename " + tmp + " to " + path);
  } catch (const MapFileError& e) {
    std::remove(tmp.c_str());
    throw MapFileError("writing map " + path + ": " + e.what());
  }
}

DescriptorMap readMapFile(const std::string& path, const MapExpectations& expect) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (access(path.c_str(), R_OK) != 0) throw MapFileError("map file " + path + ": cannot be read (missing?)");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw MapFileError("map file " + path + ": not an HDF5 file (truncated or corrupt?)");
  H5 file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw MapFileError("map file " + path + ": cannot be opened as HDF5 (truncated or corrupt?)");
  const Reader r(path, file);

  if (r.text("format") != kFormat) r.fail("format is '" + r.text("format") + "', not '" + kFormat + "'");
  const int version = static_cast<int>(r.number("version"));
  if (version != kMapFormatVersion) {
    r.fail("format version " + std::to_string(version) + "; this build reads version " +
           std::to_string(kMapFormatVersion) + " (rebuild the map with build_map)");
  }
  DescriptorMap m;
  const size_t n = r.rows("descriptors");
  m.dim = r.cols("descriptors");
  m.descriptors = r.dataset<float>("descriptors", H5T_NATIVE_FLOAT, n, m.dim);
  m.easting = r.dataset<double>("easting", H5T_NATIVE_DOUBLE, n, 0);
  m.northing = r.dataset<double>("northing", H5T_NATIVE_DOUBLE, n, 0);
  m.heading = r.dataset<float>("heading", H5T_NATIVE_FLOAT, n, 0);
  m.run = r.dataset<uint16_t>("run", H5T_NATIVE_UINT16, n, 0);
  m.stamp = r.dataset<double>("stamp", H5T_NATIVE_DOUBLE, n, 0);
  m.index_blob = r.dataset<uint8_t>("index", H5T_NATIVE_UINT8, SIZE_MAX, 0, /*optional=*/true);

  MapMetadata& meta = m.meta;
  meta.utm_zone = static_cast<int>(r.number("utm_zone"));
  meta.northern = r.number("northern") != 0.0;
  meta.weights_fingerprint = r.text("weights_fingerprint");
  meta.preprocessing = r.text("preprocessing");
  meta.window_length = static_cast<int>(r.number("window_length"));
  meta.window_spacing_m = r.number("window_spacing_m");
  meta.runs = splitLines(r.text("runs"));
  meta.sources = splitLines(r.text("sources"));
  meta.build_time = r.text("build_time");
  meta.builder = r.text("builder");
  meta.index.type = r.text("index_type");
  meta.index.trees = static_cast<int>(r.number("index_trees"));
  meta.index.branching = static_cast<int>(r.number("index_branching"));
  meta.index.iterations = static_cast<int>(r.number("index_iterations"));
  meta.index.checks = static_cast<int>(r.number("index_checks"));
  meta.index.seed = static_cast<unsigned>(r.number("index_seed"));

  if (checksum(m) != r.text("checksum")) r.fail("checksum mismatch: the file is corrupt or was edited");
  try {
    checkShape(m);
  } catch (const MapFileError& e) {
    r.fail(e.what());
  }
  if (meta.utm_zone < 1 || meta.utm_zone > 60) r.fail("utm_zone " + std::to_string(meta.utm_zone) + " is not in 1..60");
  if (!expect.weights_fingerprint.empty() && expect.weights_fingerprint != meta.weights_fingerprint) {
    r.fail("built with weights " + meta.weights_fingerprint + ", but the engine runs weights " +
           expect.weights_fingerprint + " (rebuild the map with these weights)");
  }
  if (!expect.preprocessing.empty() && expect.preprocessing != meta.preprocessing) {
    r.fail("built with preprocessing '" + meta.preprocessing + "', but the engine uses '" + expect.preprocessing + "'");
  }
  if (expect.dim && expect.dim != m.dim) {
    r.fail("descriptors have dimension " + std::to_string(m.dim) + ", the engine produces " + std::to_string(expect.dim));
  }
  return m;
}

}  // namespace edenet
