#include "edenet_localization/io/cmu.hpp"

#include <cmath>
#include <fstream>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/placement.hpp"
#include "edenet_localization/io/text_table.hpp"
#include "edenet_localization/io/track.hpp"

namespace edenet::io {

namespace {
std::string folderOf(const std::string& path) {
  const std::string name = "gpr_meas.csv";
  if (path.size() >= name.size() && path.compare(path.size() - name.size(), name.size(), name) == 0)
    return path.substr(0, path.size() - name.size());
  return path.empty() || path.back() == '/' ? path : path + "/";
}

bool exists(const std::string& file) { return std::ifstream(file).good(); }

void requireIncreasing(const NumericTable& t, const std::string& file) {
  for (size_t r = 1; r < t.rows.size(); ++r)
    if (!(t.rows[r][0] > t.rows[r - 1][0]))
      throw ImportError(file, "line " + std::to_string(t.line_numbers[r]) + " t", "times do not increase");
}
}  // namespace

GprRecording readCmu(const std::string& path, const ImportOptions& opt) {
  const std::string dir = folderOf(path);
  const std::string meas = dir + "gpr_meas.csv";
  const double dt = sampleIntervalNs(opt, std::nan(""), meas, "sample interval");  // CMU-GPR CSV holds none
  const NumericTable t = parseNumericTable(loadText(meas), meas, 0);
  if (t.rows.empty()) throw ImportError(meas, "rows", "no measurement rows");
  if (t.rows[0].size() < 3) throw ImportError(meas, "line " + std::to_string(t.line_numbers[0]), "needs t and at least 2 samples");
  requireIncreasing(t, meas);
  const double t0 = t.rows[0][0];
  const double shift = std::isfinite(opt.start_time) ? opt.start_time - t0 : t0 < 1.0 ? kDefaultStartTime : 0.0;

  GprRecording rec;
  const size_t nsamp = t.rows[0].size() - 1;
  if (nsamp > 65535) throw ImportError(meas, "line " + std::to_string(t.line_numbers[0]), "more than 65535 samples");
  rec.sweeps.resize(t.rows.size());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    Sweep& s = rec.sweeps[i];
    s.stamp = t.rows[i][0] + shift;
    s.channels = 1;
    s.samples = static_cast<int>(nsamp);
    s.sample_interval_ns = dt;
    s.data.resize(nsamp);
    for (size_t k = 0; k < nsamp; ++k) {
      const double v = t.rows[i][k + 1];
      if (v != std::floor(v) || v < -32768.0 || v > 32767.0)
        throw ImportError(meas, "line " + std::to_string(t.line_numbers[i]) + " a" + std::to_string(k + 1),
                          "not an int16 count");
      s.data[k] = static_cast<float>(cmuCountToMillivolt(v));
    }
  }
  const std::string ts = dir + "ts_meas.csv";
  if (!opt.no_positions && exists(ts)) {
    const NumericTable p = parseNumericTable(loadText(ts), ts, 4);
    requireIncreasing(p, ts);
    std::vector<TrackPoint> track;
    for (const auto& r : p.rows) {
      TrackPoint tp;
      tp.key = r[0] + shift;
      tp.xyz = {r[1], r[2], r[3]};
      track.push_back(tp);
    }
    rec.position_kind = PositionKind::kLocal;
    rec.crs = "local (total station)";
    rec.metadata["positions_source"] = ts;
    for (const Sweep& s : rec.sweeps) rec.positions.push_back(interpolateTrack(track, s.stamp));
  }
  const std::string odom = dir + "we_odom.csv";
  if (exists(odom)) {
    // t, distance (further columns, if a release adds them, are ignored).
    const NumericTable o = parseNumericTable(loadText(odom), odom, 0);
    if (!o.rows.empty() && o.rows[0].size() < 2) throw ImportError(odom, "columns", "needs t and distance");
    requireIncreasing(o, odom);
    for (const auto& r : o.rows) rec.odometry.push_back({r[0] + shift, r[1]});
    rec.metadata["odometry_source"] = odom;
  }
  rec.metadata["format"] = "cmu";
  rec.metadata["amplitude_unit"] = "mV (count / 32767 * 50)";
  finishRecording(&rec, opt, meas);
  return rec;
}

}  // namespace edenet::io
