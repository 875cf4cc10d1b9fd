// import_gpr --odometry-from-positions: the travelled distance along the metric positions,
// so a survey line without an odometer can run the localizer's distance resampling.
#include <gtest/gtest.h>

#include <string>

#include "edenet_localization/io/dzt.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/recording.hpp"
#include "io_test_support.hpp"

using namespace edenet::io;

namespace {

GprRecording line(PositionKind kind, const std::vector<std::pair<double, double>>& xy, size_t invalid = 99) {
  GprRecording rec;
  rec.position_kind = kind;
  for (size_t i = 0; i < xy.size(); ++i) {
    edenet::Sweep s;
    s.stamp = 10.0 + i;
    rec.sweeps.push_back(s);
    TracePosition p;
    p.valid = i != invalid;
    p.x = xy[i].first;
    p.y = xy[i].second;
    rec.positions.push_back(p);
  }
  return rec;
}

std::string error(GprRecording rec) {
  try {
    odometryFromPositions(&rec, "line.dzt");
  } catch (const ImportError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OdometryFromPositions, DistanceAlongTheValidPositionsAtTheirTraces) {
  GprRecording rec = line(PositionKind::kLocal, {{0, 0}, {3, 4}, {50, 50}, {3, 10}}, 2);
  odometryFromPositions(&rec, "line.dzt");
  ASSERT_EQ(rec.odometry.size(), 3u);  // the invalid trace gets none
  EXPECT_DOUBLE_EQ(rec.odometry[0].stamp, 10.0);
  EXPECT_DOUBLE_EQ(rec.odometry[0].distance_m, 0.0);
  EXPECT_DOUBLE_EQ(rec.odometry[1].distance_m, 5.0);
  EXPECT_DOUBLE_EQ(rec.odometry[2].stamp, 13.0);
  EXPECT_DOUBLE_EQ(rec.odometry[2].distance_m, 11.0);  // 5 + |(3,10) - (3,4)|
}

TEST(OdometryFromPositions, RefusesWhatCannotGiveADistanceNamingTheFile) {
  EXPECT_NE(error(line(PositionKind::kGeodetic, {{47, 8}, {47.1, 8}})).find("line.dzt"), std::string::npos);
  EXPECT_NE(error(line(PositionKind::kGeodetic, {{47, 8}, {47.1, 8}})).find("metric"), std::string::npos);
  EXPECT_NE(error(line(PositionKind::kNone, {})).find("none"), std::string::npos);
  EXPECT_NE(error(line(PositionKind::kLocal, {{0, 0}, {1, 1}}, 1)).find("at least two"), std::string::npos);
  GprRecording has = line(PositionKind::kLocal, {{0, 0}, {1, 0}});
  has.odometry.push_back({10.0, 0.0});
  EXPECT_NE(error(has).find("has its own"), std::string::npos);
}

TEST(OdometryFromPositions, RealDistanceTriggeredDuneLine) {
  IOTEST_REQUIRE_REAL(real);
  ImportOptions opt;
  opt.positions_file = real + "/NSGeophysics_GPRPy/GSSI/FILE____032.txt";
  GprRecording rec = readDzt(real + "/NSGeophysics_GPRPy/GSSI/FILE____032.DZT", opt);
  odometryFromPositions(&rec, "FILE____032.DZT");
  ASSERT_EQ(rec.odometry.size(), 1040u);
  EXPECT_NEAR(rec.odometry.back().distance_m, 20.78, 1e-9);  // 50 scans/m along local x
}
