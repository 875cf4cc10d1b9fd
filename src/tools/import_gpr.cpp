// import_gpr: a vendor GPR file (DZT, DT1, RD3/RD7, ImpulseRadar, CMU-GPR CSV, GROUNDED
// .npy) -> a bag of GprScan (+ NavSatFix / PoseStamped / Odometry); or a whole grid folder
// of parallel lines -> one bag per line in one local frame. Usage: import_gpr --help.
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/offline/gpr_import.hpp"

namespace {
namespace io = edenet::io;
using edenet::offline::importFile;
using edenet::offline::importGrid;

const char kUsage[] =
    "usage: import_gpr [--format NAME] --out FILE.bag [options] INPUT\n"
    "       import_gpr [--format NAME] --grid FOLDER --out DIR [--line-spacing M] [options]\n"
    "  INPUT                  .DZT, .DT1 (needs .HD), .rd3/.rd7 (needs .rad), .iprh/.iprb (ImpulseRadar\n"
    "                         pair), a CMU-GPR sequence folder (or its gpr_meas.csv), a GROUNDED run.npy\n"
    "  --format NAME          dzt|dt1|rd3|rd7|ipr|cmu|grounded (default: from the extension)\n"
    "  --out FILE|DIR         the bag (or, with --grid, the new folder of bags) to write, atomically\n"
    "  --frame-id ID          GprScan frame (default gpr_array)\n"
    "  --start-time SEC       epoch seconds of trace 0 (default: the file's date, else 1)\n"
    "  --trace-rate HZ        override the trace rate (stamps = start + i / HZ)\n"
    "  --sample-interval-ns NS  override / give the sample interval (required: cmu, grounded)\n"
    "  --channel-spacing M    override / give the channel spacing (multi-channel DZT)\n"
    "  --channel K            ImpulseRadar: the channel file pair <name>_K (default: the one named)\n"
    "  --speed M/S            distance-triggered data without a clock (default 1)\n"
    "positions (they replace the file's own; docs/importers.md, Positions):\n"
    "  --positions FILE       a positions table: a header line naming the columns (E,N,Z / N,E,Z /\n"
    "                         x,y,z / distance,elevation / trace,E,N ...), one row per trace or rows\n"
    "                         keyed by trace or distance; GROUNDED: also the [N,C,2] UTM .npy.\n"
    "                         With --grid: a name with {stem}, e.g. topo_{stem}.txt\n"
    "  --line-origin E,N      a straight line from E,N (m, default 0,0) ...\n"
    "  --line-azimuth DEG     ... heading DEG clockwise from grid north (default 90: along +x) ...\n"
    "  --trace-spacing M      ... trace i at i x M along it (default: the file's trace distances)\n"
    "  --reversed             the traces run against the positions / the line (from the far end)\n"
    "  --line-length M        reversed: the far end is M along the line (default: the line's own extent)\n"
    "  --crs NAME             CRS of the positions: local, 'UTM 32N', EPSG:2056, ... (E,N tables:\n"
    "                         projected by default; x,y tables and lines: local)\n"
    "  --no-positions         write scans only\n"
    "  --odometry-from-positions  write odometry: the distance along the (metric) positions,\n"
    "                         for lines without an odometer (the localizer's distance mode)\n"
    "  --keep-header-samples  DZT: keep samples 0-1 (trace number, mark word) as recorded\n"
    "grids (docs/importers.md, Grids): line k = the number in a file's name - the lowest one\n"
    "  --grid FOLDER          every line file of FOLDER -> DIR/<stem>.bag, DIR/lines.csv\n"
    "  --line-spacing M       line k starts k x M to the left of line 0 (the line geometry above)\n"
    "  --reversed-lines SET   lines recorded the other way, e.g. 1-19/2,10,12 (A-B every S-th: A-B/S)\n";


double number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw std::invalid_argument(flag + ": '" + text + "' is not a number");
  return v;
}

