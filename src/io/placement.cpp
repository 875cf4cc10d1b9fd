#include "edenet_localization/io/placement.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/positions_table.hpp"
#include "edenet_localization/io/track.hpp"

namespace edenet::io {

namespace {
bool startsWithNoCase(const std::string& s, const char* prefix) {
  for (size_t k = 0; prefix[k]; ++k)
    if (k >= s.size() || std::tolower(static_cast<unsigned char>(s[k])) != prefix[k]) return false;
  return true;
}

bool spacingGiven(const ImportOptions& o) { return !std::isnan(o.trace_spacing_m); }

// Distance of each trace along its line: i x --trace-spacing, else the file's; mirrored
// for a reversed line (trace i takes the distance of trace n-1-i), or run back from
// --line-length: lines of a zig-zag survey start at one far end, whatever their length.
std::vector<double> traceDistances(const GprRecording& rec, const ImportOptions& o, const std::string& source) {
  std::vector<double> d;
  if (spacingGiven(o)) {
    const double step = checkRange(o.trace_spacing_m, limits::kTraceStepM, source, "--trace-spacing");
    for (size_t i = 0; i < rec.sweeps.size(); ++i) d.push_back(i * step);
  } else {
    d = rec.along_m;
  }
  if (o.reversed && !d.empty()) {
    const double far_end = std::isnan(o.line_length_m) ? d.front() + d.back()
                                                        : checkRange(o.line_length_m, Range{0.0, 1e6, false, "m"}, source, "--line-length");
    for (double& v : d) v = far_end - v;
  }
  return d;
}

std::vector<TrackPoint> keyedTrack(const PositionsTable& t) {
  std::vector<TrackPoint> track(t.xyz.size());
  for (size_t r = 0; r < track.size(); ++r) track[r].key = t.keys[r], track[r].xyz = t.xyz[r];
  return track;
}

// Sparse points without a key (GPS.xyz): trace i at its fraction of the line's length,
// first trace on the first point, last on the last. Assumes the points cover the line.
std::vector<TracePosition> alongPolyline(const PositionsTable& t, const std::vector<double>& fraction,
                                         const std::string& file) {
  if (t.xyz.size() < 2) throw ImportError(file, "rows", "needs at least 2 points (or one row per trace)");
  const std::vector<double> s = pathLength(t.xyz);
  if (!(s.back() > 0.0)) throw ImportError(file, "rows", "the points do not cover any distance");
  std::vector<TrackPoint> track;
  for (size_t k = 0; k < t.xyz.size(); ++k) {
    if (!track.empty() && !(s[k] > track.back().key * s.back())) continue;  // repeated point: no new distance
    TrackPoint p;
    p.key = s[k] / s.back();
    p.xyz = t.xyz[k];
    track.push_back(p);
  }
  std::vector<TracePosition> out;
  for (double f : fraction) out.push_back(interpolateTrack(track, f));
  return out;
}

// Rows of the table for each trace (horizontal and/or elevation), per its key.
std::vector<TracePosition> fromTable(const PositionsTable& t, const std::vector<double>& distance, size_t n, bool reversed,
                                     const std::string& file) {
  std::vector<TracePosition> out(n);
  const auto index = [&](size_t i) { return static_cast<double>(reversed ? n - 1 - i : i); };
  if (t.key == PositionsTable::Key::kTrace) {
    const std::vector<TrackPoint> track = keyedTrack(t);
    for (size_t i = 0; i < n; ++i) out[i] = interpolateTrack(track, index(i));
  } else if (t.key == PositionsTable::Key::kDistance) {
    if (distance.empty())
      throw ImportError(file, "distance column", "the recording has no along-line distances (time-triggered?): give --trace-spacing, or key the rows by trace");
    const std::vector<TrackPoint> track = keyedTrack(t);
    for (size_t i = 0; i < n; ++i) out[i] = interpolateTrack(track, distance[i]);
  } else if (t.xyz.size() == n) {  // one row per trace
    for (size_t i = 0; i < n; ++i) {
      const auto& r = t.xyz[static_cast<size_t>(index(i))];
      out[i].valid = true, out[i].x = r[0], out[i].y = r[1], out[i].z = r[2];
    }
  } else if (t.horizontal) {
    std::vector<double> fraction(n, 0.0);
    const bool by_distance = !distance.empty() && distance.back() != distance.front();
    for (size_t i = 0; i < n; ++i)
      fraction[i] = by_distance ? (distance[i] - distance.front()) / (distance.back() - distance.front())
                                : (n > 1 ? index(i) / (n - 1) : 0.0);
    out = alongPolyline(t, fraction, file);
  } else {
    throw ImportError(file, "rows", std::to_string(t.xyz.size()) + " rows for " + std::to_string(n) +
                                        " traces: without a trace or distance column the table needs one row per trace");
  }
  return out;
}

// Names the CRS of metric positions: a UTM name becomes crs "UTM" (pose frame "utm") with
// the zone kept in the metadata; "local..." makes them local, anything else projected.
void applyCrs(GprRecording* rec, const std::string& name, const std::string& source) {
  std::string crs = name;
  int zone = 0;
  bool north = true;
  if (parseUtmCrs(crs, source, &zone, &north)) {
    crs = "UTM";
    rec->metadata["utm_zone"] = std::to_string(zone) + (north ? "N" : "S");
  }
  rec->crs = crs;
  rec->position_kind = startsWithNoCase(crs, "local") ? PositionKind::kLocal : PositionKind::kProjected;
}
}  // namespace

Direction azimuthDirection(double azimuth_deg) {
  const double quarter = azimuth_deg / 90.0;
  if (quarter == std::round(quarter)) {  // 0, 90, 180, 270 (and their repeats)
    static const Direction kExact[4] = {{0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}};
    return kExact[((static_cast<long>(quarter) % 4) + 4) % 4];
  }
  const double a = azimuth_deg * M_PI / 180.0;
  return {std::sin(a), std::cos(a)};
}

bool parseUtmCrs(const std::string& crs, const std::string& source, int* zone, bool* north) {
  if (!startsWithNoCase(crs, "utm")) return false;
  std::string rest;
  for (size_t k = 3; k < crs.size(); ++k)
    if (crs[k] != ' ') rest += static_cast<char>(std::toupper(static_cast<unsigned char>(crs[k])));
  size_t digits = 0;
  while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits]))) ++digits;
  const bool ok = digits >= 1 && digits <= 2 && digits + 1 == rest.size() && (rest.back() == 'N' || rest.back() == 'S');
  const int z = ok ? std::stoi(rest.substr(0, digits)) : 0;
  if (!ok || z < 1 || z > 60) throw ImportError(source, "--crs", "'" + crs + "': a UTM zone is 1..60 and N or S, e.g. 'UTM 32N'");
  *zone = z;
  *north = rest.back() == 'N';
  return true;
}

