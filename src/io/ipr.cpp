#include "edenet_localization/io/ipr.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/civil_time.hpp"
#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/placement.hpp"
#include "edenet_localization/io/text_table.hpp"

namespace edenet::io {

namespace {
using KeyValues = std::map<std::string, std::string>;

std::string stemOf(const std::string& path) {
  const std::string ext = upperExtension(path);
  return ext.empty() ? path : path.substr(0, path.size() - ext.size() - 1);
}

// "<name>_<digits>" -> length of "<name>" (npos when the stem has no channel suffix).
size_t channelSuffix(const std::string& stem) {
  size_t k = stem.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(stem[k - 1]))) --k;
  const size_t slash = stem.find_last_of('/');
  if (k == stem.size() || k == 0 || stem[k - 1] != '_' || (slash != std::string::npos && k - 1 <= slash)) return std::string::npos;
  return k - 1;
}

std::string textOf(const KeyValues& kv, const std::string& key) {
  const auto it = kv.find(key);
  return it == kv.end() ? "" : it->second;
}

double optional(const KeyValues& kv, const std::string& key, const std::string& file) {
  return kv.count(key) ? parseNumber(kv.at(key), file, key) : std::nan("");
}

// "HH:MM:SS" -> seconds of the day; false when absent. A malformed time is refused.
bool timeOfDay(const KeyValues& kv, const std::string& key, const std::string& file, double* seconds) {
  const std::string v = textOf(kv, key);
  if (v.empty()) return false;
  int h = 0, m = 0, s = 0;
  char tail = 0;
  if (std::sscanf(v.c_str(), "%2d:%2d:%2d%c", &h, &m, &s, &tail) != 3 || h > 23 || m > 59 || s > 60 || h < 0 || m < 0 || s < 0)
    throw ImportError(file, key, "'" + v + "' is not HH:MM:SS");
  *seconds = h * 3600.0 + m * 60.0 + s;
  return true;
}

// DATE (YYYY-MM-DD) + START TIME as epoch seconds (UTC assumed); false when either is absent.
bool startEpoch(const KeyValues& kv, const std::string& file, double* epoch) {
  const std::string date = textOf(kv, "DATE");
  double tod = 0.0;
  if (date.empty() || !timeOfDay(kv, "START TIME", file, &tod)) return false;
  int y = 0, mo = 0, d = 0;
  char tail = 0;
  if (std::sscanf(date.c_str(), "%4d-%2d-%2d%c", &y, &mo, &d, &tail) != 3 || !civilToEpoch(y, mo, d, 0, 0, 0.0, epoch))
    throw ImportError(file, "DATE", "'" + date + "' is not a date YYYY-MM-DD (1970..2100)");
  *epoch += tod;
  return true;
}

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}
}  // namespace

IprFiles iprFiles(const std::string& path, int channel) {
  std::string stem = stemOf(path);
  if (channel >= 0) {
    const size_t cut = channelSuffix(stem);
    stem = (cut == std::string::npos ? stem : stem.substr(0, cut)) + "_" + std::to_string(channel);
  }
  IprFiles f;
  f.header = findSidecar(stem + ".iprh", {".iprh", ".IPRH"});
  f.data = findSidecar(stem + ".iprb", {".iprb", ".IPRB"});
  if (f.header.empty()) throw ImportError(stem + ".iprh", "file", "no ImpulseRadar header (.iprh) for " + path);
  if (f.data.empty()) throw ImportError(stem + ".iprb", "file", "no ImpulseRadar data (.iprb) beside " + f.header);
  return f;
}

