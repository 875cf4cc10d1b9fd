#include "edenet_localization/map/map_file.hpp"

#include <array>
#include <exception>
#include <memory>
#include <string>
#include <sstream>
#include <utility>
#include <vector>

#include "edenet_localization/util/sha256.hpp"
#include "edenet_localization/map/file_seal.hpp"
#include "edenet_localization/map/h5_file.hpp"

namespace edenet {
namespace {

constexpr const char* kFormat = "edenet_map";
constexpr char kSealMagic[17] = "EDENET-MAP-SEAL\n";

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
    << "\ndescriptor=" << m.meta.descriptor
    << "\nwindow_length=" << m.meta.window_length << "\nwindow_spacing_m=" << m.meta.window_spacing_m
    << "\nruns=" << joinLines(m.meta.runs) << "\nsources=" << joinLines(m.meta.sources)
    << "\nbuild_time=" << m.meta.build_time << "\nbuilder=" << m.meta.builder
    << "\nentry_frame=" << m.meta.entry_frame
    << "\nindex_type=" << m.meta.index.type << "\nindex_trees=" << m.meta.index.trees
    << "\nindex_branching=" << m.meta.index.branching << "\nindex_iterations=" << m.meta.index.iterations
    << "\nindex_checks=" << m.meta.index.checks << "\nindex_seed=" << m.meta.index.seed;
  return s.str();
}

template <typename T>
Sha256Digest digestOf(const std::vector<T>& v) {
  return sha256(v.data(), v.size() * sizeof(T));
}

// The content checksum: the SHA-256 over each dataset's SHA-256 (in this order) and the
// metadata text's. It names the map in diagnostics and outputs.
std::string checksum(const DescriptorMap& m) {
  const std::array<Sha256Digest, 8> parts = {
      sha256(m.descriptorData(), m.descriptorCount() * sizeof(float)), digestOf(m.easting), digestOf(m.northing),
      digestOf(m.heading), digestOf(m.run), digestOf(m.stamp), digestOf(m.index_blob),
      [&m] {
        const std::string meta = metadataText(m);
        return sha256(meta.data(), meta.size());
      }()};
  return toHex(sha256(parts.data(), parts.size() * sizeof(Sha256Digest)));
}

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
    H5Writer w(path, kSealBlockSize);
    const hsize_t n = m.size();
    w.dataset("descriptors", m.descriptorData(), {n, static_cast<hsize_t>(m.dim)});
    w.dataset("easting", m.easting, {n});
    w.dataset("northing", m.northing, {n});
    w.dataset("heading", m.heading, {n});
    w.dataset("run", m.run, {n});
    w.dataset("stamp", m.stamp, {n});
    if (!m.index_blob.empty()) w.dataset("index", m.index_blob, {m.index_blob.size()});
    const MapMetadata& meta = m.meta;
    w.attr("format", kFormat);
    w.attr("version", kMapFormatVersion);
    w.attr("utm_zone", meta.utm_zone);
    w.attr("northern", meta.northern ? 1.0 : 0.0);
    w.attr("weights_fingerprint", meta.weights_fingerprint);
    w.attr("preprocessing", meta.preprocessing);
    w.attr("descriptor", meta.descriptor);
    w.attr("window_length", meta.window_length);
    w.attr("window_spacing_m", meta.window_spacing_m);
    w.attr("runs", joinLines(meta.runs));
    w.attr("sources", joinLines(meta.sources));
    w.attr("build_time", meta.build_time);
    w.attr("builder", meta.builder);
    w.attr("entry_frame", meta.entry_frame);
    w.attr("index_type", meta.index.type);
    w.attr("index_trees", meta.index.trees);
    w.attr("index_branching", meta.index.branching);
    w.attr("index_iterations", meta.index.iterations);
    w.attr("index_checks", meta.index.checks);
    w.attr("index_seed", meta.index.seed);
    w.attr("checksum", checksum(m));
    w.commit([](const std::string& tmp) { sealFile(tmp, kSealMagic); });
  } catch (const std::runtime_error& e) {
    throw MapFileError("writing map " + path + ": " + e.what());
  }
}

namespace {

DescriptorMap readAndVerify(const std::string& path, const MapExpectations& expect) {
  // Every byte is checked against the seal before libhdf5, FLANN or this code parses any.
  SealedFile sealed;
  try {
    sealed = openSealed(path, kSealMagic);
  } catch (const SealError& e) {
    throw MapFileError("map file " + path + ": " + e.what());
  }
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
  if (r.hasDataset("index")) m.index_blob = r.bytes("index", r.dims("index"));
  // Stored in the memory layout (what writeMapFile writes), the descriptors are a view of
  // the sealed mapping itself: no copy, and the pages the seal check read are the ones used.
  const std::size_t offset = r.floatsOffset("descriptors", shape);
  const std::size_t count = static_cast<std::size_t>(n) * static_cast<std::size_t>(m.dim);
  if (offset != SIZE_MAX && offset <= sealed.size && count * sizeof(float) <= sealed.size - offset) {
    m.setDescriptorView(sealed.mapping, reinterpret_cast<const float*>(sealed.data + offset), count);
  } else {
    m.descriptors = r.floats("descriptors", shape);
  }
  m.easting = r.doubles("easting", {n});
  m.northing = r.doubles("northing", {n});
  m.heading = r.floats("heading", {n});
  m.run = r.uint16s("run", {n});
  m.stamp = r.doubles("stamp", {n});

  meta.utm_zone = static_cast<int>(r.number("utm_zone"));
  meta.northern = r.number("northern") != 0.0;
  meta.weights_fingerprint = r.text("weights_fingerprint");
  meta.preprocessing = r.text("preprocessing");
  if (r.hasAttr("descriptor")) meta.descriptor = r.text("descriptor");
  meta.window_length = static_cast<int>(r.number("window_length"));
  meta.window_spacing_m = r.number("window_spacing_m");
  meta.runs = splitLines(r.text("runs"));
  meta.sources = splitLines(r.text("sources"));
  meta.build_time = r.text("build_time");
  meta.builder = r.text("builder");
  meta.entry_frame = r.text("entry_frame");

  // The content checksum names the map (diagnostics, outputs). It is not hashed again:
  // the seal has vouched for every byte, the checksum's included.
  m.checksum = r.text("checksum");
  try {
    checkShape(m);
  } catch (const MapFileError& e) {
    r.fail(e.what());
  }
  if (meta.utm_zone < 1 || meta.utm_zone > 60) r.fail("utm_zone " + std::to_string(meta.utm_zone) + " is not in 1..60");
  if (expect.settings_check) {
    const std::string why = expect.settings_check(meta, m.dim);
    if (!why.empty()) r.fail(why);
  }
  const bool load = expect.load_index && meta.index.type != "linear" && !m.index_blob.empty() && n > 0 &&
                    meta.index.validate().empty();
  if (load) {
    try {
      m.index = std::make_shared<const DescriptorIndex>(m.descriptorData(), static_cast<size_t>(n), m.dim, meta.index,
                                                        m.index_blob);
    } catch (const std::exception& e) {
      r.fail(std::string("the stored index cannot be loaded: ") + e.what());
    }
  }
  return m;
}

}  // namespace

void sealMapFile(const std::string& path) {
  try {
    sealFile(path, kSealMagic);
  } catch (const std::runtime_error& e) {
    throw MapFileError(e.what());
  }
}

DescriptorMap readMapFile(const std::string& path, const MapExpectations& expect) {
  try {
    return readAndVerify(path, expect);
  } catch (const H5Error& e) {
    throw MapFileError(e.what());
  }
}

}  // namespace edenet