namespace {
// No user positions: the file's own stay; a line with distances but no positions gets
// local x = distance (DT1, distance-triggered DZT, the ImpulseRadar wheel).
void keepFilePositions(GprRecording* rec, const ImportOptions& o, const std::string& source) {
  if (o.reversed) throw ImportError(source, "--reversed", "needs --positions or a line geometry to reverse");
  if (!o.crs.empty()) {  // the CRS of the file's own projected positions (GROUNDED's UTM points)
    if (rec->position_kind != PositionKind::kProjected)
      throw ImportError(source, "--crs", "names the CRS of projected positions; this file has none: give --positions or --line-origin");
    applyCrs(rec, o.crs, source);
  }
  if (!rec->positions.empty() || rec->along_m.empty()) return;
  rec->position_kind = PositionKind::kLocal;
  rec->crs = "local";
  for (double d : rec->along_m) {
    TracePosition p;
    p.valid = true;
    p.x = d;
    rec->positions.push_back(p);
  }
}

// x, y of every trace on the line geometry; `valid` set unless a table's (elevation) rows
// already decided it.
void onLine(const ImportOptions& o, const std::vector<double>& distance, bool keep_validity, const std::string& source,
            std::vector<TracePosition>* pos) {
  if (distance.empty())
    throw ImportError(source, "--trace-spacing", "the recording has no along-line distances (time-triggered): give the trace spacing");
  checkRange(o.line_origin_e, limits::kLinePositionM, source, "--line-origin E");
  checkRange(o.line_origin_n, limits::kLinePositionM, source, "--line-origin N");
  const Direction dir = azimuthDirection(checkRange(o.line_azimuth_deg, Range{-360.0, 360.0, false, "deg"}, source, "--line-azimuth"));
  for (size_t i = 0; i < pos->size(); ++i) {
    TracePosition& p = (*pos)[i];
    if (!keep_validity) p.valid = true;
    p.x = o.line_origin_e + distance[i] * dir.east;
    p.y = o.line_origin_n + distance[i] * dir.north;
  }
}

std::string lineText(const ImportOptions& o) {
  char text[200];
  const std::string spacing = spacingGiven(o) ? "i x " + std::to_string(o.trace_spacing_m) + " m" : "from the file";
  std::snprintf(text, sizeof text, "line from (%g, %g) at azimuth %g deg, trace distance %s", o.line_origin_e,
                o.line_origin_n, o.line_azimuth_deg, spacing.c_str());
  return text;
}
}  // namespace

