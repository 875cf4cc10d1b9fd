#include "edenet_localization/model/weights_file.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace edenet {
namespace {

constexpr std::size_t kFixedHead = 16, kDigest = 32;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw WeightsFileError(path + ": " + what);
}

std::uint32_t readU32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}

using Json = nlohmann::json;

constexpr int kMaxJsonDepth = 64;  // the header nests 3 deep; anything deeper is damage

// The header as JSON (nlohmann-json), strictly: a duplicate key would let two readers of
// one file see different values (nlohmann keeps the last), so it is refused, as is
// nesting beyond kMaxJsonDepth. Any fault names the file.
Json parseHeader(const std::string& path, const std::string& text) {
  std::vector<std::set<std::string>> keys;  // of each object being parsed
  const Json::parser_callback_t check = [&keys](int depth, Json::parse_event_t event, Json& parsed) {
    if (depth > kMaxJsonDepth) throw std::runtime_error("nesting deeper than " + std::to_string(kMaxJsonDepth));
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    if (event == Json::parse_event_t::object_end) keys.pop_back();
    if (event == Json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
      throw std::runtime_error("duplicate key '" + parsed.get<std::string>() + "'");
    return true;
  };
  try {
    return Json::parse(text, check);
  } catch (const std::exception& e) {
    fail(path, std::string("corrupted header: ") + e.what());
  }
}

// Typed accessors: a missing key or a wrong type names the key.
const Json& member(const std::string& path, const Json& obj, const std::string& where, const std::string& key) {
  const auto it = obj.find(key);  // end() when obj is no object
  if (it == obj.end()) fail(path, "header: " + where + " lacks key '" + key + "'");
  return *it;
}
int intOf(const std::string& path, const Json& v, const std::string& key) {
  if (!v.is_number() || v.get<double>() != std::floor(v.get<double>()) || std::fabs(v.get<double>()) > 1e9)
    fail(path, "header: '" + key + "' must be an integer");
  return static_cast<int>(v.get<double>());
}
double numOf(const std::string& path, const Json& v, const std::string& key) {
  if (!v.is_number()) fail(path, "header: '" + key + "' must be a number");
  return v.get<double>();
}
bool boolOf(const std::string& path, const Json& v, const std::string& key) {
  if (!v.is_boolean()) fail(path, "header: '" + key + "' must be true or false");
  return v.get<bool>();
}
std::string strOf(const std::string& path, const Json& v, const std::string& key) {
  if (!v.is_string()) fail(path, "header: '" + key + "' must be a string");
  return v.get<std::string>();
}

void rejectUnknown(const std::string& path, const Json& obj, const std::string& where,
                   const std::set<std::string>& known) {
  for (const auto& kv : obj.items())
    if (!known.count(kv.key())) fail(path, "header: unknown key '" + kv.key() + "' in " + where);
}

EdenetArch parseArch(const std::string& path, const Json& a) {
  if (!a.is_object()) fail(path, "header: 'arch' must be an object");
  static const std::set<std::string> kKeys = {
      "channels", "depth_bins", "length", "pool_depth", "pool_time", "compressed_channels",
      "kernel_sizes", "directions", "filter", "daa", "daa_reduction", "daa_squeeze",
      "si_channels", "si_kernel1", "si_kernel2", "si_pool_depth", "si_pool_time",
      "descriptor_dim"};
  rejectUnknown(path, a, "arch", kKeys);
  auto i = [&](const char* k) { return intOf(path, member(path, a, "arch", k), k); };
  EdenetArch r;
  r.channels = i("channels"); r.depth_bins = i("depth_bins"); r.length = i("length");
  r.pool_depth = i("pool_depth"); r.pool_time = i("pool_time");
  r.compressed_channels = i("compressed_channels"); r.directions = i("directions");
  r.daa_reduction = i("daa_reduction"); r.si_channels = i("si_channels");
  r.si_kernel1 = i("si_kernel1"); r.si_kernel2 = i("si_kernel2");
  r.si_pool_depth = i("si_pool_depth"); r.si_pool_time = i("si_pool_time");
  r.descriptor_dim = i("descriptor_dim");
  r.filter = strOf(path, member(path, a, "arch", "filter"), "filter");
  r.daa_squeeze = strOf(path, member(path, a, "arch", "daa_squeeze"), "daa_squeeze");
  r.daa = boolOf(path, member(path, a, "arch", "daa"), "daa");
  const Json& ks = member(path, a, "arch", "kernel_sizes");
  if (!ks.is_array()) fail(path, "header: 'kernel_sizes' must be an array");
  for (const Json& k : ks) r.kernel_sizes.push_back(intOf(path, k, "kernel_sizes"));
  const std::string bad = r.validate();
  if (!bad.empty()) fail(path, "header: inconsistent architecture: " + bad);
  return r;
}

PreprocessConfig parsePreprocess(const std::string& path, const Json& p) {
  if (!p.is_object()) fail(path, "header: 'preprocess' must be an object");
  static const std::set<std::string> kKeys = {
      "remove_dc", "dewow_window_ns", "time_zero_mode", "time_zero_ns", "first_break_threshold",
      "first_break_offset_ns", "crop_start_ns", "crop_end_ns", "depth_bins",
      "gain_linear_per_ns", "gain_exp_db_per_ns", "gain_max", "agc_window_ns", "agc_max_gain", "background_window",
      "normalization"};
  rejectUnknown(path, p, "preprocess", kKeys);
  auto num = [&](const char* k) { return numOf(path, member(path, p, "preprocess", k), k); };
  PreprocessConfig c;
  c.remove_dc = boolOf(path, member(path, p, "preprocess", "remove_dc"), "remove_dc");
  c.dewow_window_ns = num("dewow_window_ns");
  c.time_zero_ns = num("time_zero_ns");
  c.first_break_threshold = num("first_break_threshold");
  c.first_break_offset_ns = num("first_break_offset_ns");
  c.crop_start_ns = num("crop_start_ns");
  c.crop_end_ns = num("crop_end_ns");
  c.depth_bins = intOf(path, member(path, p, "preprocess", "depth_bins"), "depth_bins");
  c.gain_linear_per_ns = num("gain_linear_per_ns");
  c.gain_exp_db_per_ns = num("gain_exp_db_per_ns");
  c.gain_max = num("gain_max");
  // Files written before background removal and the AGC existed lack their keys: they were
  // trained without the steps, which is what PreprocessConfig's defaults (off) say.
  const auto agc = p.find("agc_window_ns");
  if (agc != p.end()) c.agc_window_ns = numOf(path, *agc, "agc_window_ns");
  const auto agc_cap = p.find("agc_max_gain");
  if (agc_cap != p.end()) c.agc_max_gain = numOf(path, *agc_cap, "agc_max_gain");
  const auto bg = p.find("background_window");
  if (bg != p.end()) c.background_window = intOf(path, *bg, "background_window");
  const std::string tz = strOf(path, member(path, p, "preprocess", "time_zero_mode"), "time_zero_mode");
  if (!parseTimeZeroMode(tz, &c.time_zero_mode)) fail(path, "header: time_zero_mode '" + tz + "' unknown");
  const std::string nm = strOf(path, member(path, p, "preprocess", "normalization"), "normalization");
  if (!parseNormalization(nm, &c.normalization)) fail(path, "header: normalization '" + nm + "' unknown");
  const std::string bad = c.validate();
  if (!bad.empty()) fail(path, "header: preprocess: " + bad);
  return c;
}

}  // namespace

