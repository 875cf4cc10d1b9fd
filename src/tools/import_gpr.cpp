// import_gpr: a vendor GPR file (DZT, DT1, RD3/RD7, CMU-GPR CSV, GROUNDED .npy) -> a bag
// of GprScan (+ NavSatFix / PoseStamped / Odometry). Usage: import_gpr --help.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "bag_io.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/importer.hpp"

namespace {
const char kUsage[] =
    "usage: import_gpr [--format dzt|dt1|rd3|rd7|cmu|grounded] --out FILE.bag [options] INPUT\n"
    "  INPUT                  .DZT, .DT1 (needs .HD), .rd3/.rd7 (needs .rad), a CMU-GPR sequence\n"
    "                         folder (or its gpr_meas.csv), or a GROUNDED run.npy\n"
    "  --format NAME          default: from INPUT's extension\n"
    "  --out FILE             the bag to write (written atomically)\n"
    "  --frame-id ID          GprScan frame (default gpr_array)\n"
    "  --start-time SEC       epoch seconds of trace 0 (default: the file's date, else 1)\n"
    "  --trace-rate HZ        override the trace rate (stamps = start + i / HZ)\n"
    "  --sample-interval-ns NS  override / give the sample interval (required: cmu, grounded)\n"
    "  --channel-spacing M    override / give the channel spacing (multi-channel DZT)\n"
    "  --speed M/S            distance-triggered data without a clock (default 1)\n"
    "  --positions FILE       DT1: E,N,Z points or one row per trace; DZT: distance,elevation\n"
    "                         rows; GROUNDED: the [N,C,2] UTM .npy\n"
    "  --no-positions         write scans only\n"
    "  --odometry-from-positions  write odometry: the distance along the (metric) positions,\n"
    "                         for lines without an odometer (the localizer's distance mode)\n"
    "  --keep-header-samples  DZT: keep samples 0-1 (trace number, mark word) as recorded\n";

double number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') throw std::invalid_argument(flag + ": '" + text + "' is not a number");
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  edenet::io::ImportOptions opt;
  std::string format, out, input, frame_id = "gpr_array";
  bool odometry_from_positions = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> const char* {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--format") format = value();
      else if (a == "--out") out = value();
      else if (a == "--frame-id") frame_id = value();
      else if (a == "--start-time") opt.start_time = number(a, value());
      else if (a == "--trace-rate") opt.trace_rate_hz = number(a, value());
      else if (a == "--sample-interval-ns") opt.sample_interval_ns = number(a, value());
      else if (a == "--channel-spacing") opt.channel_spacing_m = number(a, value());
      else if (a == "--speed") opt.speed_mps = number(a, value());
      else if (a == "--positions") opt.positions_file = value();
      else if (a == "--no-positions") opt.no_positions = true;
      else if (a == "--odometry-from-positions") odometry_from_positions = true;
      else if (a == "--keep-header-samples") opt.keep_header_samples = true;
      else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
      else if (input.empty()) input = a;
      else throw std::invalid_argument("more than one INPUT ('" + input + "', '" + a + "')");
    }
    if (input.empty() || out.empty()) throw std::invalid_argument("INPUT and --out are required");
    if (std::isfinite(opt.trace_rate_hz) && !(opt.trace_rate_hz > 0.0)) throw std::invalid_argument("--trace-rate must be > 0");
    if (!(opt.speed_mps > 0.0)) throw std::invalid_argument("--speed must be > 0");
    if (std::isfinite(opt.start_time) && !(opt.start_time >= 1e-3)) throw std::invalid_argument("--start-time must be > 0");
  } catch (const std::invalid_argument& e) {
    std::cerr << "import_gpr: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    const edenet::io::Format f = format.empty() ? edenet::io::detectFormat(input) : edenet::io::parseFormat(format);
    edenet::io::GprRecording rec = edenet::io::importRecording(f, input, opt);
    if (odometry_from_positions) edenet::io::odometryFromPositions(&rec, input);
    edenet_tools::writeRecordingBag(out, rec, frame_id);
    const edenet::Sweep& s0 = rec.sweeps.front();
    std::printf("%s: %zu traces x %d channel(s) x %d samples, %.6g ns/sample, %.3f..%.3f s; %zu of %zu positions (%s, %s)"
                "; %zu odometry samples\n",
                out.c_str(), rec.sweeps.size(), s0.channels, s0.samples, s0.sample_interval_ns, s0.stamp,
                rec.sweeps.back().stamp, rec.validPositions(), rec.positions.size(),
                edenet::io::positionKindName(rec.position_kind), rec.crs.empty() ? "-" : rec.crs.c_str(),
                rec.odometry.size());
    return 0;
  } catch (const std::exception& e) {  // ImportError names file, field, fault
    std::cerr << "import_gpr: " << e.what() << " (nothing written to " << out << ")\n";
    return 1;
  }
}