edenet::offline::ImportRequest parse(int argc, char** argv) {
  edenet::offline::ImportRequest a;
  io::ImportOptions& opt = a.opt;
  bool origin = false, azimuth = false;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(f + " needs a value");
      return argv[++i];
    };
    if (f == "--format") a.format = value();
    else if (f == "--out") a.out = value();
    else if (f == "--frame-id") a.frame_id = value();
    else if (f == "--start-time") opt.start_time = number(f, value());
    else if (f == "--trace-rate") opt.trace_rate_hz = number(f, value());
    else if (f == "--sample-interval-ns") opt.sample_interval_ns = number(f, value());
    else if (f == "--channel-spacing") opt.channel_spacing_m = number(f, value());
    else if (f == "--channel") {
      const double k = number(f, value());
      if (!(k >= 0.0 && k <= 15.0) || k != std::floor(k)) throw std::invalid_argument("--channel must be 0..15");
      opt.channel = static_cast<int>(k);
    }
    else if (f == "--speed") opt.speed_mps = number(f, value());
    else if (f == "--positions") opt.positions_file = value();
    else if (f == "--crs") opt.crs = value();
    else if (f == "--line-origin") {
      const std::string v = value();
      const size_t comma = v.find(',');
      if (comma == std::string::npos) throw std::invalid_argument("--line-origin: '" + v + "' is not E,N");
      opt.line_origin_e = number(f, v.substr(0, comma));
      opt.line_origin_n = number(f, v.substr(comma + 1));
      origin = true;
    } else if (f == "--line-azimuth") opt.line_azimuth_deg = number(f, value()), azimuth = true;
    else if (f == "--trace-spacing") opt.trace_spacing_m = number(f, value());
    else if (f == "--reversed") opt.reversed = true;
    else if (f == "--line-length") opt.line_length_m = number(f, value());
    else if (f == "--no-positions") opt.no_positions = true;
    else if (f == "--odometry-from-positions") a.odometry_from_positions = true;
    else if (f == "--keep-header-samples") opt.keep_header_samples = true;
    else if (f == "--grid") a.grid = value();
    else if (f == "--line-spacing") a.grid_opt.line_spacing_m = number(f, value());
    else if (f == "--reversed-lines") a.grid_opt.reversed = io::parseLineSet(value());
    else if (!f.empty() && f[0] == '-') throw std::invalid_argument("unknown option " + f);
    else if (a.input.empty()) a.input = f;
    else throw std::invalid_argument("more than one INPUT ('" + a.input + "', '" + f + "')");
  }
  opt.line_geometry = origin || azimuth;
  if (a.out.empty() || a.input.empty() == a.grid.empty()) throw std::invalid_argument("--out and one of INPUT or --grid FOLDER are required");
  if (std::isfinite(opt.trace_rate_hz) && !(opt.trace_rate_hz > 0.0)) throw std::invalid_argument("--trace-rate must be > 0");
  if (!(opt.speed_mps > 0.0) || !std::isfinite(opt.speed_mps)) throw std::invalid_argument("--speed must be > 0");
  if (std::isfinite(opt.start_time) && !(opt.start_time >= 1e-3)) throw std::invalid_argument("--start-time must be > 0");
  if (!std::isnan(opt.line_length_m) && !opt.reversed && a.grid_opt.reversed.empty())
    throw std::invalid_argument("--line-length is where reversed lines start: it needs --reversed or --reversed-lines");
  const bool grid_flags = a.grid_opt.line_spacing_m != 0.0 || !a.grid_opt.reversed.empty();
  if (a.grid.empty() && grid_flags) throw std::invalid_argument("--line-spacing and --reversed-lines need --grid");
  if (!(a.grid_opt.line_spacing_m >= 0.0 && a.grid_opt.line_spacing_m <= 1000.0)) throw std::invalid_argument("--line-spacing must be in [0, 1000] m");
  if (!a.grid.empty() && !opt.positions_file.empty() && opt.positions_file.find("{stem}") == std::string::npos)
    throw std::invalid_argument("--grid: --positions must name each line's own file with {stem}, e.g. topo_{stem}.txt");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") return std::cout << kUsage, 0;
  edenet::offline::ImportRequest a;
  try {
    a = parse(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::cerr << "import_gpr: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    if (!a.grid.empty()) {
      importGrid(a);
      return 0;
    }
    importFile(a);
    return 0;
  } catch (const std::exception& e) {  // ImportError names file, field, fault
    std::cerr << "import_gpr: " << e.what() << " (nothing written to " << a.out << ")\n";
    return 1;
  }
}
