// Every physical header field has a documented range (limits.hpp, docs/importers.md):
// values no radar records are refused naming the field — each case here read as a valid
// recording before the ranges existed.
#include <gtest/gtest.h>

#include "edenet_localization/io/cmu.hpp"
#include "edenet_localization/io/dt1.hpp"
#include "edenet_localization/io/grounded.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/limits.hpp"
#include "edenet_localization/io/mala.hpp"
#include "format_writers.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
template <typename Read>
std::string fieldOf(Read read) {
  try {
    read();
  } catch (const ImportError& e) {
    return e.field();
  }
  return "(no error)";
}

// The test writer's HD with `key` set to `value`.
void setHd(const std::string& hd, const std::string& key, const std::string& value) {
  const std::vector<uint8_t> b = edenet::test::readBytes(hd);
  std::string text(b.begin(), b.end());
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos) << key;
  const size_t eq = text.find('=', at), end = text.find('\n', at);
  text.replace(eq + 1, end - eq - 1, " " + value);
  edenet::test::writeText(hd, text);
}
}  // namespace

TEST(HeaderLimits, AbsurdHdValuesAreRefusedByName) {
  TempDir dir;
  const std::vector<std::vector<int16_t>> traces(3, std::vector<int16_t>{1, 2, 3, 4});
  const std::pair<const char*, const char*> cases[] = {
      {"TOTAL TIME WINDOW", "4294967295"},  // the u32 all-ones of a damaged header
      {"TOTAL TIME WINDOW", "1e30"},
      {"TOTAL TIME WINDOW", "0"},
      {"NUMBER OF PTS/TRC", "4294967295"},
      {"NUMBER OF PTS/TRC", "1"},
      {"NUMBER OF TRACES", "0"},
      {"NUMBER OF TRACES", "2.5"},
      {"STEP SIZE USED", "1e300"},
      {"STEP SIZE USED", "-0.05"},
  };
  for (const auto& [key, value] : cases) {
    edenet::test::writeDt1(dir.file("L"), traces, 4.0, 0.05, "m", 100.0, 0.1);
    setHd(dir.file("L.HD"), key, value);
    EXPECT_EQ(fieldOf([&] { readDt1(dir.file("L.DT1"), ImportOptions{}); }), key) << key << " = " << value;
  }
  edenet::test::writeDt1(dir.file("L"), traces, 4.0, 0.05, "m", 100.0, 0.1);
  EXPECT_EQ(fieldOf([&] { readDt1(dir.file("L.DT1"), ImportOptions{}); }), "(no error)");
}

TEST(HeaderLimits, SampleIntervalOptionIsRangeChecked) {
  TempDir dir;
  edenet::test::writeText(dir.file("gpr_meas.csv"), "1.0,1,2,3\n2.0,1,2,3\n");
  ImportOptions opt;
  for (double bad : {1e300, -1.0, 0.0, 5000.0}) {
    opt.sample_interval_ns = bad;
    EXPECT_EQ(fieldOf([&] { readCmu(dir.path(), opt); }), "--sample-interval-ns") << bad;
  }
  opt.sample_interval_ns = 0.1;
  EXPECT_EQ(fieldOf([&] { readCmu(dir.path(), opt); }), "(no error)");
  // The same check for every reader: an override of a DT1's interval.
  edenet::test::writeDt1(dir.file("L"), std::vector<std::vector<int16_t>>(2, {1, 2}), 4.0, 0.05, "m", 100.0, 0.1);
  opt.sample_interval_ns = 1e300;
  EXPECT_EQ(fieldOf([&] { readDt1(dir.file("L.DT1"), opt); }), "--sample-interval-ns");
}

TEST(HeaderLimits, MalaIntervalsAndFrequency) {
  TempDir dir;
  edenet::test::writeBytes(dir.file("m.rd3"), std::vector<uint8_t>(2 * 4 * 3, 0));
  const std::pair<const char*, const char*> cases[] = {
      {"SAMPLES:4\nFREQUENCY:1e-300\nTIME INTERVAL: 0.5\n", "FREQUENCY (1000 / MHz)"},
      {"SAMPLES:4\nFREQUENCY:1000\nTIME INTERVAL: 1e300\n", "TIME INTERVAL"},
      {"SAMPLES:4\nFREQUENCY:1000\nTIME INTERVAL: 0.5\nDISTANCE INTERVAL: 1e9\n", "DISTANCE INTERVAL"},
      {"SAMPLES:4\nFREQUENCY:1000\nTIMEWINDOW:4294967295\nTIME INTERVAL: 0.5\n", "TIMEWINDOW"},
  };
  for (const auto& [rad, field] : cases) {
    edenet::test::writeText(dir.file("m.rad"), rad);
    EXPECT_EQ(fieldOf([&] { readMala(dir.file("m.rd3"), ImportOptions{}); }), field) << rad;
  }
}

TEST(HeaderLimits, RangeMessagesNameValueAndBounds) {
  try {
    checkRange(4294967295.0, limits::kTimeWindowNs, "x.HD", "TOTAL TIME WINDOW");
    FAIL();
  } catch (const ImportError& e) {
    EXPECT_EQ(std::string(e.what()), "x.HD: TOTAL TIME WINDOW: 4294967295 ns is outside (0, 100000]");
  }
  EXPECT_EQ(checkCount(351, limits::kSamplesPerTrace, "f", "SAMPLES"), 351u);
  EXPECT_THROW(checkCount(351.5, limits::kSamplesPerTrace, "f", "SAMPLES"), ImportError);
  EXPECT_THROW(checkRange(std::nan(""), limits::kTraceStepM, "f", "step"), ImportError);
}
