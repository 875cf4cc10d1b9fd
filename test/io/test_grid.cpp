// Grid folders (grid.hpp): which files are lines, how they are numbered, the per-line
// options, and the line set syntax — with synthetic folders and known answers.
#include <gtest/gtest.h>

#include "edenet_localization/io/grid.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "format_writers.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
void dt1Line(const TempDir& dir, const std::string& stem, int traces) {
  std::vector<std::vector<int16_t>> t(traces, std::vector<int16_t>{1, 2, 3, 4});
  edenet::test::writeDt1(dir.file(stem), t, 4.0, 0.05, "m", 100.0, 0.1);
}
}  // namespace

TEST(Grid, LinesAreNumberedByTheNumberInTheirName) {
  TempDir dir;
  for (const char* stem : {"XLINE10", "XLINE2", "XLINE03"}) dt1Line(dir, stem, 3);
  edenet::test::writeText(dir.file("topo_XLINE2.txt"), "N,E,Z\n");  // not a line file
  EXPECT_EQ(detectGridFormat(dir.path()), Format::kDt1);
  const std::vector<GridLine> lines = listGridLines(dir.path(), Format::kDt1, -1);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].stem, "XLINE2");  // 2, 3, 10: numeric, not by name
  EXPECT_EQ(lines[1].stem, "XLINE03");
  EXPECT_EQ(lines[2].stem, "XLINE10");
  EXPECT_EQ(lines[0].index, 0);  // k = number - the lowest number
  EXPECT_EQ(lines[1].index, 1);
  EXPECT_EQ(lines[2].index, 8);  // a gap stays a gap
  dt1Line(dir, "XLINE002", 3);   // the same number twice
  EXPECT_THROW(listGridLines(dir.path(), Format::kDt1, -1), ImportError);
}

TEST(Grid, ImpulseRadarLinesOfOneChannel) {
  TempDir dir;
  edenet::test::IprSpec s;
  s.traces = {{1, 2}, {3, 4}};
  for (const char* stem : {"beach_0001_0", "beach_0001_1", "beach_0002_0", "beach_0002_1", "beach_0003_0"})
    edenet::test::writeIpr(dir.file(stem), s);
  EXPECT_EQ(detectGridFormat(dir.path()), Format::kIpr);
  std::vector<GridLine> lines = listGridLines(dir.path(), Format::kIpr, -1);  // channel 0
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2].stem, "beach_0003_0");
  EXPECT_EQ(lines[0].number, 1);
  EXPECT_EQ(lines[2].index, 2);  // beach_0001 is line 0
  lines = listGridLines(dir.path(), Format::kIpr, 1);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].stem, "beach_0002_1");
  dt1Line(dir, "XLINE00", 2);
  EXPECT_THROW(detectGridFormat(dir.path()), ImportError);  // two formats: --format must say
}

TEST(Grid, LineOptionsPlaceLineKAtSpacingTimesK) {
  TempDir dir;
  for (const char* stem : {"XLINE00", "XLINE01", "XLINE02"}) dt1Line(dir, stem, 4);
  GridOptions grid;
  grid.line_spacing_m = 0.2;
  grid.reversed = {1};
  ImportOptions base;
  base.trace_spacing_m = 0.05;
  for (const GridLine& line : listGridLines(dir.path(), Format::kDt1, -1)) {
    const ImportOptions o = lineOptions(base, grid, line, dir.path());
    const GprRecording rec = importRecording(Format::kDt1, line.path, o);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_DOUBLE_EQ(rec.positions[i].y, 0.2 * line.index) << line.stem;
      EXPECT_NEAR(rec.positions[i].x, 0.05 * (line.index == 1 ? 3.0 - i : i), 1e-12) << line.stem;  // line 1 reversed
    }
  }
  // Lines heading north (azimuth 0): line k lies k x spacing to the left, i.e. west.
  base.line_azimuth_deg = 0.0;
  const GridLine two = listGridLines(dir.path(), Format::kDt1, -1)[2];
  const GprRecording rec = importRecording(Format::kDt1, two.path, lineOptions(base, grid, two, dir.path()));
  EXPECT_DOUBLE_EQ(rec.positions[3].x, -0.4);
  EXPECT_DOUBLE_EQ(rec.positions[3].y, 0.15);
  // Per-line positions files: {stem} inside the folder.
  base = ImportOptions{};
  base.positions_file = "topo_{stem}.txt";
  EXPECT_EQ(lineOptions(base, GridOptions{}, two, dir.path()).positions_file, dir.path() + "/topo_XLINE02.txt");
}

TEST(Grid, LineSets) {
  EXPECT_EQ(parseLineSet("3"), (std::set<int>{3}));
  EXPECT_EQ(parseLineSet("1-7/2,10,12"), (std::set<int>{1, 3, 5, 7, 10, 12}));
  EXPECT_EQ(parseLineSet("4-6"), (std::set<int>{4, 5, 6}));
  for (const char* bad : {"", "x", "5x", "1-", "3-1", "1-9/0", "-2", "1,,2", "1-19x"})
    EXPECT_THROW(parseLineSet(bad), std::invalid_argument) << bad;
}
