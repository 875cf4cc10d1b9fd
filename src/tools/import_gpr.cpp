// import_gpr: a vendor GPR file (DZT, DT1, RD3/RD7, ImpulseRadar, CMU-GPR CSV, GROUNDED
// .npy) -> a bag of GprScan (+ NavSatFix / PoseStamped / Odometry); or a whole grid folder
// of parallel lines -> one bag per line in one local frame. Usage: import_gpr --help.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/offline/gpr_import.hpp"
#include "edenet_localization/offline/tool_options.hpp"

namespace {
namespace io = edenet::io;
using edenet::offline::importFile;
using edenet::offline::importGrid;
namespace po = boost::program_options;

// INPUT: every kind of recording the importers read.
const char kInput[] =
    ".DZT, .DT1 (needs .HD), .rd3/.rd7 (needs .rad), .iprh/.iprb (ImpulseRadar pair), a CMU-GPR sequence "
    "folder (or its gpr_meas.csv), a GROUNDED run.npy";

double number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw std::invalid_argument(flag + ": '" + text + "' is not a number");
  return v;
}

edenet::offline::ImportRequest parse(int argc, char** argv) {
  edenet::offline::ImportRequest a;
  io::ImportOptions& opt = a.opt;
  int channel = opt.channel;
  std::string origin, reversed_lines;
  edenet::offline::ToolOptions options(
      "import_gpr", "[--format NAME] --out FILE.bag [options] INPUT\n       import_gpr [--format NAME] --grid FOLDER --out DIR [--line-spacing M] [options]",
      "a vendor GPR file -> a bag of GprScan (+ positions, odometry); a grid folder -> one bag per line, one frame");
  options.positional("INPUT", &a.input, kInput, false);
  options.add()
      ("format", po::value(&a.format)->value_name("NAME"), "dzt|dt1|rd3|rd7|ipr|cmu|grounded (default: from the extension)")
      ("out", po::value(&a.out)->value_name("FILE|DIR"), "the bag (or, with --grid, the new folder of bags) to write, atomically")
      ("frame-id", edenet::offline::withDefault(&a.frame_id, "ID"), "GprScan frame")
      ("start-time", po::value(&opt.start_time)->value_name("SEC"), "epoch seconds of trace 0 (default: the file's date, else 1)")
      ("trace-rate", po::value(&opt.trace_rate_hz)->value_name("HZ"), "override the trace rate (stamps = start + i / HZ)")
      ("sample-interval-ns", po::value(&opt.sample_interval_ns)->value_name("NS"),
       "override / give the sample interval (required: cmu, grounded)")
      ("channel-spacing", po::value(&opt.channel_spacing_m)->value_name("M"), "override / give the channel spacing (multi-channel DZT)")
      ("channel", po::value(&channel)->value_name("K"), "ImpulseRadar: the channel file pair <name>_K, 0..15 (default: the one named)")
      ("speed", edenet::offline::withDefault(&opt.speed_mps, "M/S"), "distance-triggered data without a clock: the speed")
      ("keep-header-samples", po::bool_switch(&opt.keep_header_samples), "DZT: keep samples 0-1 (trace number, mark word) as recorded");
  options.group("Positions (they replace the file's own; docs/importers.md, Positions)")
      ("positions", po::value(&opt.positions_file)->value_name("FILE"),
       "a positions table: a header line naming the columns (E,N,Z / N,E,Z / x,y,z / distance,elevation / "
       "trace,E,N ...), one row per trace or rows keyed by trace or distance; GROUNDED: also the [N,C,2] UTM .npy. "
       "With --grid: a name with {stem}, e.g. topo_{stem}.txt")
      ("line-origin", po::value(&origin)->value_name("E,N"), "a straight line from E,N (m, default 0,0) ...")
      ("line-azimuth", po::value(&opt.line_azimuth_deg)->value_name("DEG"),
       "... heading DEG clockwise from grid north (default 90: along +x) ...")
      ("trace-spacing", po::value(&opt.trace_spacing_m)->value_name("M"),
       "... trace i at i x M along it (default: the file's trace distances)")
      ("reversed", po::bool_switch(&opt.reversed), "the traces run against the positions / the line (from the far end)")
      ("line-length", po::value(&opt.line_length_m)->value_name("M"),
       "reversed: the far end is M along the line (default: the line's own extent)")
      ("crs", po::value(&opt.crs)->value_name("NAME"),
       "CRS of the positions: local, 'UTM 32N', EPSG:2056, ... (E,N tables: projected by default; x,y tables and lines: local)")
      ("no-positions", po::bool_switch(&opt.no_positions), "write scans only")
      ("odometry-from-positions", po::bool_switch(&a.odometry_from_positions),
       "write odometry: the distance along the (metric) positions, for lines without an odometer (the localizer's distance mode)");
  options.group("Grids (docs/importers.md, Grids): line k = the number in a file's name - the lowest one")
      ("grid", po::value(&a.grid)->value_name("FOLDER"), "every line file of FOLDER -> DIR/<stem>.bag, DIR/lines.csv")
      ("line-spacing", edenet::offline::withDefault(&a.grid_opt.line_spacing_m, "M"),
       "line k starts k x M to the left of line 0 (the line geometry above)")
      ("reversed-lines", po::value(&reversed_lines)->value_name("SET"),
       "lines recorded the other way, e.g. 1-19/2,10,12 (A-B every S-th: A-B/S)");
  const po::variables_map given = options.parse(argc, argv);
  try {
    if (given.count("channel")) {
      if (!(channel >= 0 && channel <= 15)) throw std::invalid_argument("--channel must be 0..15");
      opt.channel = channel;
    }
    if (!origin.empty()) {
      const size_t comma = origin.find(',');
      if (comma == std::string::npos) throw std::invalid_argument("--line-origin: '" + origin + "' is not E,N");
      opt.line_origin_e = number("--line-origin", origin.substr(0, comma));
      opt.line_origin_n = number("--line-origin", origin.substr(comma + 1));
    }
    if (!reversed_lines.empty()) a.grid_opt.reversed = io::parseLineSet(reversed_lines);
    opt.line_geometry = given.count("line-origin") > 0 || given.count("line-azimuth") > 0;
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
  } catch (const std::invalid_argument& e) {
    options.fail(e.what());
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const edenet::offline::ImportRequest a = parse(argc, argv);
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
