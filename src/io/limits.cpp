#include "edenet_localization/io/limits.hpp"

#include <cmath>
#include <sstream>

#include "edenet_localization/io/import_error.hpp"

namespace edenet::io {

namespace {
std::string text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace

double checkRange(double value, const Range& r, const std::string& file, const std::string& field) {
  const bool above_lo = r.lo_open ? value > r.lo : value >= r.lo;
  if (!std::isfinite(value) || !above_lo || !(value <= r.hi))
    throw ImportError(file, field, text(value) + " " + r.unit + " is outside " + (r.lo_open ? "(" : "[") + text(r.lo) +
                                       ", " + text(r.hi) + "]");
  return value;
}

size_t checkCount(double value, const Range& r, const std::string& file, const std::string& field) {
  checkRange(value, r, file, field);
  if (value != std::floor(value)) throw ImportError(file, field, text(value) + " is not a whole number of " + r.unit);
  return static_cast<size_t>(value);
}

double sampleIntervalNs(const ImportOptions& o, double from_file, const std::string& file, const std::string& field) {
  if (!std::isnan(o.sample_interval_ns)) return checkRange(o.sample_interval_ns, limits::kSampleIntervalNs, file, "--sample-interval-ns");
  if (std::isnan(from_file)) throw ImportError(file, "sample interval", "the file holds none: give --sample-interval-ns");
  return checkRange(from_file, limits::kSampleIntervalNs, file, field);
}

}  // namespace edenet::io
