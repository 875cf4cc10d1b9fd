// ImpulseRadar .iprh/.iprb: synthetic pairs written from the format facts with known
// answers (int16 and int32, both triggers, channel pairs, every header fault), and the
// real GPR_SEAL beach lines (sample values read independently with numpy:
// np.fromfile('beach_0001_0.iprb', '<i4').reshape(-1, 351)).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "edenet_localization/io/civil_time.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/io/ipr.hpp"
#include "format_writers.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
edenet::test::IprSpec spec(int bits, size_t traces = 5, size_t samples = 4) {
  edenet::test::IprSpec s;
  s.bits = bits;
  for (size_t i = 0; i < traces; ++i) {
    std::vector<int32_t> t;
    for (size_t k = 0; k < samples; ++k)
      t.push_back(bits == 16 ? static_cast<int32_t>(i * 1000 + k) - 32768 + static_cast<int32_t>(k % 2) * 65535
                             : static_cast<int32_t>((i * 7 + k) * 2654435761u));
    s.traces.push_back(t);
  }
  return s;
}

// The ImportError of reading `stem`.iprh, as "field: fault" ("" when it reads).
std::string fault(const std::string& stem, const ImportOptions& opt = {}) {
  try {
    readIpr(stem + ".iprh", opt);
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find(e.file()), std::string::npos);
    return e.field() + ": " + e.fault();
  }
  return "";
}
}  // namespace

class IprBits : public ::testing::TestWithParam<int> {};

TEST_P(IprBits, WheelTriggeredPairRoundTrips) {
  TempDir dir;
  const edenet::test::IprSpec s = spec(GetParam());
  edenet::test::writeIpr(dir.file("line_0"), s);
  const GprRecording rec = readIpr(dir.file("line_0.iprb"), ImportOptions{});  // either file of the pair
  ASSERT_EQ(rec.sweeps.size(), 5u);
  double t0 = 0.0;
  ASSERT_TRUE(civilToEpoch(2023, 5, 30, 9, 57, 56.0, &t0));
  for (size_t i = 0; i < 5; ++i) {
    const edenet::Sweep& sw = rec.sweeps[i];
    EXPECT_EQ(sw.channels, 1);
    EXPECT_EQ(sw.samples, 4);
    EXPECT_DOUBLE_EQ(sw.sample_interval_ns, 5.0);  // TIMEWINDOW 20 / SAMPLES 4
    EXPECT_DOUBLE_EQ(sw.stamp, t0 + i * 10.0 / 5);  // START TIME to STOP TIME (10 s), evenly
    for (size_t k = 0; k < 4; ++k)
      EXPECT_EQ(sw.data[k], static_cast<float>(GetParam() == 16 ? static_cast<int16_t>(s.traces[i][k]) : s.traces[i][k]));
    // Wheel: DISTANCE INTERVAL per trace along the line, and the wheel is the odometer.
    EXPECT_DOUBLE_EQ(rec.positions[i].x, i * 0.02);
    EXPECT_DOUBLE_EQ(rec.positions[i].y, 0.0);
    EXPECT_DOUBLE_EQ(rec.odometry[i].distance_m, i * 0.02);
    EXPECT_DOUBLE_EQ(rec.odometry[i].stamp, sw.stamp);
  }
  EXPECT_EQ(rec.position_kind, PositionKind::kLocal);
  EXPECT_EQ(rec.metadata.at("format"), "ipr");
  EXPECT_EQ(rec.metadata.at("trigger"), "distance (wheel)");
  EXPECT_EQ(rec.metadata.at("ANTENNA"), "300 MHz");
}

INSTANTIATE_TEST_SUITE_P(Int16AndInt32, IprBits, ::testing::Values(16, 32));

TEST(SyntheticIpr, TimeTriggerStampsFromTimeIntervalAndNoPositions) {
  TempDir dir;
  edenet::test::IprSpec s = spec(32);
  s.trigger = "Time";
  s.time_interval = 0.25;
  edenet::test::writeIpr(dir.file("t_0"), s);
  const GprRecording rec = readIpr(dir.file("t_0.iprh"), ImportOptions{});
  for (size_t i = 1; i < 5; ++i) EXPECT_NEAR(rec.sweeps[i].stamp - rec.sweeps[i - 1].stamp, 0.25, 1e-6);
  EXPECT_EQ(rec.position_kind, PositionKind::kNone);  // a time-triggered line has no distance
  EXPECT_TRUE(rec.odometry.empty());
  // Without STOP TIME a wheel line falls back to DISTANCE INTERVAL / --speed.
  s.trigger = "wheel";
  s.drop = {"STOP TIME"};
  edenet::test::writeIpr(dir.file("t_0"), s);
  ImportOptions opt;
  opt.speed_mps = 0.5;
  const GprRecording wheel = readIpr(dir.file("t_0.iprh"), opt);
  EXPECT_NEAR(wheel.sweeps[1].stamp - wheel.sweeps[0].stamp, 0.04, 1e-6);  // 0.02 m at 0.5 m/s (epoch: us resolution)
  EXPECT_EQ(wheel.metadata.at("stamps"), "DISTANCE INTERVAL / --speed");
}

