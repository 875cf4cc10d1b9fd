// One GPR sweep as the ROS-free core sees it, and its validation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace edenet {

/// One sweep of the whole antenna array (the core twin of GprScan.msg).
/// `data` is channel-major: data[c * samples + d] is channel c, time sample d.
struct Sweep {
  double stamp = 0.0;               ///< seconds (any epoch, monotonic within a run)
  int channels = 0;                 ///< C
  int samples = 0;                  ///< D
  double sample_interval_ns = 0.0;  ///< time between samples
  double channel_spacing_m = 0.0;   ///< lateral spacing of adjacent channels
  std::vector<float> data;          ///< C * D values

  float at(int c, int d) const { return data[static_cast<size_t>(c) * samples + d]; }
};

/// Physical ranges a sweep must be in. GPR units sample between ~0.01 ns (multi-GHz
/// antennas) and ~10 ns (10 MHz); an array spans at most a few metres. A value outside is
/// a corrupted message or a driver bug, and would reset every window or blow up the depth
/// resampling, so it is refused by name rather than processed.
constexpr double kMinSampleIntervalNs = 1e-3;
constexpr double kMaxSampleIntervalNs = 1e3;
constexpr double kMaxChannelSpacingM = 10.0;

/// Why a sweep was rejected. Stable values: they are counted on diagnostics by name.
enum class SweepFault : uint8_t {
  kNone = 0,
  kNoChannels,        ///< channels < 1
  kTooFewSamples,     ///< samples < 2
  kSizeMismatch,      ///< data.size() != channels * samples
  kNonFinite,         ///< NaN or Inf in data
  kBadSampleInterval, ///< sample_interval_ns outside [kMinSampleIntervalNs, kMaxSampleIntervalNs]
  kBadChannelSpacing, ///< negative / non-finite / > kMaxChannelSpacingM, or 0 with more than one channel
  kBadStamp,          ///< stamp not finite
  kMissingDistance,   ///< distance resampling is on but the sweep has no travelled distance
  kModelChannels,     ///< the sweep's channel count is not the one the model was trained on
  kCount
};

/// Short machine-friendly name of a fault ("size_mismatch", ...).
const char* faultName(SweepFault fault);

/// A check's verdict: the fault (kNone when fine) and what it was.
template <typename Fault>
struct FaultCheck {
  Fault fault = Fault::kNone;
  std::string message;  ///< human-readable, names the field and the values
  bool ok() const { return fault == Fault::kNone; }
};
using SweepCheck = FaultCheck<SweepFault>;

/// Checks sizes, finiteness and the physical fields. Never throws.
SweepCheck validateSweep(const Sweep& sweep);

}  // namespace edenet