void placeTraces(GprRecording* rec, const ImportOptions& o, const std::string& source) {
  const bool npy = upperExtension(o.positions_file) == "NPY";
  const auto format = rec->metadata.find("format");
  if (npy && (format == rec->metadata.end() || format->second != "grounded"))
    throw ImportError(o.positions_file, "--positions", "a .npy positions file is GROUNDED's channel points; this format takes a text table");
  const bool table = !o.positions_file.empty() && !npy;
  const bool user = table || o.line_geometry || spacingGiven(o);
  if (o.no_positions) {
    if (user || o.reversed || !o.crs.empty())
      throw ImportError(source, "--no-positions", "conflicts with --positions / the line geometry / --reversed / --crs");
    rec->positions.clear();
    rec->position_kind = PositionKind::kNone;
    rec->crs.clear();
    return;
  }
  if (!user) return keepFilePositions(rec, o, source);

  const size_t n = rec->sweeps.size();
  const std::vector<double> distance = traceDistances(*rec, o, source);
  PositionsTable t;
  if (table) t = readPositionsTable(o.positions_file);
  if (table && t.horizontal && o.line_geometry)
    throw ImportError(source, "--line-origin/--line-azimuth", "the positions table " + o.positions_file + " gives E/N already");
  std::vector<TracePosition> pos = table ? fromTable(t, distance, n, o.reversed, o.positions_file) : std::vector<TracePosition>(n);
  const bool line = !table || !t.horizontal;  // x, y from the line (a table may add the elevation)
  if (line) onLine(o, distance, table, source, &pos);
  const bool east_north = table && t.horizontal && t.east_north;
  applyCrs(rec, o.crs.empty() ? (east_north ? "projected (E, N, Z of " + o.positions_file + ")" : "local") : o.crs, source);
  rec->positions = std::move(pos);
  const std::string from_table = table ? o.positions_file : "";
  rec->metadata["positions_source"] = line ? from_table + (table ? " + " : "") + lineText(o) : from_table;
  if (o.reversed) rec->metadata["positions_reversed"] = "yes (trace i at the place of trace n-1-i)";
}

void finishRecording(GprRecording* rec, const ImportOptions& options, const std::string& source) {
  placeTraces(rec, options, source);
  fillHeadings(rec->position_kind, &rec->positions);
  checkRecording(*rec, source);
}

}  // namespace edenet::io
