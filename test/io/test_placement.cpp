// Where the traces are (placement.hpp): positions tables in every header order, the line
// geometry, --reversed and --crs, with known answers; the reader's metadata survives.
#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/io/placement.hpp"
#include "format_writers.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
// A wheel-triggered DZT line of `n` scans at 10 scans/m (trace i at 0.1 i m), with a mark.
std::string dztLine(const TempDir& dir, int n = 5) {
  edenet::test::DztSpec spec;
  spec.sps = 0.f;
  spec.spm = 10.f;
  for (int i = 0; i < n; ++i) {
    spec.scans.push_back(std::vector<uint32_t>(8, 32768u + i));
    spec.scans[i][1] = i == 2 ? 1 : 0;  // sample 1 is the mark word: scan 2 has a mark
  }
  edenet::test::writeBytes(dir.file("line.DZT"), edenet::test::dztBytes(spec));
  return dir.file("line.DZT");
}

GprRecording placed(const std::string& data, const ImportOptions& opt) { return importRecording(detectFormat(data), data, opt); }

std::string faultField(const std::string& data, const ImportOptions& opt) {
  try {
    placed(data, opt);
  } catch (const ImportError& e) {
    return e.field();
  }
  return "(no error)";
}
}  // namespace

TEST(PositionsTable, EveryHeaderOrderGivesTheSamePositions) {
  TempDir dir;
  const std::string dzt = dztLine(dir);
  // Trace i at E = 100 + i, N = 200 - 2 i, Z = 5 + 0.5 i, in different column orders.
  const char* tables[] = {
      "E,N,Z\n100,200,5\n101,198,5.5\n102,196,6\n103,194,6.5\n104,192,7\n",
      "N,E,Z\n200,100,5\n198,101,5.5\n196,102,6\n194,103,6.5\n192,104,7\n",
      "Z N E\n5 200 100\n5.5 198 101\n6 196 102\n6.5 194 103\n7 192 104\n",
      "easting;northing;elevation\n100;200;5\n101;198;5.5\n102;196;6\n103;194;6.5\n104;192;7\n",
      "trace,E,N,Z\n0,100,200,5\n4,104,192,7\n",             // by trace number, interpolated
      "distance,N,E,Z\n0,200,100,5\n0.4,192,104,7\n",         // by distance along the line (0.1 m / trace)
  };
  for (const char* text : tables) {
    edenet::test::writeText(dir.file("pos.txt"), text);
    ImportOptions opt;
    opt.positions_file = dir.file("pos.txt");
    const GprRecording rec = placed(dzt, opt);
    ASSERT_EQ(rec.positions.size(), 5u) << text;
    ASSERT_EQ(rec.position_kind, PositionKind::kProjected) << text;
    for (int i = 0; i < 5; ++i) {
      EXPECT_NEAR(rec.positions[i].x, 100.0 + i, 1e-9) << text;
      EXPECT_NEAR(rec.positions[i].y, 200.0 - 2 * i, 1e-9) << text;
      EXPECT_NEAR(rec.positions[i].z, 5.0 + 0.5 * i, 1e-9) << text;
      EXPECT_NEAR(rec.positions[i].yaw, std::atan2(-2.0, 1.0), 1e-9) << text;
    }
    // The DZT's own metadata is kept.
    EXPECT_EQ(rec.metadata.at("format"), "dzt");
    EXPECT_EQ(rec.metadata.at("mark_traces"), "2");
    EXPECT_EQ(rec.metadata.at("positions_source"), dir.file("pos.txt"));
  }
}

TEST(PositionsTable, LocalXyAndElevationOnlyProfiles) {
  TempDir dir;
  const std::string dzt = dztLine(dir);
  ImportOptions opt;
  opt.positions_file = dir.file("pos.txt");
  edenet::test::writeText(dir.file("pos.txt"), "x y z\n0 1 0\n1 1 0\n2 1 0\n3 1 0\n4 1 0\n");
  GprRecording rec = placed(dzt, opt);
  EXPECT_EQ(rec.position_kind, PositionKind::kLocal);
  EXPECT_EQ(rec.crs, "local");
  EXPECT_DOUBLE_EQ(rec.positions[3].x, 3.0);
  EXPECT_DOUBLE_EQ(rec.positions[3].y, 1.0);
  // distance,elevation (headerless: GPRPy's profile): x = distance, only inside the profile.
  edenet::test::writeText(dir.file("pos.txt"), "0.1 10\n0.3 12\n");
  rec = placed(dzt, opt);
  EXPECT_FALSE(rec.positions[0].valid);
  EXPECT_DOUBLE_EQ(rec.positions[2].x, 0.2);
  EXPECT_DOUBLE_EQ(rec.positions[2].z, 11.0);
  EXPECT_FALSE(rec.positions[4].valid);
  // ... on a line geometry: x, y from the line, z from the profile.
  opt.line_geometry = true;
  opt.line_origin_e = 10.0, opt.line_origin_n = 20.0, opt.line_azimuth_deg = 0.0;  // due north
  rec = placed(dzt, opt);
  EXPECT_DOUBLE_EQ(rec.positions[2].x, 10.0);
  EXPECT_NEAR(rec.positions[2].y, 20.2, 1e-12);
  EXPECT_DOUBLE_EQ(rec.positions[2].z, 11.0);
}