GprRecording readIpr(const std::string& path, const ImportOptions& opt) {
  const IprFiles files = iprFiles(path, opt.channel);
  const std::string& hdr = files.header;
  const KeyValues kv = parseKeyValues(loadText(hdr), ':');
  const double version = requireNumber(kv, "DATA VERSION", hdr);
  if (version != 16.0 && version != 32.0) throw ImportError(hdr, "DATA VERSION", textOf(kv, "DATA VERSION") + " is not 16 or 32 (bits per sample)");
  const size_t bytes = version == 16.0 ? 2 : 4;
  const size_t nsamp = checkCount(requireNumber(kv, "SAMPLES", hdr), limits::kSamplesPerTrace, hdr, "SAMPLES");
  const double window = checkRange(requireNumber(kv, "TIMEWINDOW", hdr), limits::kTimeWindowNs, hdr, "TIMEWINDOW");
  const double dt = sampleIntervalNs(opt, window / nsamp, hdr, "TIMEWINDOW / SAMPLES");
  const size_t traces = checkCount(requireNumber(kv, "LAST TRACE", hdr), limits::kTraceCount, hdr, "LAST TRACE");
  if (kv.count("CHANNELS")) {
    const size_t channels = checkCount(requireNumber(kv, "CHANNELS", hdr), Range{1, 16, false, "channels"}, hdr, "CHANNELS");
    if (opt.channel >= 0 && static_cast<size_t>(opt.channel) >= channels)
      throw ImportError(hdr, "CHANNELS", std::to_string(channels) + " channels: there is no channel " + std::to_string(opt.channel));
  }
  const std::string trigger = lower(textOf(kv, "TRIG SOURCE"));
  if (trigger != "wheel" && trigger != "time")
    throw ImportError(hdr, "TRIG SOURCE", "'" + textOf(kv, "TRIG SOURCE") + "' is not wheel or time");
  const bool wheel = trigger == "wheel";
  // The trigger's interval is required; the other one is checked when stated.
  const double ti = wheel ? optional(kv, "TIME INTERVAL", hdr) : requireNumber(kv, "TIME INTERVAL", hdr);
  const double di = wheel ? requireNumber(kv, "DISTANCE INTERVAL", hdr) : optional(kv, "DISTANCE INTERVAL", hdr);
  if (!std::isnan(ti)) checkRange(ti, limits::kTraceIntervalS, hdr, "TIME INTERVAL");
  if (wheel || (!std::isnan(di) && di != 0.0)) checkRange(di, limits::kTraceStepM, hdr, "DISTANCE INTERVAL");

  const ByteBuffer b = ByteBuffer::load(files.data);
  const size_t trace_bytes = bytes * nsamp;
  if (b.size() != traces * trace_bytes)
    b.fail("size", std::to_string(b.size()) + " bytes, but LAST TRACE " + std::to_string(traces) + " traces of " +
                       std::to_string(nsamp) + " int" + std::to_string(8 * bytes) + " samples (from " + hdr + ") need " +
                       std::to_string(traces * trace_bytes) + (b.size() < traces * trace_bytes ? " (truncated file?)" : ""));

  // Stamps: the header's start, then the trigger's interval.
  double start = kDefaultStartTime, epoch = 0.0;
  const bool dated = startEpoch(kv, hdr, &epoch);
  if (std::isfinite(opt.start_time)) start = opt.start_time;
  else if (dated) start = epoch;
  double interval = std::nan(""), stop = 0.0, begin = 0.0;
  std::string stamps = "trace rate";
  if (std::isfinite(opt.trace_rate_hz)) {
    interval = 1.0 / opt.trace_rate_hz;
  } else if (!wheel) {
    interval = ti;
    stamps = "TIME INTERVAL";
  } else if (timeOfDay(kv, "START TIME", hdr, &begin) && timeOfDay(kv, "STOP TIME", hdr, &stop) && stop != begin) {
    if (stop < begin) stop += 86400.0;  // past midnight
    interval = (stop - begin) / traces;  // the wheel's pace, evenly over the recording
    stamps = "START TIME to STOP TIME, evenly";
  } else {
    interval = di / opt.speed_mps;
    stamps = "DISTANCE INTERVAL / --speed";
  }

  GprRecording rec;
  rec.sweeps.resize(traces);
  for (size_t i = 0; i < traces; ++i) {
    Sweep& s = rec.sweeps[i];
    s.stamp = start + i * interval;
    s.channels = 1;
    s.samples = static_cast<int>(nsamp);
    s.sample_interval_ns = dt;
    s.data.resize(nsamp);
    readSignedSamples(b.data() + i * trace_bytes, bytes, nsamp, s.data.data());  // size checked above
    if (wheel) {
      rec.along_m.push_back(i * di);
      rec.odometry.push_back({s.stamp, i * di});  // the survey wheel is an odometer
    }
  }
  rec.metadata["format"] = "ipr";
  rec.metadata["header"] = hdr;
  rec.metadata["trigger"] = wheel ? "distance (wheel)" : "time";
  rec.metadata["stamps"] = stamps;
  if (wheel) rec.metadata["odometry_source"] = "survey wheel (DISTANCE INTERVAL x trace)";
  for (const char* key : {"HEADER VERSION", "DATA VERSION", "ANTENNA", "ANTENNA NAME", "FREQUENCY", "TIME INTERVAL",
                          "DISTANCE INTERVAL", "CHANNELS", "MEASUREMENT DIRECTION", "SOFTWARE VERSION", "DATE", "START TIME"}) {
    const auto it = kv.find(key);
    if (it != kv.end()) rec.metadata[key] = it->second;
  }
  finishRecording(&rec, opt, files.data);
  return rec;
}

}  // namespace edenet::io
