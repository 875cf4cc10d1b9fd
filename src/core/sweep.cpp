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
    case SweepFault::kCount: break;
  }
  return "unknown";
}

namespace {
SweepCheck fail(SweepFault fault, const std::string& message) { return {fault, message}; }
}  // namespace

SweepCheck validateSweep(const Sweep& s) {
  std::ostringstream msg;
  if (!std::isfinite(s.stamp)) {
    return fail(SweepFault::kBadStamp, "stamp is not finite");
  }
  if (s.channels < 1) {
    msg << "channels = " << s.channels << ", need at least 1";
    return fail(SweepFault::kNoChannels, msg.str());
  }
  if (s.samples < 2) {
    msg << "samples = " << s.samples << ", need at least 2";
    return fail(SweepFault::kTooFewSamples, msg.str());
  }
  const size_t expected = static_cast<size_t>(s.channels) * static_cast<size_t>(s.samples);
  if (s.data.size() != expected) {
    msg << "data has " << s.data.size() << " values but channels x samples = " << s.channels
        << " x " << s.samples << " = " << expected;
    return fail(SweepFault::kSizeMismatch, msg.str());
  }
  if (!std::isfinite(s.sample_interval_ns) || s.sample_interval_ns <= 0.0) {
    msg << "sample_interval_ns = " << s.sample_interval_ns << ", must be finite and > 0";
    return fail(SweepFault::kBadSampleInterval, msg.str());
  }
  if (!std::isfinite(s.channel_spacing_m) || s.channel_spacing_m < 0.0 ||
      (s.channels > 1 && s.channel_spacing_m == 0.0)) {
    msg << "channel_spacing_m = " << s.channel_spacing_m << " with " << s.channels
        << " channels: must be finite, >= 0, and > 0 when there is more than one channel";
    return fail(SweepFault::kBadChannelSpacing, msg.str());
  }
  for (size_t i = 0; i < s.data.size(); ++i) {
    if (!std::isfinite(s.data[i])) {
      msg << "data[" << i << "] (channel " << i / s.samples << ", sample " << i % s.samples
          << ") is " << s.data[i];
      return fail(SweepFault::kNonFinite, msg.str());
    }
  }
  return {};
}

}  // namespace edenet
