#include "edenet_localization/io/dzt.hpp"

#include <cmath>
#include <cstring>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/civil_time.hpp"
#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/nmea.hpp"
#include "edenet_localization/io/placement.hpp"
#include "edenet_localization/io/track.hpp"

namespace edenet::io {

namespace {
constexpr size_t kHeader = 1024;

struct DztHeader {
  int data_field = 0, nsamp = 0, bits = 0, nchan = 0;
  float sps = 0.f, spm = 0.f, range_ns = 0.f, epsr = 0.f;
  uint32_t created = 0;
  std::string antenna;
};

DztHeader readHeader(const ByteBuffer& b, size_t base, const std::string& ch) {
  DztHeader h;
  h.data_field = b.read<uint16_t>(base + 2, ch + "rh_data");
  h.nsamp = b.read<uint16_t>(base + 4, ch + "rh_nsamp");
  h.bits = b.read<uint16_t>(base + 6, ch + "rh_bits");
  h.sps = b.read<float>(base + 10, ch + "rhf_sps");
  h.spm = b.read<float>(base + 14, ch + "rhf_spm");
  h.range_ns = b.read<float>(base + 26, ch + "rhf_range");
  h.created = b.read<uint32_t>(base + 32, ch + "rhb_cdt");
  h.nchan = b.read<uint16_t>(base + 52, ch + "rh_nchan");
  h.epsr = b.read<float>(base + 54, ch + "rhf_epsr");
  b.require(base + 98, 14, ch + "rh_antname");
  for (size_t k = 0; k < 14 && b.data()[base + 98 + k]; ++k) {
    const char c = static_cast<char>(b.data()[base + 98 + k]);
    h.antenna += (c >= 32 && c < 127) ? c : '?';
  }
  if (h.bits != 8 && h.bits != 16 && h.bits != 32) b.fail(ch + "rh_bits", std::to_string(h.bits) + " is not 8, 16 or 32");
  if (h.nsamp < 3) b.fail(ch + "rh_nsamp", std::to_string(h.nsamp) + " samples per trace (needs at least 3)");
  checkRange(h.range_ns, limits::kTimeWindowNs, b.name(), ch + "rhf_range");
  if (!std::isfinite(h.sps) || h.sps < 0.f) b.fail(ch + "rhf_sps", "not a finite rate >= 0");
  if (!std::isfinite(h.spm) || h.spm < 0.f) b.fail(ch + "rhf_spm", "not a finite scans/m >= 0");
  return h;
}

// rhb_cdt bit field: sec/2 (5 bits), min (6), hour (5), day (5), month (4), year-1980 (7).
bool decodeDate(uint32_t v, double* epoch) {
  return civilToEpoch(static_cast<int>(v >> 25) + 1980, (v >> 21) & 15, (v >> 16) & 31, (v >> 11) & 31, (v >> 5) & 63,
                      (v & 31) * 2.0, epoch);
}

float sampleAt(const uint8_t* p, int bits) {
  if (bits == 8) return static_cast<float>(static_cast<int>(*p) - 128);  // offset binary
  if (bits == 16) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return static_cast<float>(static_cast<int>(v) - 32768);  // offset binary
  }
  int32_t v;
  std::memcpy(&v, p, 4);
  return static_cast<float>(v);  // signed; exact up to 2^24 in float
}
}  // namespace

