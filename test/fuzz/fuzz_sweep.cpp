// Target: GprScan fields as a driver (or an attacker on the ROS graph) could send them,
// through validation, preprocessing and the rolling window, in both window modes.
#include <cstring>

#include "edenet_localization/core/scan_pipeline.hpp"
#include "fuzz_targets.hpp"

namespace edenet::fuzz {
namespace {

// Reads a T from the front of the input, or zero when it is used up.
template <typename T>
T take(const uint8_t*& data, size_t& size) {
  T v{};
  const size_t n = std::min(sizeof(T), size);
  std::memcpy(&v, data, n);
  data += n;
  size -= n;
  return v;
}

}  // namespace

int fuzzSweep(const uint8_t* data, size_t size) {
  edenet::PreprocessConfig preprocess;
  preprocess.depth_bins = 16;
  edenet::WindowConfig time_mode, distance_mode;
  time_mode.length = distance_mode.length = 4;
  distance_mode.spacing_m = 0.05;
  edenet::ScanPipeline pipelines[] = {{preprocess, time_mode}, {preprocess, distance_mode}};
  edenet::Sweep s;
  for (int k = 0; k < 6 && size > 0; ++k) {
    // A header, then the samples; an implausible count only sizes what follows.
    s.channels = take<int16_t>(data, size);
    s.samples = take<int16_t>(data, size);
    s.sample_interval_ns = take<double>(data, size);
    s.channel_spacing_m = take<double>(data, size);
    s.stamp = take<double>(data, size);
    const double distance = take<double>(data, size);
    const size_t n = std::min<size_t>(size / sizeof(float), 1u << 16);
    s.data.resize(n);
    if (n > 0) std::memcpy(s.data.data(), data, n * sizeof(float));
    data += n * sizeof(float);
    size -= n * sizeof(float);
    for (edenet::ScanPipeline& p : pipelines) {
      p.push(s, distance);
      if (p.ready()) {
        std::vector<float> window(static_cast<size_t>(p.window().channels()) * 16 * 4);
        p.copyWindow(window.data());
      }
    }
  }
  return 0;
}

}  // namespace edenet::fuzz
