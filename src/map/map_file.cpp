#include "edenet_localization/map/map_file.hpp"

#include <array>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <sstream>
#include <utility>
#include <vector>

#include "edenet_localization/core/sha256.hpp"
#include "edenet_localization/map/h5_file.hpp"

namespace edenet {
namespace {

constexpr const char* kFormat = "edenet_map";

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

// The SHA-256 of each dataset's bytes, in the order the checksum takes them.
enum Part { kDescriptors, kEasting, kNorthing, kHeading, kRun, kStamp, kIndex, kParts };
using PartDigests = std::array<Sha256Digest, kParts>;

std::string checksum(const PartDigests& parts, const DescriptorMap& m) {
  std::vector<uint8_t> all;
  auto append = [&all](const Sha256Digest& d) { all.insert(all.end(), d.begin(), d.end()); };
  for (const Sha256Digest& d : parts) append(d);
  const std::string meta = metadataText(m);
  append(sha256(meta.data(), meta.size()));
  return toHex(sha256(all.data(), all.size()));
}

std::string checksum(const DescriptorMap& m) {
  return checksum({sha256(m.descriptorData(), m.descriptorCount() * sizeof(float)), digestOf(m.easting), digestOf(m.northing), digestOf(m.heading),
                   digestOf(m.run), digestOf(m.stamp), digestOf(m.index_blob)},
                  m);
}

// Hashes a dataset's bytes as H5Reader reads them (one pass over the data, in cache).
class Hashing {
 public:
  explicit Hashing(Sha256Digest* out) : out_(out) {}
  H5Reader::ByteSink sink() {
    return [this](const void* p, std::size_t n) { sha_.update(p, n); };
  }
  template <typename T>
  T done(T&& value) {
    *out_ = sha_.finish();
    return std::forward<T>(value);
  }