int EdenetArch::embeddingDim() const {
  int total = 0;
  for (std::size_t b = 0; b < kernel_sizes.size(); ++b)
    total += si_channels * siDepth() * siWidth(static_cast<int>(b));
  return total;
}

std::string EdenetArch::validate() const {
  auto pos = [](int v) { return v >= 1; };
  if (!pos(channels) || !pos(depth_bins) || !pos(length) || !pos(pool_depth) || !pos(pool_time) ||
      !pos(compressed_channels) || !pos(directions) || !pos(daa_reduction) || !pos(si_channels) ||
      !pos(si_pool_depth) || !pos(si_pool_time) || !pos(descriptor_dim))
    return "every size must be >= 1";
  // Bounds that keep every derived size far inside int and the file's size checks exact.
  for (int v : {channels, depth_bins, length, compressed_channels, directions, si_channels, descriptor_dim})
    if (v > 65536) return "a size of " + std::to_string(v) + " is implausibly large (> 65536)";
  if (kernel_sizes.size() > 64) return "more than 64 banks";
  if (length % pool_time != 0) return "length must be a multiple of pool_time";
  if (depth_bins % pool_depth != 0) return "depth_bins must be a multiple of pool_depth";
  if (kernel_sizes.empty()) return "kernel_sizes is empty";
  for (std::size_t b = 0; b < kernel_sizes.size(); ++b) {
    const int k = kernel_sizes[b];
    if (k < 1 || k % 2 == 0 || k > pooledLength())
      return "kernel size " + std::to_string(k) + " must be odd and <= the pooled length";
    if (si_kernel1 > 63 || si_kernel2 > 63) return "si_kernel1/si_kernel2 must be <= 63";
    if (siDepth() < 1 || siWidth(static_cast<int>(b)) < 1)
      return "shift-invariant pooling leaves nothing for kernel " + std::to_string(k);
  }
  if (filter != "gabor" && filter != "conv") return "filter '" + filter + "' is not gabor|conv";
  if (daa_squeeze != "abs_mean" && daa_squeeze != "mean")
    return "daa_squeeze '" + daa_squeeze + "' is not abs_mean|mean";
  if (directions % daa_reduction != 0) return "directions must be a multiple of daa_reduction";
  long long embedding = 0;
  for (std::size_t b = 0; b < kernel_sizes.size(); ++b)
    embedding += static_cast<long long>(si_channels) * siDepth() * siWidth(static_cast<int>(b));
  if (embedding * descriptor_dim > (1LL << 28)) return "aggregation layer is implausibly large (> 2^28 weights)";
  if (si_kernel1 < 1 || si_kernel1 % 2 == 0 || si_kernel2 < 1 || si_kernel2 % 2 == 0)
    return "si_kernel1 and si_kernel2 must be odd";
  return "";
}

