// The ROS side: recordings through real bag files, and the two command-line tools
// (exit codes, atomic output, what lands on which topic).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>

#include "edenet_localization/offline/recording_bag.hpp"
#include "edenet_localization/io/dzt.hpp"
#include "edenet_localization/io/npy.hpp"
#include "io_test_support.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
GprRecording sample(PositionKind kind, const std::string& crs) {
  GprRecording rec;
  for (int i = 0; i < 5; ++i) {
    edenet::Sweep s;
    s.stamp = 1600000000.0 + i * 0.25;
    s.channels = 3;
    s.samples = 4;
    s.sample_interval_ns = 0.1;
    s.channel_spacing_m = 0.15;
    for (int k = 0; k < 12; ++k) s.data.push_back(i * 100.f + k * 0.5f);
    rec.sweeps.push_back(s);
    TracePosition p;
    p.valid = i != 2;
    p.x = 10.0 + i, p.y = 20.0 - i, p.z = 3.0, p.yaw = 0.5, p.fix_status = kFixSbas;
    rec.positions.push_back(p);
  }
  rec.position_kind = kind;
  rec.crs = crs;
  rec.metadata["format"] = "test";
  return rec;
}

int run(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void expectSame(const GprRecording& a, const GprRecording& b, bool compare_yaw) {
  ASSERT_EQ(a.sweeps.size(), b.sweeps.size());
  for (size_t i = 0; i < a.sweeps.size(); ++i) {
    EXPECT_NEAR(a.sweeps[i].stamp, b.sweeps[i].stamp, 1e-9);  // ros::Time has ns resolution
    EXPECT_EQ(a.sweeps[i].data, b.sweeps[i].data);
    EXPECT_EQ(a.sweeps[i].channels, b.sweeps[i].channels);
    EXPECT_DOUBLE_EQ(a.sweeps[i].sample_interval_ns, b.sweeps[i].sample_interval_ns);
    EXPECT_DOUBLE_EQ(a.sweeps[i].channel_spacing_m, b.sweeps[i].channel_spacing_m);
  }
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(a.positions[i].valid, b.positions[i].valid) << i;
    if (!a.positions[i].valid) continue;
    EXPECT_DOUBLE_EQ(a.positions[i].x, b.positions[i].x);
    EXPECT_DOUBLE_EQ(a.positions[i].y, b.positions[i].y);
    if (std::isnan(a.positions[i].z)) {
      EXPECT_TRUE(std::isnan(b.positions[i].z));
    } else {
      EXPECT_DOUBLE_EQ(a.positions[i].z, b.positions[i].z);
    }
    if (compare_yaw) {
      EXPECT_NEAR(a.positions[i].yaw, b.positions[i].yaw, 1e-12);
    }
  }
}
}  // namespace

TEST(BagIo, EveryPositionKindRoundTrips) {
  TempDir dir;
  for (const auto& [kind, crs] : {std::pair{PositionKind::kGeodetic, "WGS84"}, std::pair{PositionKind::kProjected, "UTM"},
                                  std::pair{PositionKind::kLocal, "local"}}) {
    const GprRecording rec = sample(kind, crs);
    const std::string bag = dir.file(std::string(positionKindName(kind)) + ".bag");
    edenet::offline::writeRecordingBag(bag, rec, "gpr_array");
    const GprRecording back = edenet::offline::readRecordingBag(bag);
    EXPECT_EQ(back.position_kind, kind);
    EXPECT_EQ(back.crs, crs);
    EXPECT_EQ(back.metadata.at("format"), "test");
    expectSame(rec, back, kind != PositionKind::kGeodetic);  // NavSatFix carries no heading
    if (kind == PositionKind::kGeodetic) {
      EXPECT_EQ(back.positions[0].fix_status, kFixSbas);
    }
  }
  EXPECT_EQ(edenet::offline::poseFrame(sample(PositionKind::kProjected, "UTM")), "utm");
  EXPECT_EQ(edenet::offline::poseFrame(sample(PositionKind::kLocal, "local")), "map");
}

TEST(ImportTool, RealDztToBagAndBackToArrays) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const std::string dzt = real + "/dlilien_ImpDAR/test_gssi.DZT";
  ASSERT_EQ(run(std::string(IMPORT_GPR_BIN) + " --out " + dir.file("run.bag") + " " + dzt), 0);
  const GprRecording direct = readDzt(dzt, ImportOptions{});
  const GprRecording bag = edenet::offline::readRecordingBag(dir.file("run.bag"));
  EXPECT_EQ(bag.position_kind, PositionKind::kGeodetic);
  EXPECT_EQ(bag.validPositions(), 313u);
  expectSame(direct, bag, false);
  ASSERT_EQ(run(std::string(EXPORT_GPR_BIN) + " " + dir.file("run.bag") + " " + dir.file("arrays")), 0);
  const NpyArray data = NpyArray::load(dir.file("arrays/data.npy"));
  EXPECT_EQ(data.shape(), (std::vector<size_t>{345, 1, 2048}));
  EXPECT_EQ(data.at({100, 0, 1000}), 73216.0);  // numpy value, as in test_real_files
  EXPECT_EQ(NpyArray::load(dir.file("arrays/positions.npy")).at({23, 0}), 1.0);
  // A second export to the same folder is refused and leaves the first intact.
  EXPECT_EQ(run(std::string(EXPORT_GPR_BIN) + " " + dir.file("run.bag") + " " + dir.file("arrays")), 1);
  EXPECT_TRUE(edenet::test::exists(dir.file("arrays/meta.json")));
}

TEST(ImportTool, FailedImportLeavesTargetUntouched) {
  TempDir dir;
  edenet::test::writeBytes(dir.file("bad.DZT"), std::vector<uint8_t>(1000, 0));  // shorter than a header
  EXPECT_EQ(run(std::string(IMPORT_GPR_BIN) + " --out " + dir.file("new.bag") + " " + dir.file("bad.DZT")), 1);
  EXPECT_FALSE(edenet::test::exists(dir.file("new.bag")));
  edenet::test::writeText(dir.file("old.bag"), "previous contents");
  EXPECT_EQ(run(std::string(IMPORT_GPR_BIN) + " --out " + dir.file("old.bag") + " " + dir.file("bad.DZT")), 1);
  const std::vector<uint8_t> old = edenet::test::readBytes(dir.file("old.bag"));
  EXPECT_EQ(std::string(old.begin(), old.end()), "previous contents");
  // No temporary left beside the target either.
  EXPECT_EQ(run("ls " + dir.path() + " | grep -q tmp"), 1);
}

TEST(ImportTool, UsageErrorsAndFormatNames) {
  EXPECT_EQ(run(std::string(IMPORT_GPR_BIN) + " --help"), 0);
  EXPECT_EQ(run(std::string(IMPORT_GPR_BIN) + " --bogus x --out y.bag"), 2);
  EXPECT_EQ(run(std::string(IMPORT_GPR_BIN) + " in.dzt"), 2);  // no --out
  EXPECT_EQ(run(std::string(IMPORT_GPR_BIN) + " --format segy --out /tmp/x.bag in.sgy"), 1);
  EXPECT_EQ(run(std::string(EXPORT_GPR_BIN)), 2);
}