 private:
  Sha256 sha_;
  Sha256Digest* out_;
};

void checkShape(const DescriptorMap& m) {
  const size_t n = m.size();
  if (m.dim < 1 || m.descriptorCount() != n * static_cast<size_t>(m.dim) || m.northing.size() != n ||
      m.heading.size() != n || m.run.size() != n || m.stamp.size() != n) {
    throw MapFileError("map arrays disagree in length (descriptors, poses, runs, stamps)");
  }
  for (uint16_t r : m.run) {
    if (r >= m.meta.runs.size()) throw MapFileError("map entry names run " + std::to_string(r) + ", not in meta.runs");
  }
}

}  // namespace

void writeMapFile(const std::string& path, const DescriptorMap& m) {
  try {
    checkShape(m);
    H5Writer w(path);
    const hsize_t n = m.size();
    w.dataset("descriptors", m.descriptorData(), {n, static_cast<hsize_t>(m.dim)});
    w.dataset("easting", m.easting, {n});
    w.dataset("northing", m.northing, {n});
    w.dataset("heading", m.heading, {n});
    w.dataset("run", m.run, {n});
    w.dataset("stamp", m.stamp, {n});
    if (!m.index_blob.empty()) {
      w.dataset("index", m.index_blob, {m.index_blob.size()});
      w.attr("index_sha256", toHex(digestOf(m.index_blob)));
    }
    const MapMetadata& meta = m.meta;
    w.attr("format", kFormat);
    w.attr("version", kMapFormatVersion);
    w.attr("utm_zone", meta.utm_zone);
    w.attr("northern", meta.northern ? 1.0 : 0.0);
    w.attr("weights_fingerprint", meta.weights_fingerprint);
    w.attr("preprocessing", meta.preprocessing);
    w.attr("window_length", meta.window_length);
    w.attr("window_spacing_m", meta.window_spacing_m);
    w.attr("runs", joinLines(meta.runs));
    w.attr("sources", joinLines(meta.sources));
    w.attr("build_time", meta.build_time);
    w.attr("builder", meta.builder);
    w.attr("index_type", meta.index.type);
    w.attr("index_trees", meta.index.trees);
    w.attr("index_branching", meta.index.branching);
    w.attr("index_iterations", meta.index.iterations);
    w.attr("index_checks", meta.index.checks);
    w.attr("index_seed", meta.index.seed);
    w.attr("checksum", checksum(m));
    w.commit();
  } catch (const std::runtime_error& e) {
    throw MapFileError("writing map " + path + ": " + e.what());
  }
}

namespace {

DescriptorMap readAndVerify(const std::string& path, const MapExpectations& expect) {
  const H5Reader r(path, "map file");
  if (r.text("format") != kFormat) r.fail("format is '" + r.text("format") + "', not '" + kFormat + "'");
  const int version = static_cast<int>(r.number("version"));
  if (version != kMapFormatVersion) {
    r.fail("format version " + std::to_string(version) + "; this build reads version " +
           std::to_string(kMapFormatVersion) + " (rebuild the map with build_map)");
  }
  DescriptorMap m;
  const std::vector<hsize_t> shape = r.dims("descriptors");
  if (shape.size() != 2) r.fail("dataset 'descriptors' is not a matrix");
  const hsize_t n = shape[0];
  m.dim = static_cast<int>(shape[1]);
  MapMetadata& meta = m.meta;
  meta.index.type = r.text("index_type");
  meta.index.trees = static_cast<int>(r.number("index_trees"));
  meta.index.branching = static_cast<int>(r.number("index_branching"));
  meta.index.iterations = static_cast<int>(r.number("index_iterations"));
  meta.index.checks = static_cast<int>(r.number("index_checks"));
  meta.index.seed = static_cast<unsigned>(r.number("index_seed"));
  // Each dataset is hashed while it is read: the bytes are touched once, in cache.
  PartDigests parts;
  // The stored index first: it can then be loaded on a second thread over the mapped
  // descriptors while they are hashed (FLANN does not read descriptor values to load).
  // FLANN's loader trusts every byte (a changed byte is a wild read), so the index is
  // checked against its own SHA-256 before it is parsed, and it is only kept if the
  // checksum over everything, the index included, holds too.
  if (r.hasDataset("index")) {
    Hashing h(&parts[kIndex]);
    m.index_blob = h.done(r.bytes("index", r.dims("index"), h.sink()));
    if (toHex(parts[kIndex]) != r.text("index_sha256")) {
      r.fail("dataset 'index' does not match its SHA-256 (index_sha256): the file is corrupt or was edited");
    }
  } else {
    parts[kIndex] = digestOf(m.index_blob);
  }
  std::thread index_loader;
  std::shared_ptr<const DescriptorIndex> loaded;
  std::exception_ptr load_error;
  auto join = [&index_loader] {
    if (index_loader.joinable()) index_loader.join();
  };
  struct Joiner {
    std::function<void()> f;
    ~Joiner() { f(); }
  } joiner{join};  // never leave with the loader running (it reads the mapping)
  const bool load = expect.load_index && meta.index.type != "linear" && !m.index_blob.empty() && n > 0 &&
                    m.dim > 0 && meta.index.validate().empty();
  {
    // Mapped from the file where it is stored in the memory layout (what writeMapFile
    // writes): no copy, no fresh memory to fault in; copied otherwise.
    Hashing h(&parts[kDescriptors]);
    H5Reader::Mapped mapped = r.mapFloats("descriptors", shape, h.sink(), [&](const void* data, size_t) {
      if (!load) return;
      index_loader = std::thread([&, data] {
        try {
          loaded = std::make_shared<const DescriptorIndex>(static_cast<const float*>(data), static_cast<size_t>(n),
                                                           m.dim, meta.index, m.index_blob);
        } catch (...) {
          load_error = std::current_exception();
        }
      });
    });
    if (mapped.owner) {
      h.done(0);
      m.setDescriptorView(std::move(mapped.owner), static_cast<const float*>(mapped.data),
                          mapped.size / sizeof(float));
    } else {
      m.descriptors = h.done(r.floats("descriptors", shape, h.sink()));
    }
  }
  {
    Hashing h(&parts[kEasting]);
    m.easting = h.done(r.doubles("easting", {n}, h.sink()));
  }
  {
    Hashing h(&parts[kNorthing]);
    m.northing = h.done(r.doubles("northing", {n}, h.sink()));
  }
  {
    Hashing h(&parts[kHeading]);
    m.heading = h.done(r.floats("heading", {n}, h.sink()));
  }
  {
    Hashing h(&parts[kRun]);
    m.run = h.done(r.uint16s("run", {n}, h.sink()));
  }
  {
    Hashing h(&parts[kStamp]);
    m.stamp = h.done(r.doubles("stamp", {n}, h.sink()));
  }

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

  m.checksum = r.text("checksum");
  if (checksum(parts, m) != m.checksum) r.fail("checksum mismatch: the file is corrupt or was edited");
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
  join();
  if (load_error) {
    try {
      std::rethrow_exception(load_error);
    } catch (const std::exception& e) {
      r.fail(std::string("the stored index cannot be loaded: ") + e.what());
    }
  }
  m.index = std::move(loaded);
  return m;
}

}  // namespace

DescriptorMap readMapFile(const std::string& path, const MapExpectations& expect) {
  try {
    return readAndVerify(path, expect);
  } catch (const H5Error& e) {
    throw MapFileError(e.what());
  }
}

}  // namespace edenet
