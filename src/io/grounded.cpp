#include "edenet_localization/io/grounded.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/npy.hpp"
#include "edenet_localization/io/placement.hpp"

namespace edenet::io {

namespace {
std::string utmSidecar(const std::string& path) {
  const std::string ext = ".npy";
  if (path.size() <= ext.size() || path.compare(path.size() - ext.size(), ext.size(), ext) != 0) return "";
  const std::string candidate = path.substr(0, path.size() - ext.size()) + "_UTM_point.npy";
  return std::ifstream(candidate).good() ? candidate : "";
}
}  // namespace

GprRecording readGrounded(const std::string& path, const ImportOptions& opt) {
  const double dt = sampleIntervalNs(opt, std::nan(""), path, "sample interval");  // GROUNDED arrays hold none
  const NpyArray a = NpyArray::load(path);
  if (a.shape().size() != 3) throw ImportError(path, "npy shape", "needs 3 dimensions [N, D, C]");
  const size_t n = a.shape()[0], d = a.shape()[1], c = a.shape()[2];
  if (n == 0 || d < 2 || d > 65535 || c < 1 || c > 1024)
    throw ImportError(path, "npy shape", "needs N >= 1, 2 <= D <= 65535, 1 <= C <= 1024");
  const double rate = std::isfinite(opt.trace_rate_hz) ? opt.trace_rate_hz : kGroundedRateHz;
  const double start = std::isfinite(opt.start_time) ? opt.start_time : kDefaultStartTime;

  GprRecording rec;
  rec.sweeps.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Sweep& s = rec.sweeps[i];
    s.stamp = start + i / rate;
    s.channels = static_cast<int>(c);
    s.samples = static_cast<int>(d);
    s.sample_interval_ns = dt;
    s.data.resize(c * d);
    for (size_t ch = 0; ch < c; ++ch)
      for (size_t k = 0; k < d; ++k) s.data[ch * d + k] = static_cast<float>(a.atFlat((i * d + k) * c + ch));
  }

  double spacing = std::isfinite(opt.channel_spacing_m) ? opt.channel_spacing_m : std::nan("");
  // A text --positions table is placement's (finishRecording); a .npy one is the UTM points.
  const bool npy_given = upperExtension(opt.positions_file) == "NPY";
  const std::string utm = opt.no_positions ? "" : npy_given ? opt.positions_file : utmSidecar(path);
  if (!utm.empty()) {
    const NpyArray u = NpyArray::load(utm);
    if (u.shape().size() != 3 || u.shape()[0] != n || u.shape()[1] != c || u.shape()[2] != 2)
      throw ImportError(utm, "npy shape", "needs [" + std::to_string(n) + ", " + std::to_string(c) + ", 2] to match " + path);
    std::vector<double> widths;
    for (size_t i = 0; i < n; ++i) {
      auto at = [&](size_t ch, size_t k) { return u.atFlat((i * c + ch) * 2 + k); };
      TracePosition p;
      p.valid = true;
      const size_t mid = c / 2;
      // Even C: the vehicle is between the two middle channels.
      p.x = c % 2 ? at(mid, 0) : 0.5 * (at(mid - 1, 0) + at(mid, 0));
      p.y = c % 2 ? at(mid, 1) : 0.5 * (at(mid - 1, 1) + at(mid, 1));
      if (c > 1) {
        const double left_e = at(0, 0) - at(c - 1, 0), left_n = at(0, 1) - at(c - 1, 1);  // points to the left
        const double width = std::hypot(left_e, left_n);
        if (width > 0.0) {
          p.yaw = std::atan2(left_n, left_e) - M_PI / 2.0;  // forward is left turned -90 degrees
          p.yaw = std::atan2(std::sin(p.yaw), std::cos(p.yaw));
          widths.push_back(width / (c - 1));
        }
      }
      rec.positions.push_back(p);
    }
    rec.position_kind = PositionKind::kProjected;
    rec.crs = "UTM";
    rec.metadata["positions_source"] = utm;
    if (!std::isfinite(spacing) && !widths.empty()) {
      std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
      spacing = widths[widths.size() / 2];  // median: robust to a few bad RTK points
    }
  }
  if (c == 1) spacing = 0.0;
  if (!std::isfinite(spacing)) throw ImportError(path, "channel spacing", "no UTM points to derive it: give --channel-spacing");
  for (Sweep& s : rec.sweeps) s.channel_spacing_m = spacing;
  rec.metadata["format"] = "grounded";
  rec.metadata["dtype"] = a.descr();
  finishRecording(&rec, opt, path);
  return rec;
}

}  // namespace edenet::io