TEST(SyntheticIpr, ChannelChoosesTheFilePair) {
  TempDir dir;
  edenet::test::writeIpr(dir.file("dual_0"), spec(16, 3, 4));
  edenet::test::writeIpr(dir.file("dual_1"), spec(32, 6, 8));  // the other frequency: its own shape
  ImportOptions opt;
  opt.channel = 1;
  const GprRecording one = importRecording(detectFormat(dir.file("dual_0.iprh")), dir.file("dual_0.iprh"), opt);
  EXPECT_EQ(one.sweeps.size(), 6u);
  EXPECT_EQ(one.sweeps[0].samples, 8);
  EXPECT_EQ(iprFiles(dir.file("dual_1.iprb"), 0).header, dir.file("dual_0.iprh"));
  EXPECT_EQ(readIpr(dir.file("dual_0.iprh"), ImportOptions{}).sweeps.size(), 3u);
  opt.channel = 2;  // CHANNELS: 2 -> no channel 2
  EXPECT_NE(fault(dir.file("dual_0"), opt).find("file"), std::string::npos);  // no dual_2 pair
  edenet::test::writeIpr(dir.file("dual_2"), spec(16, 3, 4));
  EXPECT_EQ(fault(dir.file("dual_0"), opt).substr(0, 8), "CHANNELS");
}

TEST(SyntheticIpr, TruncatedOrPaddedDataIsRefusedByLastTrace) {
  TempDir dir;
  edenet::test::writeIpr(dir.file("c_0"), spec(32));
  const std::vector<uint8_t> whole = edenet::test::readBytes(dir.file("c_0.iprb"));
  for (size_t cut : {size_t{0}, size_t{1}, whole.size() - 16, whole.size() - 1}) {  // incl. a whole trace less
    edenet::test::writeBytes(dir.file("c_0.iprb"), whole, cut);
    const std::string f = fault(dir.file("c_0"));
    EXPECT_EQ(f.substr(0, 5), "size:") << cut;
    EXPECT_NE(f.find("LAST TRACE 5"), std::string::npos) << f;
    EXPECT_NE(f.find("truncated"), std::string::npos) << f;
  }
  std::vector<uint8_t> longer = whole;
  longer.resize(whole.size() + 16);
  edenet::test::writeBytes(dir.file("c_0.iprb"), longer);
  EXPECT_EQ(fault(dir.file("c_0")).substr(0, 5), "size:");
}