TEST(PositionsTable, FaultsNameTheLineOrColumn) {
  TempDir dir;
  const std::string dzt = dztLine(dir);
  ImportOptions opt;
  opt.positions_file = dir.file("pos.txt");
  const std::pair<const char*, const char*> cases[] = {
      {"E,N,Q\n1,2,3\n", "header column 'Q'"},
      {"E,E,Z\n1,2,3\n", "header column 2"},
      {"E,Z\n1,2\n", "header"},                         // E without N
      {"E,N,x,y\n1,2,3,4\n", "header"},                 // mixed pairs
      {"trace,E,N\n0,1,1\n0,2,2\n", "line 3"},         // trace numbers do not increase
      {"E,N,Z\n1,2,3\n4,5\n", "line 3"},                // short row
      {"E,N,Z\n1,2,3\n4,5,6\n7,8,9\n", "(no error)"},   // 3 sparse points along the line
      {"distance,Z\n0,1\n0.2,2\n0.1,3\n", "line 4"},
      {"1 2 3 4\n", "header"},                          // 4 unnamed columns
      {"Z\n1\n2\n", "rows"},                            // elevation only, not one row per trace
  };
  for (const auto& [text, field] : cases) {
    edenet::test::writeText(dir.file("pos.txt"), text);
    EXPECT_EQ(faultField(dzt, opt), field) << text;
  }
}

TEST(LineGeometry, KnownPositionsFromOriginAzimuthAndSpacing) {
  TempDir dir;
  const std::string dzt = dztLine(dir);
  ImportOptions opt;
  opt.line_geometry = true;
  opt.line_origin_e = 0.0, opt.line_origin_n = 0.4, opt.line_azimuth_deg = 90.0;
  opt.trace_spacing_m = 0.05;
  GprRecording rec = placed(dzt, opt);
  ASSERT_EQ(rec.position_kind, PositionKind::kLocal);
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(rec.positions[i].x, 0.05 * i);
    EXPECT_DOUBLE_EQ(rec.positions[i].y, 0.4);  // exactly: azimuth 90 is +x
    EXPECT_DOUBLE_EQ(rec.positions[i].yaw, 0.0);
  }
  // Without --trace-spacing the file's distances (10 scans/m); azimuth 30 deg east of north.
  opt.trace_spacing_m = std::nan("");
  opt.line_azimuth_deg = 30.0;
  rec = placed(dzt, opt);
  EXPECT_NEAR(rec.positions[4].x, 0.4 * 0.5, 1e-12);
  EXPECT_NEAR(rec.positions[4].y, 0.4 + 0.4 * std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(rec.positions[4].yaw, M_PI / 3.0, 1e-12);  // ENU yaw 60 deg
  // Reversed: trace 0 at the far end, the last trace at the origin.
  opt.reversed = true;
  opt.line_azimuth_deg = 90.0;
  opt.trace_spacing_m = 0.5;
  rec = placed(dzt, opt);
  EXPECT_DOUBLE_EQ(rec.positions[0].x, 2.0);
  EXPECT_DOUBLE_EQ(rec.positions[4].x, 0.0);
  EXPECT_NEAR(rec.positions[2].yaw, M_PI, 1e-12);
  // ... or from a far end the survey gives (zig-zag lines all start at one edge).
  opt.line_length_m = 3.0;
  rec = placed(dzt, opt);
  EXPECT_DOUBLE_EQ(rec.positions[0].x, 3.0);
  EXPECT_DOUBLE_EQ(rec.positions[4].x, 1.0);
  opt.line_length_m = -1.0;
  EXPECT_EQ(faultField(dzt, opt), "--line-length");
  EXPECT_EQ(azimuthDirection(180.0).north, -1.0);
  EXPECT_EQ(azimuthDirection(-90.0).east, -1.0);
}

