#include "edenet_localization/io/dt1.hpp"

#include <cmath>
#include <cstdio>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/civil_time.hpp"
#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/placement.hpp"
#include "edenet_localization/io/text_table.hpp"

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

}  // namespace

GprRecording readDt1(const std::string& path, const ImportOptions& opt) {
  const std::string hd = findSidecar(path, {".HD", ".hd"});
  if (hd.empty()) throw ImportError(path, ".HD header", "no .HD file beside the .DT1");
  const auto kv = parseKeyValues(loadText(hd), '=');
  const size_t traces = checkCount(requireNumber(kv, "NUMBER OF TRACES", hd), limits::kTraceCount, hd, "NUMBER OF TRACES");
  const size_t nsamp = checkCount(requireNumber(kv, "NUMBER OF PTS/TRC", hd), limits::kSamplesPerTrace, hd, "NUMBER OF PTS/TRC");
  const double window = checkRange(requireNumber(kv, "TOTAL TIME WINDOW", hd), limits::kTimeWindowNs, hd, "TOTAL TIME WINDOW");
  // Kept as metadata only, but a value no survey uses says the header is damaged.
  if (kv.count("STEP SIZE USED"))
    checkRange(requireNumber(kv, "STEP SIZE USED", hd), Range{0.0, limits::kTraceStepM.hi, false, "m"}, hd, "STEP SIZE USED");
  const double dt = sampleIntervalNs(opt, window / nsamp, hd, "TOTAL TIME WINDOW / NUMBER OF PTS/TRC");
  // Required: guessing metres for a survey in feet would scale every position silently.
  const auto units_it = kv.find("POSITION UNITS");
  if (units_it == kv.end()) throw ImportError(hd, "POSITION UNITS", "missing");
  const double to_m = unitToMetres(units_it->second, hd);

  const ByteBuffer b = ByteBuffer::load(path);
  const size_t record = kTraceHeader + 2 * nsamp;
  if (b.size() != traces * record)
    b.fail("size", std::to_string(b.size()) + " bytes, but " + std::to_string(traces) + " traces of " +
                       std::to_string(nsamp) + " samples (from " + hd + ") need " + std::to_string(traces * record));
  double date = 0.0;
  const bool dated = hdDate(kv, &date);
  GprRecording rec;
  rec.sweeps.resize(traces);
  std::vector<double> tod(traces);
  std::vector<double>& along = rec.along_m;
  along.resize(traces);
  for (size_t i = 0; i < traces; ++i) {
    const size_t base = i * record;
    const std::string tr = "trace " + std::to_string(i) + " header ";
    const float samples = b.read<float>(base + 2 * 4, tr + "[2] samples");
    const float point_bytes = b.read<float>(base + 5 * 4, tr + "[5] bytes per point");
    if (samples != static_cast<float>(nsamp)) b.fail(tr + "[2] samples", "disagrees with the .HD's " + std::to_string(nsamp));
    if (point_bytes != 2.f) b.fail(tr + "[5] bytes per point", "is not 2");
    along[i] = b.read<float>(base + 1 * 4, tr + "[1] position") * to_m;
    tod[i] = b.read<float>(base + 23 * 4, tr + "[23] time of day");
    checkRange(along[i], limits::kLinePositionM, b.name(), tr + "[1] position");
    Sweep& s = rec.sweeps[i];
    s.channels = 1;
    s.samples = static_cast<int>(nsamp);
    s.sample_interval_ns = dt;
    s.data.resize(nsamp);
    b.require(base + kTraceHeader, 2 * nsamp, tr + "samples");  // once per trace, not per sample
    readSignedSamples(b.data() + base + kTraceHeader, 2, nsamp, s.data.data());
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

  rec.metadata["format"] = "dt1";
  rec.metadata["header"] = hd;
  for (const char* key : {"NOMINAL FREQUENCY", "STEP SIZE USED", "POSITION UNITS", "NUMBER OF STACKS", "ANTENNA SEPARATION"}) {
    const auto it = kv.find(key);
    if (it != kv.end()) rec.metadata[key] = it->second;
  }
  rec.metadata["stamps"] = clock ? (dated ? "HD date + trace time of day" : "trace time of day") : "trace rate";
  finishRecording(&rec, opt, path);
  return rec;
}

}  // namespace edenet::io
