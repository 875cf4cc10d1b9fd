// import_gpr --grid: a folder of lines -> one bag per line in one local frame, written
// atomically; the three real grids with the commands of docs/importers.md, on their first
// lines (symlinked into a temporary folder so the line numbers stay those of the survey).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <sstream>

#include "edenet_localization/offline/recording_bag.hpp"
#include "format_writers.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
int run(const std::string& args) {
  const int status = std::system((std::string(IMPORT_GPR_BIN) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A new folder `folder` of links to the files `stem + ext` of `src`.
void linkLines(const std::string& folder, const std::string& src, const std::vector<std::string>& stems,
               const std::vector<std::string>& exts) {
  ASSERT_EQ(mkdir(folder.c_str(), 0755), 0);
  for (const std::string& stem : stems)
    for (const std::string& ext : exts) {
      const std::string name = stem + ext;
      ASSERT_EQ(symlink((src + "/" + name).c_str(), (folder + "/" + name).c_str()), 0) << name;
    }
}

std::vector<std::string> csvLines(const std::string& path) {
  const std::vector<uint8_t> b = edenet::test::readBytes(path);
  std::istringstream in(std::string(b.begin(), b.end()));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}
}  // namespace

TEST(GridImport, SyntheticLinesLandAtSpacingTimesK) {
  TempDir dir;
  ASSERT_EQ(mkdir(dir.file("grid").c_str(), 0755), 0);
  for (int k = 0; k < 3; ++k) {
    std::vector<std::vector<int16_t>> traces(4 + k, std::vector<int16_t>{1, 2, 3, 4});
    edenet::test::writeDt1(dir.file("grid/XLINE0" + std::to_string(k)), traces, 4.0, 0.05, "m", 100.0, 0.1);
  }
  ASSERT_EQ(run("--grid " + dir.file("grid") + " --line-spacing 0.2 --trace-spacing 0.05 --out " + dir.file("bags")), 0);
  for (int k = 0; k < 3; ++k) {
    const GprRecording rec = edenet::offline::readRecordingBag(dir.file("bags/XLINE0" + std::to_string(k) + ".bag"));
    ASSERT_EQ(rec.sweeps.size(), 4u + k);
    EXPECT_EQ(rec.position_kind, PositionKind::kLocal);
    for (size_t i = 0; i < rec.positions.size(); ++i) {
      EXPECT_NEAR(rec.positions[i].x, 0.05 * i, 1e-12);
      EXPECT_NEAR(rec.positions[i].y, 0.2 * k, 1e-12);
    }
  }
  const std::vector<std::string> csv = csvLines(dir.file("bags/lines.csv"));
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[3].substr(0, 2), "2,");
  // An existing target folder, or a bad line, writes nothing.
  EXPECT_EQ(run("--grid " + dir.file("grid") + " --line-spacing 0.2 --out " + dir.file("bags")), 1);
  edenet::test::writeBytes(dir.file("grid/XLINE01.DT1"), std::vector<uint8_t>(100, 0));
  EXPECT_EQ(run("--grid " + dir.file("grid") + " --line-spacing 0.2 --out " + dir.file("bags2")), 1);
  EXPECT_FALSE(edenet::test::exists(dir.file("bags2")));
  EXPECT_NE(std::system(("ls " + dir.path() + " | grep -q tmp").c_str()), 0);  // no temporary left
  // Grid flags without --grid, and a shared positions file for a grid, are usage errors.
  EXPECT_EQ(run("--line-spacing 0.2 --out x.bag in.DT1"), 2);
  EXPECT_EQ(run("--grid " + dir.file("grid") + " --positions topo.txt --out " + dir.file("bags3")), 2);
}

TEST(GridImport, RealGprOExample1) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  linkLines(dir.file("g"), real + "/NSGeophysics_GPR-O/example1", {"XLINE00", "XLINE01", "XLINE02"}, {".DT1", ".HD"});
  // docs/importers.md, "Grids": the GPR-O command.
  ASSERT_EQ(run("--grid " + dir.file("g") + " --line-spacing 0.2 --trace-spacing 0.05 --odometry-from-positions --out " +
                dir.file("out")), 0);
  ASSERT_EQ(csvLines(dir.file("out/lines.csv")).size(), 4u);  // header + 3 lines
  const size_t traces[] = {232, 233, 235};
  for (int k = 0; k < 3; ++k) {
    const GprRecording rec = edenet::offline::readRecordingBag(dir.file("out/XLINE0" + std::to_string(k) + ".bag"));
    ASSERT_EQ(rec.sweeps.size(), traces[k]);
    EXPECT_EQ(rec.sweeps[0].samples, 250);
    EXPECT_NEAR(rec.positions.back().x, 0.05 * (traces[k] - 1), 1e-9);
    EXPECT_NEAR(rec.positions.back().y, 0.2 * k, 1e-12);
  }
}