std::vector<std::pair<std::string, std::vector<int>>> expectedTensors(const EdenetArch& a) {
  std::vector<std::pair<std::string, std::vector<int>>> t;
  const int n = a.directions, m = a.si_channels;
  t.push_back({"compress", {a.compressed_channels, a.channels}});
  for (std::size_t b = 0; b < a.kernel_sizes.size(); ++b) {
    const std::string p = "bank" + std::to_string(b) + ".";
    const int k = a.kernel_sizes[b];
    t.push_back({p + "mix", {n, a.compressed_channels}});
    if (a.filter == "gabor") {
      t.push_back({p + "lambda", {n}});
      t.push_back({p + "gamma", {n}});
      t.push_back({p + "phi", {n}});
      t.push_back({p + "sigma", {1}});
    } else {
      t.push_back({p + "kernel", {n, k, k}});
    }
    if (a.daa) {
      t.push_back({p + "daa.f1", {n / a.daa_reduction, n}});
      t.push_back({p + "daa.f2", {n, n / a.daa_reduction}});
    }
    t.push_back({p + "si.w1", {m, n, a.si_kernel1, a.si_kernel1}});
    t.push_back({p + "si.b1", {m}});
    t.push_back({p + "si.w2", {m, m, a.si_kernel2, a.si_kernel2}});
    t.push_back({p + "si.b2", {m}});
  }
  t.push_back({"agg.weight", {a.descriptor_dim, a.embeddingDim()}});
  t.push_back({"agg.bias", {a.descriptor_dim}});
  return t;
}

const Tensor& WeightsFile::tensor(const std::string& name) const {
  auto it = tensors.find(name);
  if (it == tensors.end()) fail(path, "no tensor '" + name + "'");
  return it->second;
}