TEST(SyntheticIpr, HeaderFaultsNameTheField) {
  TempDir dir;
  struct Case {
    std::string field;
    std::function<void(edenet::test::IprSpec*)> damage;
  };
  const std::vector<Case> cases = {
      {"DATA VERSION", [](edenet::test::IprSpec* s) { s->drop = {"DATA VERSION"}; }},
      {"SAMPLES", [](edenet::test::IprSpec* s) { s->drop = {"SAMPLES"}; }},
      {"TIMEWINDOW", [](edenet::test::IprSpec* s) { s->drop = {"TIMEWINDOW"}; }},
      {"LAST TRACE", [](edenet::test::IprSpec* s) { s->drop = {"LAST TRACE"}; }},
      {"TRIG SOURCE", [](edenet::test::IprSpec* s) { s->drop = {"TRIG SOURCE"}; }},
      {"DISTANCE INTERVAL", [](edenet::test::IprSpec* s) { s->drop = {"DISTANCE INTERVAL"}; }},
      {"TIME INTERVAL", [](edenet::test::IprSpec* s) { s->trigger = "time", s->drop = {"TIME INTERVAL"}; }},
      {"TIMEWINDOW", [](edenet::test::IprSpec* s) { s->window_ns = 4294967295.0; }},
      {"TIMEWINDOW", [](edenet::test::IprSpec* s) { s->window_ns = -1.0; }},
      {"DISTANCE INTERVAL", [](edenet::test::IprSpec* s) { s->distance_interval = 1e9; }},
      {"DISTANCE INTERVAL", [](edenet::test::IprSpec* s) { s->distance_interval = 0.0; }},
      {"TIME INTERVAL", [](edenet::test::IprSpec* s) { s->trigger = "time", s->time_interval = -0.1; }},
      {"TRIG SOURCE", [](edenet::test::IprSpec* s) { s->trigger = "gps"; }},
      {"DATE", [](edenet::test::IprSpec* s) { s->date = "30.05.2023"; }},
      {"START TIME", [](edenet::test::IprSpec* s) { s->start = "25:00:00"; }},
  };
  for (const Case& c : cases) {
    edenet::test::IprSpec s = spec(16);
    c.damage(&s);
    edenet::test::writeIpr(dir.file("h_0"), s);
    const std::string f = fault(dir.file("h_0"));
    EXPECT_EQ(f.substr(0, c.field.size() + 1), c.field + ":") << f;
  }
  // Wrong DATA VERSION: neither 16 nor 32; and a 16-bit header over 32-bit data.
  edenet::test::IprSpec s = spec(16);
  s.extra = "";
  edenet::test::writeIpr(dir.file("v_0"), s);
  std::vector<uint8_t> hdr = edenet::test::readBytes(dir.file("v_0.iprh"));
  std::string text(hdr.begin(), hdr.end());
  text.replace(text.find("DATA VERSION: 16"), 16, "DATA VERSION: 24");
  edenet::test::writeText(dir.file("v_0.iprh"), text);
  EXPECT_EQ(fault(dir.file("v_0")).substr(0, 13), "DATA VERSION:");
  text.replace(text.find("DATA VERSION: 24"), 16, "DATA VERSION: 32");
  edenet::test::writeText(dir.file("v_0.iprh"), text);
  EXPECT_EQ(fault(dir.file("v_0")).substr(0, 5), "size:");  // twice the bytes LAST TRACE allows
  // SAMPLES of 0 or a fraction, LAST TRACE of 0.
  for (const char* bad : {"SAMPLES: 0", "SAMPLES: 4.5", "LAST TRACE: 0"}) {
    edenet::test::writeIpr(dir.file("v_0"), spec(16));
    hdr = edenet::test::readBytes(dir.file("v_0.iprh"));
    text.assign(hdr.begin(), hdr.end());
    const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
    const size_t at = text.find(key + ":");
    text.replace(at, text.find('\r', at) - at, bad);
    edenet::test::writeText(dir.file("v_0.iprh"), text);
    EXPECT_EQ(fault(dir.file("v_0")).substr(0, key.size() + 1), key + ":") << bad;
  }
}

TEST(RealIpr, GprSealBeachLine) {
  IOTEST_REQUIRE_REAL(real);
  const std::string beach = real + "/jhunziker_GPR_SEAL/beach/";
  const GprRecording rec = importRecording(detectFormat(beach + "beach_0001_0.iprh"), beach + "beach_0001_0.iprh", {});
  ASSERT_EQ(rec.sweeps.size(), 834u);  // LAST TRACE 834 = 1170936 bytes / (351 x 4)
  EXPECT_EQ(rec.sweeps[0].samples, 351);
  EXPECT_DOUBLE_EQ(rec.sweeps[0].sample_interval_ns, 109.688 / 351);
  EXPECT_EQ(rec.sweeps[400].data[200], -975320.f);  // numpy
  EXPECT_EQ(rec.sweeps[833].data[350], -4044.f);
  EXPECT_DOUBLE_EQ(rec.sweeps[0].stamp, 1685440676.0);  // 2023-05-30 09:57:56 UTC
  EXPECT_NEAR(rec.sweeps[833].stamp - rec.sweeps[0].stamp, 130.0 * 833 / 834, 1e-6);  // to STOP TIME 10:00:06
  ASSERT_EQ(rec.position_kind, PositionKind::kLocal);
  EXPECT_NEAR(rec.positions[833].x, 833 * 0.018325, 1e-9);  // ~15.26 m, STOP POSITION 15.283
  EXPECT_EQ(rec.odometry.size(), 834u);
  const GprRecording last = readIpr(beach + "beach_0040_0.iprb", ImportOptions{});
  EXPECT_EQ(last.sweeps.size(), 823u);
  EXPECT_EQ(last.sweeps[10].data[50], static_cast<float>(-55624572));  // numpy (float32-rounded)
}
