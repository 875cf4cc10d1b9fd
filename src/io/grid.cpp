#include "edenet_localization/io/grid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/placement.hpp"

namespace edenet::io {

namespace {
namespace fs = std::filesystem;

// The data file that names a line: one per line (an .iprb or .HD is its partner).
bool isLineFile(const std::string& ext, Format format) {
  switch (format) {
    case Format::kDzt: return ext == "DZT";
    case Format::kDt1: return ext == "DT1";
    case Format::kMala: return ext == "RD3" || ext == "RD7";
    case Format::kIpr: return ext == "IPRH";
    default: return false;
  }
}

// The first run of digits in `name`, or -1.
long firstNumber(const std::string& name) {
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  const auto b = std::find_if(name.begin(), name.end(), digit);
  if (b == name.end()) return -1;
  const auto e = std::find_if_not(b, name.end(), digit);
  return e - b > 9 ? -1 : std::stol(std::string(b, e));
}

std::vector<fs::directory_entry> entries(const std::string& folder) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) throw ImportError(folder, "--grid", "not a readable folder (" + ec.message() + ")");
  std::vector<fs::directory_entry> out;
  for (const auto& e : it)
    if (e.is_regular_file()) out.push_back(e);
  return out;
}
}  // namespace

Format detectGridFormat(const std::string& folder) {
  std::set<Format> found;
  for (const auto& e : entries(folder)) {
    const std::string ext = upperExtension(e.path().filename().string());
    for (Format f : {Format::kDzt, Format::kDt1, Format::kMala, Format::kIpr})
      if (isLineFile(ext, f)) found.insert(f);
  }
  if (found.size() != 1)
    throw ImportError(folder, "--grid", found.empty() ? "holds no .DZT, .DT1, .rd3/.rd7 or .iprh line files"
                                                      : "holds line files of several formats: give --format");
  return *found.begin();
}

std::vector<GridLine> listGridLines(const std::string& folder, Format format, int channel) {
  if (format == Format::kCmu || format == Format::kGrounded)
    throw ImportError(folder, "--format", std::string(formatName(format)) + " recordings are not grid lines (dzt, dt1, rd3, ipr)");
  const std::string suffix = "_" + std::to_string(channel < 0 ? 0 : channel);
  std::map<long, GridLine> by_number;
  for (const auto& e : entries(folder)) {
    const std::string name = e.path().filename().string();
    if (!isLineFile(upperExtension(name), format)) continue;
    GridLine line;
    line.path = e.path().string();
    line.stem = name.substr(0, name.find_last_of('.'));
    std::string numbered = line.stem;
    if (format == Format::kIpr) {  // <name>_<channel>: keep the chosen channel's pairs
      if (numbered.size() <= suffix.size() || numbered.compare(numbered.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      numbered.resize(numbered.size() - suffix.size());
    }
    line.number = firstNumber(numbered);
    if (line.number < 0) throw ImportError(line.path, "file name", "holds no line number");
    const auto [it, fresh] = by_number.emplace(line.number, line);
    if (!fresh) throw ImportError(line.path, "file name", "line number " + std::to_string(line.number) + " is also " + it->second.path);
  }
  if (by_number.empty()) throw ImportError(folder, "--grid", std::string("no ") + formatName(format) + " line files" +
                                                                  (format == Format::kIpr ? " of channel" + suffix : ""));
  std::vector<GridLine> lines;
  for (auto& [number, line] : by_number) {
    line.index = static_cast<int>(number - by_number.begin()->first);
    lines.push_back(line);
  }
  return lines;
}

std::set<int> parseLineSet(const std::string& spec) {
  std::set<int> out;
  size_t b = 0;
  while (b <= spec.size()) {
    const size_t e = std::min(spec.find(',', b), spec.size());
    const std::string piece = spec.substr(b, e - b);
    const char* p = piece.c_str();
    // A number: digits only (no sign, no junk after it).
    const auto number = [&p, &piece](long* v) {
      if (!std::isdigit(static_cast<unsigned char>(*p))) throw std::invalid_argument("'" + piece + "' is not a line number or range A-B[/S]");
      char* end = nullptr;
      *v = std::strtol(p, &end, 10);
      p = end;
    };
    long lo = 0, hi = 0, step = 1;
    number(&lo);
    hi = lo;
    if (*p == '-') ++p, number(&hi);
    if (*p == '/' && hi != lo) ++p, number(&step);
    if (*p != '\0' || hi < lo || step < 1 || hi > 100000)
      throw std::invalid_argument("'" + piece + "' is not a line number or range A-B[/S] with A <= B, S >= 1");
    for (long k = lo; k <= hi; k += step) out.insert(static_cast<int>(k));
    b = e + 1;
  }
  return out;
}

ImportOptions lineOptions(const ImportOptions& base, const GridOptions& grid, const GridLine& line,
                          const std::string& folder) {
  ImportOptions o = base;
  if (grid.line_spacing_m > 0.0) {  // line k: k x spacing to the left of the direction of travel
    const Direction d = azimuthDirection(base.line_azimuth_deg);
    const double offset = grid.line_spacing_m * line.index;
    o.line_geometry = true;
    o.line_origin_e = base.line_origin_e - offset * d.north;  // left of travel: (east, north) turned +90 deg
    o.line_origin_n = base.line_origin_n + offset * d.east;
  }
  const size_t at = o.positions_file.find("{stem}");
  if (at != std::string::npos) {
    o.positions_file.replace(at, 6, line.stem);
    if (o.positions_file.front() != '/') o.positions_file = folder + "/" + o.positions_file;
  }
  o.reversed = base.reversed || grid.reversed.count(line.index) > 0;
  return o;
}

}  // namespace edenet::io