GprRecording readDzt(const std::string& path, const ImportOptions& opt) {
  const ByteBuffer b = ByteBuffer::load(path);
  const DztHeader h = readHeader(b, 0, "");
  if (h.nchan < 1 || h.nchan > 16) b.fail("rh_nchan", std::to_string(h.nchan) + " channels (allowed 1..16)");
  for (int c = 1; c < h.nchan; ++c) {
    const std::string ch = "channel " + std::to_string(c) + " ";
    const DztHeader hc = readHeader(b, kHeader * c, ch);
    if (hc.nsamp != h.nsamp || hc.bits != h.bits || hc.range_ns != h.range_ns)
      b.fail(ch + "header", "samples/bits/range differ from channel 0 (not supported)");
  }
  // Data offset rule of readgssi/ImpDAR: rh_data counts 1024-byte blocks when small.
  const size_t offset = h.data_field < 1024 ? kHeader * h.data_field : kHeader * h.nchan;
  if (offset < kHeader * h.nchan) b.fail("rh_data", "data offset " + std::to_string(offset) + " overlaps the channel headers");
  if (offset > b.size()) b.fail("rh_data", "data offset " + std::to_string(offset) + " is past the end of the file");
  const size_t bytes = h.bits / 8;
  const size_t scan_bytes = static_cast<size_t>(h.nchan) * h.nsamp * bytes;
  const size_t payload = b.size() - offset;
  if (payload % scan_bytes != 0)
    b.fail("data", std::to_string(payload) + " bytes after the header are not whole scans of " +
                       std::to_string(scan_bytes) + " bytes (truncated file?)");
  const size_t scans = payload / scan_bytes;
  if (scans == 0) b.fail("data", "no scans after the header");

  const bool distance_mode = h.spm > 0.f;
  double rate = std::isfinite(opt.trace_rate_hz) ? opt.trace_rate_hz : h.sps;
  if (!(rate > 0.0) && distance_mode) rate = h.spm * opt.speed_mps;
  if (!(rate > 0.0) || !std::isfinite(rate)) b.fail("rhf_sps", "no trace rate in the file: give --trace-rate");
  double start = kDefaultStartTime, created = 0.0;
  const bool dated = decodeDate(h.created, &created);
  if (std::isfinite(opt.start_time)) start = opt.start_time;
  else if (dated) start = created;
  const double dt = sampleIntervalNs(opt, static_cast<double>(h.range_ns) / h.nsamp, path, "rhf_range / rh_nsamp");
  if (distance_mode) checkRange(1.0 / h.spm, limits::kTraceStepM, path, "rhf_spm (1 / scans per metre)");
  double spacing = 0.0;
  if (h.nchan > 1) {
    if (!std::isfinite(opt.channel_spacing_m)) b.fail("rh_nchan", "multi-channel file: give --channel-spacing");
    spacing = opt.channel_spacing_m;
  }

  GprRecording rec;
  rec.sweeps.resize(scans);
  size_t marks = 0;
  std::string mark_traces;  // user marks (the operator's distance ticks), as trace numbers
  for (size_t i = 0; i < scans; ++i) {
    Sweep& s = rec.sweeps[i];
    s.stamp = start + i / rate;
    s.channels = h.nchan;
    s.samples = h.nsamp;
    s.sample_interval_ns = dt;
    s.channel_spacing_m = spacing;
    s.data.resize(static_cast<size_t>(h.nchan) * h.nsamp);
    const uint8_t* p = b.data() + offset + i * scan_bytes;
    for (size_t k = 0; k < s.data.size(); ++k) s.data[k] = sampleAt(p + k * bytes, h.bits);
    for (int c = 0; c < h.nchan; ++c) {
      float* trace = s.data.data() + static_cast<size_t>(c) * h.nsamp;
      // Samples 0-1 hold the trace number and the mark word, not echoes.
      const uint8_t* raw1 = p + (static_cast<size_t>(c) * h.nsamp + 1) * bytes;
      bool marked = false;
      for (size_t k = 0; k < bytes; ++k) marked |= raw1[k] != 0;
      if (c == 0 && marked && ++marks <= 1000) mark_traces += (marks > 1 ? " " : "") + std::to_string(i);
      if (!opt.keep_header_samples) trace[0] = trace[1] = trace[2];
    }
  }

  const std::string dzg = opt.no_positions ? "" : findSidecar(path, {".DZG", ".dzg"});
  if (!dzg.empty()) {
    const std::vector<TrackPoint> track = readDzg(dzg);
    rec.position_kind = PositionKind::kGeodetic;
    rec.crs = "WGS84";
    rec.metadata["positions_source"] = dzg;
    for (size_t i = 0; i < scans; ++i) rec.positions.push_back(interpolateTrack(track, static_cast<double>(i)));
  }
  if (distance_mode)
    for (size_t i = 0; i < scans; ++i) rec.along_m.push_back(i / static_cast<double>(h.spm));

  rec.metadata["format"] = "dzt";
  rec.metadata["antenna"] = h.antenna;
  rec.metadata["bits"] = std::to_string(h.bits);
  rec.metadata["scans_per_second"] = std::to_string(h.sps);
  rec.metadata["scans_per_metre"] = std::to_string(h.spm);
  rec.metadata["trigger"] = distance_mode ? "distance" : "time";
  rec.metadata["relative_permittivity"] = std::to_string(h.epsr);
  rec.metadata["marks"] = std::to_string(marks);
  rec.metadata["mark_traces"] = mark_traces;
  rec.metadata["header_samples"] = opt.keep_header_samples ? "kept" : "replaced by sample 2";
  if (dated) rec.metadata["created_utc_epoch"] = std::to_string(created);
  finishRecording(&rec, opt, path);
  return rec;
}

}  // namespace edenet::io
