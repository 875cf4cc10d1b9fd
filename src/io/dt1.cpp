#include "edenet_localization/io/dt1.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/civil_time.hpp"
#include "edenet_localization/io/text_table.hpp"
#include "edenet_localization/io/track.hpp"

namespace edenet::io {

namespace {
constexpr size_t kTraceHeader = 128;

double unitToMetres(const std::string& unit, const std::string& hd) {
  if (unit == "m") return 1.0;
  if (unit == "ft") return 0.3048;
  if (unit == "cm") return 0.01;
  if (unit == "in") return 0.0254;
  throw ImportError(hd, "POSITION UNITS", "'" + unit + "' is not m, ft, cm or in");
}

// The HD's free-text lines carry the survey date as YYYY-MM-DD (pulseEKKO PRO).
bool hdDate(const std::map<std::string, std::string>& kv, double* epoch) {
  for (const auto& [key, value] : kv) {
    int y = 0, m = 0, d = 0;
    char tail = 0;
    if (key[0] == '#' && std::sscanf(value.c_str(), "%4d-%2d-%2d%c", &y, &m, &d, &tail) == 3)
      return civilToEpoch(y, m, d, 0, 0, 0.0, epoch);
  }
  return false;
}

std::vector<TracePosition> positionsFromFile(const std::string& file, const std::vector<double>& along) {
  const NumericTable t = parseNumericTable(loadText(file), file, 3);
  if (t.rows.size() < 2) throw ImportError(file, "rows", "needs at least 2 E N Z points");
  std::vector<TracePosition> out(along.size());
  if (t.rows.size() == along.size()) {  // one surveyed point per trace
    for (size_t i = 0; i < out.size(); ++i) {
      out[i].valid = true;
      out[i].x = t.rows[i][0], out[i].y = t.rows[i][1], out[i].z = t.rows[i][2];
    }
    return out;
  }
  // Sparse points along the line: place trace i at its fraction of the line's length.
  std::vector<std::array<double, 3>> pts;
  for (const auto& r : t.rows) pts.push_back({r[0], r[1], r[2]});
  const std::vector<double> s = pathLength(pts);
  const double line = along.back() - along.front();
  if (!(s.back() > 0.0) || !(line > 0.0)) throw ImportError(file, "rows", "the points or the traces do not cover any distance");
  std::vector<TrackPoint> track;
  for (size_t k = 0; k < pts.size(); ++k) {
    if (!track.empty() && !(s[k] > track.back().key)) continue;  // repeated point: no new distance
    TrackPoint p;
    p.key = s[k] / s.back();
    p.xyz = pts[k];
    track.push_back(p);
  }
  for (size_t i = 0; i < out.size(); ++i) out[i] = interpolateTrack(track, (along[i] - along.front()) / line);
  return out;
}
}  // namespace

GprRecording readDt1(const std::string& path, const ImportOptions& opt) {
  const std::string hd = findSidecar(path, {".HD", ".hd"});
  if (hd.empty()) throw ImportError(path, ".HD header", "no .HD file beside the .DT1");
  const auto kv = parseKeyValues(loadText(hd), '=');
  const double traces_f = requireNumber(kv, "NUMBER OF TRACES", hd);
  const double nsamp_f = requireNumber(kv, "NUMBER OF PTS/TRC", hd);
  const double window = requireNumber(kv, "TOTAL TIME WINDOW", hd);
  if (!(traces_f >= 1 && traces_f < 1e8) || traces_f != std::floor(traces_f)) throw ImportError(hd, "NUMBER OF TRACES", "not a count >= 1");
  if (!(nsamp_f >= 2 && nsamp_f < 65536) || nsamp_f != std::floor(nsamp_f)) throw ImportError(hd, "NUMBER OF PTS/TRC", "not a count >= 2");
  if (!(window > 0.0)) throw ImportError(hd, "TOTAL TIME WINDOW", "not > 0 ns");
  // Required: guessing metres for a survey in feet would scale every position silently.
  const auto units_it = kv.find("POSITION UNITS");
  if (units_it == kv.end()) throw ImportError(hd, "POSITION UNITS", "missing");
  const double to_m = unitToMetres(units_it->second, hd);
  const size_t traces = static_cast<size_t>(traces_f), nsamp = static_cast<size_t>(nsamp_f);

  const ByteBuffer b = ByteBuffer::load(path);
  const size_t record = kTraceHeader + 2 * nsamp;
  if (b.size() != traces * record)
    b.fail("size", std::to_string(b.size()) + " bytes, but " + std::to_string(traces) + " traces of " +
                       std::to_string(nsamp) + " samples (from " + hd + ") need " + std::to_string(traces * record));
  double date = 0.0;
  const bool dated = hdDate(kv, &date);
  GprRecording rec;
  rec.sweeps.resize(traces);
  std::vector<double> along(traces), tod(traces);
  for (size_t i = 0; i < traces; ++i) {
    const size_t base = i * record;
    const std::string tr = "trace " + std::to_string(i) + " header ";
    const float samples = b.read<float>(base + 2 * 4, tr + "[2] samples");
    const float point_bytes = b.read<float>(base + 5 * 4, tr + "[5] bytes per point");
    if (samples != static_cast<float>(nsamp)) b.fail(tr + "[2] samples", "disagrees with the .HD's " + std::to_string(nsamp));
    if (point_bytes != 2.f) b.fail(tr + "[5] bytes per point", "is not 2");
    along[i] = b.read<float>(base + 1 * 4, tr + "[1] position") * to_m;
    tod[i] = b.read<float>(base + 23 * 4, tr + "[23] time of day");
    if (!std::isfinite(along[i])) b.fail(tr + "[1] position", "not finite");
    Sweep& s = rec.sweeps[i];
    s.channels = 1;
    s.samples = static_cast<int>(nsamp);
    s.sample_interval_ns = std::isfinite(opt.sample_interval_ns) ? opt.sample_interval_ns : window / nsamp;
    s.data.resize(nsamp);
    b.require(base + kTraceHeader, 2 * nsamp, tr + "samples");  // once per trace, not per sample
    for (size_t k = 0; k < nsamp; ++k) {
      int16_t v;
      std::memcpy(&v, b.data() + base + kTraceHeader + 2 * k, 2);
      s.data[k] = v;
    }
  }
  // Stamps from the time of day in each trace header, wrapping past midnight.
  const bool clock = !std::isfinite(opt.trace_rate_hz);
  double start = std::isfinite(opt.start_time) ? opt.start_time : kDefaultStartTime;
  if (clock && !std::isfinite(opt.start_time) && dated) start = date + tod[0];
  double wrap = 0.0;
  for (size_t i = 0; i < traces; ++i) {
    if (!clock) {
      rec.sweeps[i].stamp = start + i / opt.trace_rate_hz;
      continue;
    }
    if (!(tod[i] >= 0.0 && tod[i] < 86400.0)) b.fail("trace " + std::to_string(i) + " header [23] time of day", "not in [0, 86400) s: give --trace-rate");
    if (i > 0 && tod[i] + wrap < tod[i - 1] - 43200.0) wrap += 86400.0;
    rec.sweeps[i].stamp = start + (tod[i] + wrap - tod[0]);
  }

  if (!opt.no_positions) {
    if (!opt.positions_file.empty()) {
      rec.positions = positionsFromFile(opt.positions_file, along);
      rec.position_kind = PositionKind::kProjected;
      rec.crs = "projected (E, N, Z of " + opt.positions_file + ")";
      rec.metadata["positions_source"] = opt.positions_file;
    } else {
      rec.position_kind = PositionKind::kLocal;
      rec.crs = "local";
      for (size_t i = 0; i < traces; ++i) {
        TracePosition p;
        p.valid = true;
        p.x = along[i];
        rec.positions.push_back(p);
      }
    }
    fillHeadings(rec.position_kind, &rec.positions);
  }
  rec.metadata["format"] = "dt1";
  rec.metadata["header"] = hd;
  for (const char* key : {"NOMINAL FREQUENCY", "STEP SIZE USED", "POSITION UNITS", "NUMBER OF STACKS", "ANTENNA SEPARATION"}) {
    const auto it = kv.find(key);
    if (it != kv.end()) rec.metadata[key] = it->second;
  }
  rec.metadata["stamps"] = clock ? (dated ? "HD date + trace time of day" : "trace time of day") : "trace rate";
  checkRecording(rec, path);
  return rec;
}

}  // namespace edenet::io
