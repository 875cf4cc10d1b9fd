#include "edenet_localization/io/mala.hpp"

#include <cmath>
#include <sstream>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/placement.hpp"
#include "edenet_localization/io/text_table.hpp"
#include "edenet_localization/io/track.hpp"

namespace edenet::io {

namespace {
double optionalNumber(const std::map<std::string, std::string>& kv, const std::string& key, const std::string& file) {
  const auto it = kv.find(key);
  return it == kv.end() ? std::nan("") : parseNumber(it->second, file, key);
}

// .COR rows: trace date time lat N|S lon E|W alt M [quality], whitespace separated.
std::vector<TrackPoint> readCor(const std::string& file) {
  std::istringstream in(loadText(file));
  std::vector<TrackPoint> track;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty()) continue;
    const std::string where = "line " + std::to_string(number);
    if (f.size() < 8) throw ImportError(file, where, std::to_string(f.size()) + " fields, needs at least 8");
    TrackPoint p;
    p.key = parseNumber(f[0], file, where + " trace") - 1.0;
    double lat = parseNumber(f[3], file, where + " latitude"), lon = parseNumber(f[5], file, where + " longitude");
    if (f[4] == "S") lat = -lat;
    else if (f[4] != "N") throw ImportError(file, where + " latitude hemisphere", "'" + f[4] + "' is not N or S");
    if (f[6] == "W") lon = -lon;
    else if (f[6] != "E") throw ImportError(file, where + " longitude hemisphere", "'" + f[6] + "' is not E or W");
    if (std::fabs(lat) > 90.0 || std::fabs(lon) > 180.0) throw ImportError(file, where, "latitude/longitude out of range");
    p.xyz = {lat, lon, parseNumber(f[7], file, where + " altitude")};
    if (!track.empty() && !(p.key > track.back().key)) throw ImportError(file, where + " trace", "trace numbers do not increase");
    track.push_back(p);
  }
  return track;
}
}  // namespace

GprRecording readMala(const std::string& path, const ImportOptions& opt) {
  const std::string ext = upperExtension(path);
  if (ext != "RD3" && ext != "RD7") throw ImportError(path, "extension", "not .rd3 or .rd7");
  const size_t bytes = ext == "RD3" ? 2 : 4;
  const std::string rad = findSidecar(path, {".rad", ".RAD"});
  if (rad.empty()) throw ImportError(path, ".RAD header", "no .rad file beside the data");
  const auto kv = parseKeyValues(loadText(rad), ':');
  const size_t nsamp = checkCount(requireNumber(kv, "SAMPLES", rad), limits::kSamplesPerTrace, rad, "SAMPLES");
  const double freq = optionalNumber(kv, "FREQUENCY", rad);
  const double window = optionalNumber(kv, "TIMEWINDOW", rad);
  if (std::isfinite(window) && window != 0.0) checkRange(window, limits::kTimeWindowNs, rad, "TIMEWINDOW");
  const double dt = freq > 0.0      ? sampleIntervalNs(opt, 1000.0 / freq, rad, "FREQUENCY (1000 / MHz)")
                    : window > 0.0  ? sampleIntervalNs(opt, window / nsamp, rad, "TIMEWINDOW / SAMPLES")
                                    : sampleIntervalNs(opt, std::nan(""), rad, "FREQUENCY");

  const ByteBuffer b = ByteBuffer::load(path);
  const size_t trace_bytes = bytes * nsamp;
  if (b.size() % trace_bytes != 0)
    b.fail("size", std::to_string(b.size()) + " bytes are not whole traces of " + std::to_string(trace_bytes) + " bytes");
  const size_t traces = b.size() / trace_bytes;
  const double last = optionalNumber(kv, "LAST TRACE", rad);
  if (std::isfinite(last) && last != static_cast<double>(traces))
    b.fail("size", "holds " + std::to_string(traces) + " traces but " + rad + " says LAST TRACE " + std::to_string(last));

  const double ti = optionalNumber(kv, "TIME INTERVAL", rad), di = optionalNumber(kv, "DISTANCE INTERVAL", rad);
  if (ti > 0.0) checkRange(ti, limits::kTraceIntervalS, rad, "TIME INTERVAL");
  if (di > 0.0) checkRange(di, limits::kTraceStepM, rad, "DISTANCE INTERVAL");
  double rate = std::isfinite(opt.trace_rate_hz) ? opt.trace_rate_hz : ti > 0.0 ? 1.0 / ti : di > 0.0 ? opt.speed_mps / di : 0.0;
  if (!(rate > 0.0) || !std::isfinite(rate)) throw ImportError(rad, "TIME INTERVAL", "no trace interval: give --trace-rate");
  const double start = std::isfinite(opt.start_time) ? opt.start_time : kDefaultStartTime;

  GprRecording rec;
  rec.sweeps.resize(traces);
  for (size_t i = 0; i < traces; ++i) {
    Sweep& s = rec.sweeps[i];
    s.stamp = start + i / rate;
    s.channels = 1;
    s.samples = static_cast<int>(nsamp);
    s.sample_interval_ns = dt;
    s.data.resize(nsamp);
    readSignedSamples(b.data() + i * trace_bytes, bytes, nsamp, s.data.data());  // size checked above
  }
  const std::string cor = opt.no_positions ? "" : findSidecar(path, {".cor", ".COR"});
  if (!cor.empty()) {
    const std::vector<TrackPoint> track = readCor(cor);
    rec.position_kind = PositionKind::kGeodetic;
    rec.crs = "WGS84";
    rec.metadata["positions_source"] = cor;
    for (size_t i = 0; i < traces; ++i) rec.positions.push_back(interpolateTrack(track, static_cast<double>(i)));
  }
  // A wheel-triggered recording (DISTANCE FLAG 1) states where each trace is along the line.
  if (optionalNumber(kv, "DISTANCE FLAG", rad) == 1.0 && di > 0.0)
    for (size_t i = 0; i < traces; ++i) rec.along_m.push_back(i * di);
  rec.metadata["format"] = ext == "RD3" ? "rd3" : "rd7";
  rec.metadata["header"] = rad;
  for (const char* key : {"FREQUENCY", "TIMEWINDOW", "TIME INTERVAL", "DISTANCE INTERVAL", "ANTENNAS", "STACKS"}) {
    const auto it = kv.find(key);
    if (it != kv.end()) rec.metadata[key] = it->second;
  }
  finishRecording(&rec, opt, path);
  return rec;
}

}  // namespace edenet::io