WeightsFile parseWeightsFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const std::size_t size = bytes.size();
  if (size < kFixedHead + kDigest)
    fail(path, "truncated: " + std::to_string(size) + " bytes, shorter than the fixed part (48)");
  if (std::memcmp(bytes.data(), kWeightsMagic, 8) != 0) fail(path, "not an EDENet weights file (bad magic)");
  WeightsFile w;
  w.path = path;
  w.version = readU32(&bytes[8]);
  if (w.version != kWeightsFormatVersion)
    fail(path, "format version " + std::to_string(w.version) + ", this reader supports " +
                   std::to_string(kWeightsFormatVersion));
  const std::uint64_t header_len = readU32(&bytes[12]);
  if (kFixedHead + header_len + kDigest > size)
    fail(path, "truncated: header length " + std::to_string(header_len) + " runs past the end (" +
                   std::to_string(size) + " bytes)");
  w.header_json.assign(reinterpret_cast<const char*>(&bytes[kFixedHead]), header_len);
  const Json h = parseHeader(path, w.header_json);
  if (!h.is_object()) fail(path, "corrupted header: not a JSON object");
  w.arch = parseArch(path, member(path, h, "header", "arch"));
  w.preprocess = parsePreprocess(path, member(path, h, "header", "preprocess"));
  const Json& shape = member(path, h, "header", "input_shape");
  if (!shape.is_array() || shape.size() != 3 || intOf(path, shape[0], "input_shape") != w.arch.channels ||
      intOf(path, shape[1], "input_shape") != w.arch.depth_bins || intOf(path, shape[2], "input_shape") != w.arch.length)
    fail(path, "header: input_shape disagrees with arch channels/depth_bins/length");
  if (w.preprocess.depth_bins != w.arch.depth_bins)
    fail(path, "header: preprocess depth_bins " + std::to_string(w.preprocess.depth_bins) +
                   " != model depth_bins " + std::to_string(w.arch.depth_bins));

  // Tensor directory: names and shapes must be exactly what the architecture needs.
  const auto expected = expectedTensors(w.arch);
  const Json& list = member(path, h, "header", "tensors");
  if (!list.is_array()) fail(path, "header: 'tensors' must be an array");
  if (list.size() != expected.size())
    fail(path, "header lists " + std::to_string(list.size()) + " tensors, the architecture needs " +
                   std::to_string(expected.size()));
  std::uint64_t offset = kFixedHead + header_len;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> spans;  // offset, count
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Json& t = list[i];
    const std::string name = strOf(path, member(path, t, "tensor", "name"), "name");
    if (name != expected[i].first)
      fail(path, "tensor " + std::to_string(i) + " is '" + name + "', expected '" + expected[i].first + "'");
    const Json& s = member(path, t, "tensor", "shape");
    if (!s.is_array()) fail(path, "tensor '" + name + "': shape must be an array");
    std::vector<int> dims;
    for (const Json& d : s) dims.push_back(intOf(path, d, "shape"));
    if (dims != expected[i].second) {
      std::string want, got;
      for (int d : expected[i].second) want += std::to_string(d) + " ";
      for (int d : dims) got += std::to_string(d) + " ";
      fail(path, "tensor '" + name + "' has shape [ " + got + "], the architecture needs [ " + want + "]");
    }
    std::uint64_t count = 1;
    for (int d : dims) {
      if (d < 1 || count > size / 4 / static_cast<std::uint64_t>(d))
        fail(path, "truncated: tensor '" + name + "' is larger than the file");
      count *= static_cast<std::uint64_t>(d);
    }
    spans.push_back({offset, count});
    offset += 4 * count;
  }
  const std::uint64_t expected_size = offset + kDigest;
  if (size < expected_size)
    fail(path, "truncated: " + std::to_string(size) + " bytes, the header implies " + std::to_string(expected_size));
  if (size > expected_size)
    fail(path, std::to_string(size - expected_size) + " unexpected trailing bytes");
  w.fingerprint = sha256(bytes.data(), size - kDigest);
  if (std::memcmp(w.fingerprint.data(), &bytes[size - kDigest], kDigest) != 0)
    fail(path, "fingerprint mismatch: the file is corrupted (SHA-256 " + toHex(w.fingerprint) + ")");

  for (std::size_t i = 0; i < expected.size(); ++i) {
    Tensor t;
    t.shape = expected[i].second;
    t.data.resize(spans[i].second);
    for (std::uint64_t j = 0; j < spans[i].second; ++j) {  // little-endian on any host
      const std::uint32_t u = readU32(&bytes[spans[i].first + 4 * j]);
      std::memcpy(&t.data[j], &u, 4);
      if (!std::isfinite(t.data[j])) fail(path, "tensor '" + expected[i].first + "' holds a non-finite value");
      if (std::fabs(t.data[j]) > kMaxWeightMagnitude) {
        fail(path, "tensor '" + expected[i].first + "' holds " + std::to_string(t.data[j]) + " at " + std::to_string(j) +
                       ": outside +-" + std::to_string(kMaxWeightMagnitude) + " (corrupted or diverged training)");
      }
    }
    w.tensors.emplace(expected[i].first, std::move(t));
  }
  return w;
}

WeightsFile readWeightsFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  return parseWeightsFile(path, bytes);
}

void checkTrainedSpacing(const WeightsFile& weights, double spacing_m) {
  // The header was verified when the file was read.
  const Json header = Json::parse(weights.header_json, nullptr, /*allow_exceptions=*/false);
  const Json meta = header.is_object() ? header.value("meta", Json()) : Json();
  const Json spacing = meta.is_object() ? meta.value("window_spacing_m", Json()) : Json();
  if (!spacing.is_number()) return;
  const double trained = spacing.get<double>();
  if (std::fabs(trained - spacing_m) <= 1e-9) return;
  auto text = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  throw WeightsFileError("window_spacing_m = " + text(spacing_m) + " but " + weights.path +
                         " was trained with window_spacing_m = " + text(trained) +
                         " (set window_spacing_m to " + text(trained) + ")");
}

}  // namespace edenet
