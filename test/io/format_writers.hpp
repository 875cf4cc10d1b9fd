// Minimal writers of each vendor format, written from the format facts (not from the
// readers), so a synthetic file read back tests the reader against the specification.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "edenet_localization/io/npy.hpp"
#include "io_test_support.hpp"

namespace edenet::test {

struct DztSpec {
  int nchan = 1, nsamp = 8, bits = 16, rh_data = 0;  // rh_data 0: 1024 * nchan
  float sps = 10.f, spm = 0.f, range_ns = 8.f;
  uint32_t created = 0;
  std::vector<std::vector<uint32_t>> scans;  // raw words per scan: nchan * nsamp each
};

inline std::vector<uint8_t> dztBytes(const DztSpec& s) {
  const size_t offset = s.rh_data > 0 && s.rh_data < 1024 ? 1024u * s.rh_data : 1024u * s.nchan;
  std::vector<uint8_t> b(offset, 0);
  for (int c = 0; c < s.nchan; ++c) {
    const size_t h = 1024u * c;
    put<uint16_t>(&b, h + 0, 0x00ff);
    put<uint16_t>(&b, h + 2, static_cast<uint16_t>(s.rh_data > 0 ? s.rh_data : 1024 * s.nchan));
    put<uint16_t>(&b, h + 4, static_cast<uint16_t>(s.nsamp));
    put<uint16_t>(&b, h + 6, static_cast<uint16_t>(s.bits));
    put<float>(&b, h + 10, s.sps);
    put<float>(&b, h + 14, s.spm);
    put<float>(&b, h + 26, s.range_ns);
    put<uint32_t>(&b, h + 32, s.created);
    put<uint16_t>(&b, h + 52, static_cast<uint16_t>(s.nchan));
    put<float>(&b, h + 54, 5.f);
    std::memcpy(b.data() + h + 98, "TEST", 4);
  }
  for (const auto& scan : s.scans)
    for (uint32_t w : scan) {
      const size_t at = b.size();
      if (s.bits == 8) b.push_back(static_cast<uint8_t>(w));
      else if (s.bits == 16) put<uint16_t>(&b, at, static_cast<uint16_t>(w));
      else put<uint32_t>(&b, at, w);
    }
  return b;
}

/// DT1 + HD: traces of int16 with a 128-byte header ([0] number, [1] position, [2] samples,
/// [5] bytes per point = 2, [23] time of day).
inline void writeDt1(const std::string& stem, const std::vector<std::vector<int16_t>>& traces, double window_ns,
                     double step, const std::string& units, double tod0, double tod_step) {
  const size_t nsamp = traces.front().size();
  writeText(stem + ".HD", "1234\nData Collected with test writer\n2020-01-02\nNUMBER OF TRACES   = " +
                              std::to_string(traces.size()) + "\nNUMBER OF PTS/TRC  = " + std::to_string(nsamp) +
                              "\nTOTAL TIME WINDOW  = " + std::to_string(window_ns) + "\nSTEP SIZE USED     = " +
                              std::to_string(step) + "\nPOSITION UNITS     = " + units + "\nNOMINAL FREQUENCY  = 250.00\n");
  std::vector<uint8_t> b;
  for (size_t i = 0; i < traces.size(); ++i) {
    const size_t base = b.size();
    b.resize(base + 128, 0);
    put<float>(&b, base + 0, static_cast<float>(i + 1));
    put<float>(&b, base + 4, static_cast<float>(i * step));
    put<float>(&b, base + 8, static_cast<float>(nsamp));
    put<float>(&b, base + 20, 2.f);
    put<float>(&b, base + 92, static_cast<float>(std::fmod(tod0 + i * tod_step, 86400.0)));  // clock wraps at midnight
    for (int16_t v : traces[i]) put<int16_t>(&b, b.size(), v);
  }
  writeBytes(stem + ".DT1", b);
}

/// ImpulseRadar pair: `<stem>.iprh` ("KEY: value" lines, CRLF as the CrossOver writes
/// them) and `<stem>.iprb`, traces of int16 (bits 16) or int32 (bits 32), little-endian.
/// `extra` lines are appended to the header; a key set to "" in `drop` is left out.
struct IprSpec {
  int bits = 16;
  double window_ns = 20.0;
  std::string trigger = "wheel";
  double time_interval = 0.05, distance_interval = 0.02;
  std::string date = "2023-05-30", start = "09:57:56", stop = "09:58:06";
  std::vector<std::vector<int32_t>> traces;
  std::string extra;
  std::vector<std::string> drop;
};

inline void writeIpr(const std::string& stem, const IprSpec& s) {
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"HEADER VERSION", "20"},
      {"DATA VERSION", std::to_string(s.bits)},
      {"DATE", s.date},
      {"START TIME", s.start},
      {"STOP TIME", s.stop},
      {"ANTENNA", "300 MHz"},
      {"SAMPLES", std::to_string(s.traces.front().size())},
      {"TIMEWINDOW", std::to_string(s.window_ns)},
      {"LAST TRACE", std::to_string(s.traces.size())},
      {"TRIG SOURCE", s.trigger},
      {"TIME INTERVAL", std::to_string(s.time_interval)},
      {"DISTANCE INTERVAL", std::to_string(s.distance_interval)},
      {"CHANNELS", "2"}};
  std::string text;
  for (const auto& [key, value] : keys)
    if (std::find(s.drop.begin(), s.drop.end(), key) == s.drop.end()) text += key + ": " + value + "\r\n";
  writeText(stem + ".iprh", text + s.extra);
  std::vector<uint8_t> b;
  for (const auto& trace : s.traces)
    for (int32_t v : trace) {
      if (s.bits == 16) put<int16_t>(&b, b.size(), static_cast<int16_t>(v));
      else put<int32_t>(&b, b.size(), v);
    }
  writeBytes(stem + ".iprb", b);
}

}  // namespace edenet::test