TEST(GridImport, RealGprSealBeach) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  linkLines(dir.file("g"), real + "/jhunziker_GPR_SEAL/beach", {"beach_0001_0", "beach_0002_0", "beach_0003_0"}, {".iprh", ".iprb"});
  ASSERT_EQ(run("--grid " + dir.file("g") + " --line-spacing 0.2 --out " + dir.file("out")), 0);
  const size_t traces[] = {834, 833, 831};
  for (int k = 0; k < 3; ++k) {
    const GprRecording rec = edenet::offline::readRecordingBag(dir.file("out/beach_000" + std::to_string(k + 1) + "_0.bag"));
    ASSERT_EQ(rec.sweeps.size(), traces[k]);
    EXPECT_EQ(rec.sweeps[0].samples, 351);
    EXPECT_NEAR(rec.positions[100].x, 100 * 0.018325, 1e-9);  // the wheel's DISTANCE INTERVAL
    EXPECT_NEAR(rec.positions[100].y, 0.2 * k, 1e-12);       // line k at y = 0.2 (k - 1) for beach_000k
  }
}

TEST(GridImport, RealFlagognaTopoWithReversedLines) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const std::string src = real + "/emanuelhuber_RGPR_develop/flagogna_raw";
  linkLines(dir.file("g"), src, {"XLINE000", "XLINE001", "XLINE002"}, {".DT1", ".HD"});
  for (const char* topo : {"topo_XLINE000.txt", "topo_XLINE001.txt", "topo_XLINE002.txt"})
    ASSERT_EQ(symlink((src + "/" + topo).c_str(), dir.file(std::string("g/") + topo).c_str()), 0);
  // The flagogna command: topo rows, local frame, the lines that run against their rows.
  ASSERT_EQ(run("--grid " + dir.file("g") + " --positions 'topo_{stem}.txt' --crs local --reversed-lines 1-19/2,10,12,20-102/2"
                " --out " + dir.file("topo")), 0);
  const size_t traces[] = {198, 198, 196};
  for (int k = 0; k < 3; ++k) {
    const GprRecording rec = edenet::offline::readRecordingBag(dir.file("topo/XLINE00" + std::to_string(k) + ".bag"));
    ASSERT_EQ(rec.sweeps.size(), traces[k]);
    EXPECT_EQ(rec.position_kind, PositionKind::kLocal);
    EXPECT_DOUBLE_EQ(rec.positions[0].y, 0.25 * k);  // N = 0.25 k
  }
  // Topo E (first row, last row): line 0 -0.5..48.75 as listed, line 1 (reversed) from 50.0 back to 0.75.
  const GprRecording l0 = edenet::offline::readRecordingBag(dir.file("topo/XLINE000.bag"));
  const GprRecording l1 = edenet::offline::readRecordingBag(dir.file("topo/XLINE001.bag"));
  EXPECT_DOUBLE_EQ(l0.positions.front().x, -0.5);
  EXPECT_DOUBLE_EQ(l0.positions.back().x, 48.75);
  EXPECT_DOUBLE_EQ(l1.positions.front().x, 50.0);
  EXPECT_DOUBLE_EQ(l1.positions.back().x, 0.75);
  // The alternative: x = trace index x 0.25 m, y = 0.25 k, reversed lines back from 50.5 m.
  ASSERT_EQ(run("--grid " + dir.file("g") + " --line-spacing 0.25 --trace-spacing 0.25 --reversed-lines "
                "1-19/2,10,12,20-102/2 --line-length 50.5 --odometry-from-positions --out " + dir.file("index")), 0);
  const GprRecording i1 = edenet::offline::readRecordingBag(dir.file("index/XLINE001.bag"));
  const GprRecording i2 = edenet::offline::readRecordingBag(dir.file("index/XLINE002.bag"));
  EXPECT_DOUBLE_EQ(i1.positions.front().x, 50.5);
  EXPECT_DOUBLE_EQ(i1.positions.back().x, 50.5 - 0.25 * 197);
  EXPECT_DOUBLE_EQ(i1.positions.back().y, 0.25);
  EXPECT_DOUBLE_EQ(i2.positions[10].x, 2.5);
  EXPECT_DOUBLE_EQ(i2.positions[10].y, 0.5);
}
