#include "edenet_localization/offline/gpr_import.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "edenet_localization/io/grid.hpp"
#include "edenet_localization/offline/recording_bag.hpp"
#include "edenet_localization/util/atomic_file.hpp"

namespace edenet::offline {

namespace {
namespace io = edenet::io;

void summary(const std::string& out, const io::GprRecording& rec) {
  const edenet::Sweep& s0 = rec.sweeps.front();
  std::printf("%s: %zu traces x %d channel(s) x %d samples, %.6g ns/sample, %.3f..%.3f s; %zu of %zu positions (%s, %s)"
              "; %zu odometry samples\n",
              out.c_str(), rec.sweeps.size(), s0.channels, s0.samples, s0.sample_interval_ns, s0.stamp,
              rec.sweeps.back().stamp, rec.validPositions(), rec.positions.size(),
              io::positionKindName(rec.position_kind), rec.crs.empty() ? "-" : rec.crs.c_str(), rec.odometry.size());
}

io::GprRecording importLine(const ImportRequest& a, io::Format format, const std::string& path, const io::ImportOptions& opt) {
  io::GprRecording rec = io::importRecording(format, path, opt);
  if (a.odometry_from_positions) io::odometryFromPositions(&rec, path);
  return rec;
}

}  // namespace

// Every line is read and checked first; then the bags go into a temporary folder beside
// DIR that is renamed at the end, so a bad line leaves nothing at DIR.
void importGrid(const ImportRequest& a) {
  namespace fs = std::filesystem;
  if (fs::exists(a.out)) throw std::runtime_error(a.out + ": exists already (--grid writes a new folder)");
  const io::Format format = a.format.empty() ? io::detectGridFormat(a.grid) : io::parseFormat(a.format);
  const std::vector<io::GridLine> lines = io::listGridLines(a.grid, format, a.opt.channel);
  std::vector<io::GprRecording> recs;
  std::vector<bool> reversed;
  for (const io::GridLine& line : lines) {
    const io::ImportOptions o = io::lineOptions(a.opt, a.grid_opt, line, a.grid);
    recs.push_back(importLine(a, format, line.path, o));
    reversed.push_back(o.reversed);
  }
  // A set written for the whole survey may name lines a partial folder lacks: said, not fatal.
  size_t absent = 0;
  for (int k : a.grid_opt.reversed)
    absent += std::none_of(lines.begin(), lines.end(), [k](const io::GridLine& l) { return l.index == k; });
  if (absent) std::fprintf(stderr, "import_gpr: --reversed-lines: %zu of the lines named are not in %s\n", absent, a.grid.c_str());
  edenet::AtomicPath folder(a.out, edenet::AtomicPath::Kind::kDirectory);
  const std::string& tmp = folder.temporary();
  {
    std::ofstream csv(tmp + "/lines.csv");
    csv.precision(12);  // projected coordinates need their centimetres
    csv << "line,file,bag,traces,reversed,first_x,first_y,last_x,last_y\n";
    for (size_t l = 0; l < lines.size(); ++l) {
      const io::GprRecording& rec = recs[l];
      const std::string bag = lines[l].stem + ".bag";
      writeRecordingBag(tmp + "/" + bag, rec, a.frame_id);
      const auto first = rec.positions.empty() ? io::TracePosition{} : rec.positions.front();
      const auto last = rec.positions.empty() ? io::TracePosition{} : rec.positions.back();
      csv << lines[l].index << "," << lines[l].path << "," << bag << "," << rec.sweeps.size() << ","
          << (reversed[l] ? 1 : 0) << "," << first.x << "," << first.y
          << "," << last.x << "," << last.y << "\n";
      summary(a.out + "/" + bag, rec);
    }
    csv.close();
    if (!csv) throw std::runtime_error(tmp + "/lines.csv: write failed");
  }
  folder.commit();
  std::printf("%s: %zu lines (k = %d..%d)\n", a.out.c_str(), lines.size(), lines.front().index, lines.back().index);
}

void importFile(const ImportRequest& a) {
  const io::Format f = a.format.empty() ? io::detectFormat(a.input) : io::parseFormat(a.format);
  const io::GprRecording rec = importLine(a, f, a.input, a.opt);
  writeRecordingBag(a.out, rec, a.frame_id);
  summary(a.out, rec);
}

}  // namespace edenet::offline
