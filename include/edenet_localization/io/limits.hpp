// The documented range of every physical header field (docs/importers.md, "Header
// ranges"): one table for all readers, so a value no radar records (a 4294967295 ns time
// window, a 1e300 ns sample interval) is refused by name instead of flowing on.
#pragma once

#include <cstddef>
#include <string>

#include "edenet_localization/io/options.hpp"

namespace edenet::io {

/// [lo, hi] (lo excluded when lo_open) in `unit`.
struct Range {
  double lo, hi;
  bool lo_open;
  const char* unit;
};

namespace limits {
// Bounds are generous: the widest real systems (1-5 MHz ice radar: ~50 us windows; 2.6 GHz
// concrete scanners: ~5 ps sampling) lie well inside them.
constexpr Range kSampleIntervalNs{0.0, 1000.0, true, "ns"};  ///< time between two samples
constexpr Range kTimeWindowNs{0.0, 100000.0, true, "ns"};    ///< whole trace (100 us)
constexpr Range kSamplesPerTrace{2, 65535, false, "samples"};
constexpr Range kTraceCount{1, 1e8, false, "traces"};
constexpr Range kTraceStepM{0.0, 100.0, true, "m"};          ///< distance between traces
constexpr Range kTraceIntervalS{0.0, 3600.0, true, "s"};     ///< time between traces
constexpr Range kLinePositionM{-1e7, 1e7, false, "m"};       ///< along-line distance of a trace
}  // namespace limits

/// `value` when finite and inside `range`; else throws ImportError(file, field,
/// "<value> <unit> is outside ...").
double checkRange(double value, const Range& range, const std::string& file, const std::string& field);

/// Same for a count: also refuses a fraction.
size_t checkCount(double value, const Range& range, const std::string& file, const std::string& field);

/// The sample interval to use: options.sample_interval_ns when given (checked under the
/// name --sample-interval-ns), else `from_file` (NaN: the format holds none; checked under
/// `field`). Throws ImportError when neither is there or the one used is out of range.
double sampleIntervalNs(const ImportOptions& options, double from_file, const std::string& file, const std::string& field);

}  // namespace edenet::io
