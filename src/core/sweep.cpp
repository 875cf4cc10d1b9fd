#include "edenet_localization/core/sweep.hpp"

#include <cmath>
#include <sstream>

namespace edenet {

const char* faultName(SweepFault fault) {
  switch (fault) {
    case SweepFault::kNone: return "none";
    case SweepFault::kNoChannels: return "no_channels";
    case SweepFault::kTooFewSamples: return "too_few_samples";
    case SweepFault::kSizeMismatch: return "size_mismatch";
    case SweepFault::kNonFinite: return "non_finite";
    case SweepFault::kBadSampleInterval: return "bad_sample_interval";
    case SweepFault::kBadChannelSpacing: return "bad_channel_spacing";
    case SweepFault::kBadStamp: return "bad_stamp";
    case SweepFault::kMissingDistance: return "missing_distance";
    case SweepFault::kModelChannels: return "model_channels";
    case SweepFault::kCount: break;
  }
  return "unknown";
}

namespace {

// Builds the message for a fault found by validateSweep (failures only: no stream is
// constructed for the sweeps that pass).
std::string describe(SweepFault fault, const Sweep& s, size_t bad_index) {
  std::ostringstream msg;
  switch (fault) {
    case SweepFault::kBadStamp: msg << "stamp is not finite"; break;
    case SweepFault::kNoChannels: msg << "channels = " << s.channels << ", need at least 1"; break;
    case SweepFault::kTooFewSamples: msg << "samples = " << s.samples << ", need at least 2"; break;
    case SweepFault::kSizeMismatch:
      msg << "data has " << s.data.size() << " values but channels x samples = " << s.channels
          << " x " << s.samples << " = " << static_cast<size_t>(s.channels) * s.samples;
      break;
    case SweepFault::kBadSampleInterval:
      msg << "sample_interval_ns = " << s.sample_interval_ns << ", must be in [" << kMinSampleIntervalNs << ", "
          << kMaxSampleIntervalNs << "]";
      break;
    case SweepFault::kBadChannelSpacing:
      msg << "channel_spacing_m = " << s.channel_spacing_m << " with " << s.channels
          << " channels: must be in [0, " << kMaxChannelSpacingM << "], and > 0 when there is more than one channel";
      break;
    case SweepFault::kNonFinite:
      msg << "data[" << bad_index << "] (channel " << bad_index / s.samples << ", sample "
          << bad_index % s.samples << ") is " << s.data[bad_index];
      break;
    default: msg << faultName(fault);
  }
  return msg.str();
}

SweepFault findFault(const Sweep& s, size_t* bad_index) {
  if (!std::isfinite(s.stamp)) return SweepFault::kBadStamp;
  if (s.channels < 1) return SweepFault::kNoChannels;
  if (s.samples < 2) return SweepFault::kTooFewSamples;
  if (s.data.size() != static_cast<size_t>(s.channels) * static_cast<size_t>(s.samples)) {
    return SweepFault::kSizeMismatch;
  }
  // Written so that NaN fails too.
  if (!(s.sample_interval_ns >= kMinSampleIntervalNs && s.sample_interval_ns <= kMaxSampleIntervalNs)) {
    return SweepFault::kBadSampleInterval;
  }
  if (!(s.channel_spacing_m >= 0.0 && s.channel_spacing_m <= kMaxChannelSpacingM) ||
      (s.channels > 1 && s.channel_spacing_m == 0.0)) {
    return SweepFault::kBadChannelSpacing;
  }
  for (size_t i = 0; i < s.data.size(); ++i) {
    if (!std::isfinite(s.data[i])) {
      *bad_index = i;
      return SweepFault::kNonFinite;
    }
  }
  return SweepFault::kNone;
}

}  // namespace

SweepCheck validateSweep(const Sweep& s) {
  size_t bad_index = 0;
  const SweepFault fault = findFault(s, &bad_index);
  if (fault == SweepFault::kNone) return {};
  return {fault, describe(fault, s, bad_index)};
}

}  // namespace edenet
