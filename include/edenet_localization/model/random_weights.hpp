// Random-weight EDENet files of any architecture in format version 1, for the tests, the
// engine benchmark and the fuzz seeds. Written independently of the Python writer, so the
// C++ tests also pin the format as docs/edenet.md states it.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "edenet_localization/util/sha256.hpp"
#include "edenet_localization/model/weights_file.hpp"

namespace edenet::random_weights {

inline edenet::EdenetArch smallArch(const std::string& filter = "gabor", bool daa = true, int pool_time = 2) {
  edenet::EdenetArch a;
  a.channels = 11; a.depth_bins = 64; a.length = 100;
  a.pool_depth = 2; a.pool_time = pool_time; a.compressed_channels = 4;
  a.kernel_sizes = {15, 9, 5};
  a.directions = 16; a.filter = filter; a.daa = daa; a.daa_reduction = 4;
  a.daa_squeeze = "abs_mean";
  a.si_channels = 8; a.si_kernel1 = 1; a.si_kernel2 = 3; a.si_pool_depth = 4; a.si_pool_time = 4;
  a.descriptor_dim = 64;
  return a;
}

using NamedTensors = std::vector<std::pair<std::string, edenet::Tensor>>;

inline NamedTensors randomTensors(const edenet::EdenetArch& a, std::uint32_t seed) {
  std::mt19937 rng(seed);
  NamedTensors out;
  for (const auto& [name, shape] : edenet::expectedTensors(a)) {
    edenet::Tensor t;
    t.shape = shape;
    std::size_t count = 1;
    for (int d : shape) count *= d;
    const int fan_in = shape.size() > 1 ? static_cast<int>(count / shape[0]) : 1;
    double lo = -1.0 / std::sqrt(fan_in), hi = -lo;
    auto ends_with = [&](const char* s) { return name.size() >= std::string(s).size() &&
                                                 name.compare(name.size() - std::string(s).size(), std::string::npos, s) == 0; };
    if (ends_with("lambda")) { lo = 2.5; hi = 8.0; }
    if (ends_with("gamma")) { lo = 0.3; hi = 1.2; }
    if (ends_with("phi")) { lo = -1.0; hi = 1.0; }
    if (ends_with("sigma")) { lo = 1.0; hi = 3.0; }
    if (name == "agg.weight") { lo = -3.0 / std::sqrt(fan_in); hi = -lo; }
    std::uniform_real_distribution<double> u(lo, hi);
    for (std::size_t i = 0; i < count; ++i) t.data.push_back(static_cast<float>(u(rng)));
    out.emplace_back(name, std::move(t));
  }
  return out;
}

inline std::string archJson(const edenet::EdenetArch& a) {
  std::ostringstream s;
  s << "{\"channels\": " << a.channels << ", \"depth_bins\": " << a.depth_bins << ", \"length\": " << a.length
    << ", \"pool_depth\": " << a.pool_depth << ", \"pool_time\": " << a.pool_time
    << ", \"compressed_channels\": " << a.compressed_channels << ", \"kernel_sizes\": [";
  for (std::size_t i = 0; i < a.kernel_sizes.size(); ++i) s << (i ? ", " : "") << a.kernel_sizes[i];
  s << "], \"directions\": " << a.directions << ", \"filter\": \"" << a.filter << "\", \"daa\": "
    << (a.daa ? "true" : "false") << ", \"daa_reduction\": " << a.daa_reduction << ", \"daa_squeeze\": \""
    << a.daa_squeeze << "\", \"si_channels\": " << a.si_channels << ", \"si_kernel1\": " << a.si_kernel1
    << ", \"si_kernel2\": " << a.si_kernel2 << ", \"si_pool_depth\": " << a.si_pool_depth
    << ", \"si_pool_time\": " << a.si_pool_time << ", \"descriptor_dim\": " << a.descriptor_dim << "}";
  return s.str();
}

/// `extra`: more "key": value pairs, each followed by ", " (keys written after format 1 began).
inline std::string preprocessJson(int depth_bins, const std::string& normalization = "zscore",
                                  const std::string& extra = "") {
  return "{\"remove_dc\": true, \"dewow_window_ns\": 5.0, \"time_zero_mode\": \"first_break_common\", "
         "\"time_zero_ns\": 0.0, \"first_break_threshold\": 0.5, \"first_break_offset_ns\": 1.0, "
         "\"crop_start_ns\": 0.0, \"crop_end_ns\": 32.0, \"depth_bins\": " + std::to_string(depth_bins) +
         ", \"gain_linear_per_ns\": 0.1, \"gain_exp_db_per_ns\": 0.3, \"gain_max\": 100.0, " + extra +
         "\"normalization\": \"" + normalization + "\"}";
}

inline void putU32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

/// Encodes a file: magic, version, header length, JSON header, float32 LE data, SHA-256.
inline std::vector<std::uint8_t> encodeWeights(const edenet::EdenetArch& a, const NamedTensors& tensors,
                                               std::uint32_t version = 1,
                                               const std::string& normalization = "zscore",
                                               const std::string& extra_preprocess = "") {
  std::ostringstream h;
  h << "{\"format\": \"edenet-weights\", \"version\": " << version << ", \"arch\": " << archJson(a)
    << ", \"input_shape\": [" << a.channels << ", " << a.depth_bins << ", " << a.length
    << "], \"preprocess\": " << preprocessJson(a.depth_bins, normalization, extra_preprocess) << ", \"tensors\": [";
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    h << (i ? ", " : "") << "{\"name\": \"" << tensors[i].first << "\", \"shape\": [";
    for (std::size_t j = 0; j < tensors[i].second.shape.size(); ++j) h << (j ? ", " : "") << tensors[i].second.shape[j];
    h << "]}";
  }
  h << "], \"meta\": {\"note\": \"gtest fixture\"}}";
  const std::string header = h.str();
  std::vector<std::uint8_t> b(edenet::kWeightsMagic, edenet::kWeightsMagic + 8);
  putU32(b, version);
  putU32(b, static_cast<std::uint32_t>(header.size()));
  b.insert(b.end(), header.begin(), header.end());
  for (const auto& t : tensors)
    for (float f : t.second.data) {
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      putU32(b, u);
    }
  const edenet::Sha256Digest d = edenet::sha256(b.data(), b.size());
  b.insert(b.end(), d.begin(), d.end());
  return b;
}

inline std::vector<std::uint8_t> randomWeightsBytes(const edenet::EdenetArch& a, std::uint32_t seed) {
  return encodeWeights(a, randomTensors(a, seed));
}

}  // namespace edenet::random_weights