TEST(LineGeometry, ReversedTableRowsAndCrsNames) {
  TempDir dir;
  const std::string dzt = dztLine(dir);
  edenet::test::writeText(dir.file("pos.txt"), "N,E,Z\n0,-0.5,1\n0,-0.25,1\n0,0,1\n0,0.25,1\n0,0.5,1\n");
  ImportOptions opt;
  opt.positions_file = dir.file("pos.txt");
  opt.reversed = true;  // the traces run against the rows: trace 0 takes the last row
  opt.crs = "UTM 32N";
  GprRecording rec = placed(dzt, opt);
  EXPECT_DOUBLE_EQ(rec.positions[0].x, 0.5);
  EXPECT_DOUBLE_EQ(rec.positions[4].x, -0.5);
  EXPECT_EQ(rec.crs, "UTM");
  EXPECT_EQ(rec.metadata.at("utm_zone"), "32N");
  EXPECT_EQ(rec.metadata.at("format"), "dzt");
  opt.crs = "local";
  EXPECT_EQ(placed(dzt, opt).position_kind, PositionKind::kLocal);
  opt.crs = "UTM 61N";
  EXPECT_EQ(faultField(dzt, opt), "--crs");
  int zone = 0;
  bool north = false;
  EXPECT_TRUE(parseUtmCrs("utm33s", "x", &zone, &north));
  EXPECT_EQ(zone, 33);
  EXPECT_FALSE(north);
  EXPECT_FALSE(parseUtmCrs("EPSG:2056", "x", &zone, &north));
}

TEST(LineGeometry, ConflictsAndMissingDistancesAreRefused) {
  TempDir dir;
  const std::string dzt = dztLine(dir);
  edenet::test::writeText(dir.file("pos.txt"), "E,N\n0,0\n1,0\n2,0\n3,0\n4,0\n");
  ImportOptions opt;
  opt.positions_file = dir.file("pos.txt");
  opt.line_geometry = true;
  EXPECT_EQ(faultField(dzt, opt), "--line-origin/--line-azimuth");  // two horizontal sources
  opt = ImportOptions{};
  opt.no_positions = true;
  opt.positions_file = dir.file("pos.txt");
  EXPECT_EQ(faultField(dzt, opt), "--no-positions");
  opt = ImportOptions{};
  opt.reversed = true;
  EXPECT_EQ(faultField(dzt, opt), "--reversed");
  opt = ImportOptions{};
  opt.trace_spacing_m = 1e9;
  EXPECT_EQ(faultField(dzt, opt), "--trace-spacing");
  // A time-triggered file has no distances: the line needs --trace-spacing.
  edenet::test::DztSpec timed;
  for (int i = 0; i < 3; ++i) timed.scans.push_back(std::vector<uint32_t>(8, 32768u));
  edenet::test::writeBytes(dir.file("timed.DZT"), edenet::test::dztBytes(timed));
  opt = ImportOptions{};
  opt.line_geometry = true;
  EXPECT_EQ(faultField(dir.file("timed.DZT"), opt), "--trace-spacing");
  opt.trace_spacing_m = 0.25;
  EXPECT_DOUBLE_EQ(placed(dir.file("timed.DZT"), opt).positions[2].x, 0.5);
}

TEST(Placement, PositionsTableWorksForEveryFormat) {
  // MALA and CMU: a table replaces the .cor / ts_meas.csv positions (formerly refused).
  TempDir dir;
  std::vector<uint8_t> b;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 4; ++k) edenet::test::put<int16_t>(&b, b.size(), static_cast<int16_t>(i + k));
  edenet::test::writeBytes(dir.file("m.rd3"), b);
  edenet::test::writeText(dir.file("m.rad"), "SAMPLES:4\nFREQUENCY:1000.0\nTIME INTERVAL: 0.5\n");
  edenet::test::writeText(dir.file("pos.txt"), "trace,x,y\n0,0,0\n2,1,0\n");
  ImportOptions opt;
  opt.positions_file = dir.file("pos.txt");
  const GprRecording rec = placed(dir.file("m.rd3"), opt);
  EXPECT_DOUBLE_EQ(rec.positions[1].x, 0.5);
  EXPECT_EQ(rec.position_kind, PositionKind::kLocal);
  opt.channel = 1;  // --channel is ImpulseRadar's
  EXPECT_EQ(faultField(dir.file("m.rd3"), opt), "--channel");
}
