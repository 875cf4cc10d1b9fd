#include "edenet_localization/io/array_export.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "edenet_localization/io/npy.hpp"

namespace edenet::io {

namespace {
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') out += '\\', out += ch;
    else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", u);
      out += buf;
    } else out += ch;
  }
  return out + "\"";
}

std::string jsonNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

void removeTree(const std::string& dir) {
  for (const char* f : {"data.npy", "stamps.npy", "positions.npy", "meta.json"}) std::remove((dir + "/" + f).c_str());
  rmdir(dir.c_str());
}
}  // namespace

void writeArrayExport(const std::string& dir, const GprRecording& rec) {
  if (rec.sweeps.empty()) throw std::runtime_error("export: no sweeps to write");
  struct stat st {};
  if (stat(dir.c_str(), &st) == 0) throw std::runtime_error(dir + ": exists already (export writes a new folder)");
  const Sweep& first = rec.sweeps.front();
  for (size_t i = 0; i < rec.sweeps.size(); ++i) {
    const Sweep& s = rec.sweeps[i];
    // meta.json states one interval and spacing for the whole array: they must hold for all.
    if (s.channels != first.channels || s.samples != first.samples ||
        s.data.size() != static_cast<size_t>(first.channels) * first.samples ||
        s.sample_interval_ns != first.sample_interval_ns || s.channel_spacing_m != first.channel_spacing_m)
      throw std::runtime_error("export: sweep " + std::to_string(i) + " is " + std::to_string(s.channels) + "x" +
                               std::to_string(s.samples) + ", the first is " + std::to_string(first.channels) + "x" +
                               std::to_string(first.samples) + " or differs in sample interval / channel spacing (one array needs one shape)");
  }
  const std::string tmp = dir + ".tmp-" + std::to_string(getpid());
  if (mkdir(tmp.c_str(), 0755) != 0) throw std::runtime_error(tmp + ": cannot create the temporary folder");
  try {
    const size_t n = rec.sweeps.size(), c = first.channels, d = first.samples;
    std::vector<float> data;
    data.reserve(n * c * d);
    std::vector<double> stamps;
    for (const Sweep& s : rec.sweeps) {
      data.insert(data.end(), s.data.begin(), s.data.end());
      stamps.push_back(s.stamp);
    }
    writeNpy(tmp + "/data.npy", {n, c, d}, data);
    writeNpy(tmp + "/stamps.npy", {n}, stamps);
    if (!rec.positions.empty()) {
      std::vector<double> pos;
      for (const TracePosition& p : rec.positions) pos.insert(pos.end(), {p.valid ? 1.0 : 0.0, p.x, p.y, p.z, p.yaw});
      writeNpy(tmp + "/positions.npy", {rec.positions.size(), 5}, pos);
    }
    std::ofstream meta(tmp + "/meta.json");
    meta << "{\n  \"sweeps\": " << n << ",\n  \"channels\": " << c << ",\n  \"samples\": " << d
         << ",\n  \"sample_interval_ns\": " << jsonNumber(first.sample_interval_ns)
         << ",\n  \"channel_spacing_m\": " << jsonNumber(first.channel_spacing_m)
         << ",\n  \"position_kind\": " << jsonString(positionKindName(rec.position_kind))
         << ",\n  \"crs\": " << jsonString(rec.crs) << ",\n  \"metadata\": {";
    bool comma = false;
    for (const auto& [k, v] : rec.metadata) {
      meta << (comma ? ",\n    " : "\n    ") << jsonString(k) << ": " << jsonString(v);
      comma = true;
    }
    meta << "\n  }\n}\n";
    meta.flush();
    if (!meta) throw std::runtime_error(tmp + "/meta.json: write failed");
    meta.close();
    if (std::rename(tmp.c_str(), dir.c_str()) != 0) throw std::runtime_error(dir + ": cannot rename the export into place");
  } catch (...) {
    removeTree(tmp);
    throw;
  }
}

}  // namespace edenet::io
