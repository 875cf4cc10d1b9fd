// Small files written here in each format, read back: every value, stamp and position
// must come out exactly as the format's rules say.
#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/io/civil_time.hpp"
#include "edenet_localization/io/cmu.hpp"
#include "edenet_localization/io/dt1.hpp"
#include "edenet_localization/io/dzt.hpp"
#include "edenet_localization/io/grounded.hpp"
#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/mala.hpp"
#include "format_writers.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
// Words for scan i, sample k of channel c: distinct, spanning the type's range.
uint32_t word(int bits, int i, int c, int k) {
  const uint32_t base = static_cast<uint32_t>(i * 1000 + c * 100 + k * 7);
  if (bits == 8) return base % 256;
  if (bits == 16) return (base * 131u) % 65536;
  return base * 2654435761u;  // any 32-bit pattern, including negative i32
}

float expected(int bits, uint32_t w) {
  if (bits == 8) return static_cast<float>(static_cast<int>(w) - 128);
  if (bits == 16) return static_cast<float>(static_cast<int>(w) - 32768);
  return static_cast<float>(static_cast<int32_t>(w));
}
}  // namespace

class DztBits : public ::testing::TestWithParam<int> {};

TEST_P(DztBits, TwoChannelFileRoundTrips) {
  const int bits = GetParam();
  TempDir dir;
  edenet::test::DztSpec spec;
  spec.nchan = 2;
  spec.nsamp = 6;
  spec.bits = bits;
  spec.sps = 20.f;
  spec.range_ns = 3.f;
  // 2021-06-15 10:20:30 UTC as the rhb_cdt bit field.
  spec.created = (15u) | (20u << 5) | (10u << 11) | (15u << 16) | (6u << 21) | ((2021u - 1980u) << 25);
  for (int i = 0; i < 5; ++i) {
    std::vector<uint32_t> scan;
    for (int c = 0; c < 2; ++c)
      for (int k = 0; k < 6; ++k) scan.push_back(word(bits, i, c, k));
    spec.scans.push_back(scan);
  }
  edenet::test::writeBytes(dir.file("x.DZT"), edenet::test::dztBytes(spec));
  ImportOptions opt;
  opt.channel_spacing_m = 0.25;
  opt.keep_header_samples = true;
  const GprRecording rec = readDzt(dir.file("x.DZT"), opt);
  ASSERT_EQ(rec.sweeps.size(), 5u);
  double t0 = 0.0;
  ASSERT_TRUE(civilToEpoch(2021, 6, 15, 10, 20, 30.0, &t0));
  for (int i = 0; i < 5; ++i) {
    const edenet::Sweep& s = rec.sweeps[i];
    EXPECT_EQ(s.channels, 2);
    EXPECT_EQ(s.samples, 6);
    EXPECT_DOUBLE_EQ(s.sample_interval_ns, 0.5);
    EXPECT_DOUBLE_EQ(s.channel_spacing_m, 0.25);
    EXPECT_DOUBLE_EQ(s.stamp, t0 + i / 20.0);
    for (int c = 0; c < 2; ++c)
      for (int k = 0; k < 6; ++k) EXPECT_EQ(s.at(c, k), expected(bits, word(bits, i, c, k))) << i << " " << c << " " << k;
  }
  EXPECT_EQ(rec.position_kind, PositionKind::kNone);  // time-triggered, no DZG
  // Without --channel-spacing a multi-channel file is refused by name.
  try {
    readDzt(dir.file("x.DZT"), ImportOptions{});
    FAIL() << "expected ImportError";
  } catch (const ImportError& e) {
    EXPECT_EQ(e.field(), "rh_nchan");
  }
}

INSTANTIATE_TEST_SUITE_P(AllDepths, DztBits, ::testing::Values(8, 16, 32));

TEST(SyntheticDzt, DistanceTriggeredWithoutRateUsesSpeedAndDzgPositions) {
  TempDir dir;
  edenet::test::DztSpec spec;
  spec.sps = 0.f;
  spec.spm = 10.f;
  spec.rh_data = 1;  // small rh_data: offset 1024 * 1
  for (int i = 0; i < 4; ++i) spec.scans.push_back(std::vector<uint32_t>(8, 32768u + i));
  edenet::test::writeBytes(dir.file("d.DZT"), edenet::test::dztBytes(spec));
  ImportOptions opt;
  opt.speed_mps = 2.0;
  GprRecording rec = readDzt(dir.file("d.DZT"), opt);
  EXPECT_DOUBLE_EQ(rec.sweeps[0].stamp, kDefaultStartTime);  // created = 0: no date
  EXPECT_NEAR(rec.sweeps[1].stamp - rec.sweeps[0].stamp, 1.0 / 20.0, 1e-12);  // 10 scans/m at 2 m/s
  ASSERT_EQ(rec.position_kind, PositionKind::kLocal);
  EXPECT_DOUBLE_EQ(rec.positions[3].x, 0.3);
  EXPECT_EQ(rec.sweeps[2].data[5], 2.f);
  // A DZG beside it wins: fixes at scans 1 and 3, one with a bad checksum later.
  edenet::test::writeText(dir.file("d.DZG"),
                    "$GSSIS,1,-1\n$GPGGA,120000,4500.0000,N,00700.0000,E,4,10,0.9,100.0,M,,M,,\n\n"
                    "$GSSIS,3,-1\n$GPGGA,120001,4500.6000,N,00701.2000,E,4,10,0.9,102.0,M,,M,,\n");
  rec = readDzt(dir.file("d.DZT"), opt);
  ASSERT_EQ(rec.position_kind, PositionKind::kGeodetic);
  EXPECT_FALSE(rec.positions[0].valid);
  EXPECT_DOUBLE_EQ(rec.positions[1].x, 45.0);
  EXPECT_DOUBLE_EQ(rec.positions[2].x, 45.005);  // halfway between 45.0 and 45.01
  EXPECT_DOUBLE_EQ(rec.positions[2].y, 7.01);
  EXPECT_DOUBLE_EQ(rec.positions[2].z, 101.0);
  EXPECT_EQ(rec.positions[3].fix_status, kFixGbas);  // RTK
  edenet::test::writeText(dir.file("d.DZG"), "$GSSIS,1,-1\n$GPGGA,120000,4500.0000,N,00700.0000,E,4,10,0.9,100.0,M,,M,,*00\n");
  EXPECT_THROW(readDzt(dir.file("d.DZT"), opt), ImportError);
}

TEST(SyntheticDt1, MetresAndPerTraceClock) {
  TempDir dir;
  std::vector<std::vector<int16_t>> traces;
  for (int i = 0; i < 6; ++i) traces.push_back({static_cast<int16_t>(-32768 + i), 0, 32767, static_cast<int16_t>(i * 11)});
  edenet::test::writeDt1(dir.file("L"), traces, 2.0, 0.5, "m", 86399.0, 0.5);  // crosses midnight
  const GprRecording rec = readDt1(dir.file("L.DT1"), ImportOptions{});
  ASSERT_EQ(rec.sweeps.size(), 6u);
  double date = 0.0;
  ASSERT_TRUE(civilToEpoch(2020, 1, 2, 0, 0, 0.0, &date));
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(rec.sweeps[i].data, std::vector<float>({-32768.f + i, 0.f, 32767.f, i * 11.f}));
    EXPECT_DOUBLE_EQ(rec.sweeps[i].sample_interval_ns, 0.5);
    EXPECT_NEAR(rec.sweeps[i].stamp, date + 86399.0 + i * 0.5, 1e-6);  // wraps past 86400
    EXPECT_DOUBLE_EQ(rec.positions[i].x, i * 0.5);
  }
}

TEST(SyntheticMala, Rd7WithCorRoundTrips) {
  TempDir dir;
  std::vector<uint8_t> b;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 4; ++k) edenet::test::put<int32_t>(&b, b.size(), (i - 1) * 1000000 + k);
  edenet::test::writeBytes(dir.file("m.rd7"), b);
  edenet::test::writeText(dir.file("m.rad"), "SAMPLES:4\nFREQUENCY:1000.0\nTIME INTERVAL: 0.5\nLAST TRACE:3\n");
  edenet::test::writeText(dir.file("m.cor"), "1\t2020-01-01\t00:00:00\t10.0\tS\t20.0\tE\t5.0\tM\t1\n"
                                       "3\t2020-01-01\t00:00:01\t11.0\tS\t21.0\tE\t7.0\tM\t1\n");
  const GprRecording rec = readMala(dir.file("m.rd7"), ImportOptions{});
  ASSERT_EQ(rec.sweeps.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(rec.sweeps[i].sample_interval_ns, 1.0);
    EXPECT_DOUBLE_EQ(rec.sweeps[i].stamp, kDefaultStartTime + i * 0.5);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(rec.sweeps[i].data[k], static_cast<float>((i - 1) * 1000000 + k));
  }
  EXPECT_DOUBLE_EQ(rec.positions[1].x, -10.5);
  EXPECT_DOUBLE_EQ(rec.positions[1].y, 20.5);
  EXPECT_DOUBLE_EQ(rec.positions[1].z, 6.0);
  // LAST TRACE disagreeing with the size is refused.
  edenet::test::writeText(dir.file("m.rad"), "SAMPLES:4\nFREQUENCY:1000.0\nTIME INTERVAL: 0.5\nLAST TRACE:4\n");
  EXPECT_THROW(readMala(dir.file("m.rd7"), ImportOptions{}), ImportError);
}

TEST(SyntheticCmu, CsvSequenceRoundTrips) {
  TempDir dir;
  std::string meas = "t,a1,a2,a3\n";  // a header row is allowed
  for (int i = 0; i < 5; ++i)
    meas += std::to_string(100.0 + i * 0.05) + "," + std::to_string(-32768 + i) + "," + std::to_string(i) + ",32767\n";
  edenet::test::writeText(dir.file("gpr_meas.csv"), meas);
  edenet::test::writeText(dir.file("ts_meas.csv"), "100.0,0,0,1\n100.1,1,2,1\n");
  edenet::test::writeText(dir.file("we_odom.csv"), "99.9,0.0\n100.2,0.6\n");
  ImportOptions opt;
  opt.sample_interval_ns = 0.2;
  const GprRecording rec = readCmu(dir.path(), opt);
  ASSERT_EQ(rec.sweeps.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(rec.sweeps[i].stamp, std::stod(std::to_string(100.0 + i * 0.05)));
    EXPECT_EQ(rec.sweeps[i].data[0], static_cast<float>((-32768 + i) / 32767.0 * 50.0));
    EXPECT_EQ(rec.sweeps[i].data[1], static_cast<float>(i / 32767.0 * 50.0));
    EXPECT_EQ(rec.sweeps[i].data[2], 50.f);
  }
  ASSERT_EQ(rec.position_kind, PositionKind::kLocal);
  EXPECT_NEAR(rec.positions[1].x, 0.5, 1e-9);  // t = 100.05: halfway
  EXPECT_NEAR(rec.positions[1].y, 1.0, 1e-9);
  EXPECT_FALSE(rec.positions[3].valid);  // t = 100.15: after the last total-station fix
  ASSERT_EQ(rec.odometry.size(), 2u);
  EXPECT_DOUBLE_EQ(rec.odometry[1].distance_m, 0.6);
  // No sample interval: refused by name; a non-integer count: refused by line.
  EXPECT_THROW(readCmu(dir.path(), ImportOptions{}), ImportError);
  edenet::test::writeText(dir.file("gpr_meas.csv"), "1.0,1,2\n2.0,1.5,2\n");
  try {
    readCmu(dir.path(), opt);
    FAIL();
  } catch (const ImportError& e) {
    EXPECT_EQ(e.field(), "line 2 a1");
  }
}

TEST(SyntheticGrounded, NpyPairRoundTrips) {
  TempDir dir;
  const size_t n = 3, d = 4, c = 3;
  std::vector<uint8_t> run(n * d * c);
  for (size_t k = 0; k < run.size(); ++k) run[k] = static_cast<uint8_t>(k * 7);
  writeNpyRaw(dir.file("run.npy"), "|u1", {n, d, c}, run.data(), run.size());
  // Vehicle heading north-east; channel 0 on the left (north-west of the centre).
  std::vector<double> utm;
  const double s = 0.1 / std::sqrt(2.0);
  for (size_t i = 0; i < n; ++i)
    for (size_t ch = 0; ch < c; ++ch) {
      const double offset = 1.0 - static_cast<double>(ch);  // +1 left, -1 right
      utm.push_back(500000.0 + i - offset * s);
      utm.push_back(4000000.0 + i + offset * s);
    }
  writeNpy(dir.file("run_UTM_point.npy"), {n, c, 2}, utm);
  ImportOptions opt;
  opt.sample_interval_ns = 0.1;
  const GprRecording rec = readGrounded(dir.file("run.npy"), opt);
  ASSERT_EQ(rec.sweeps.size(), n);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_DOUBLE_EQ(rec.sweeps[i].stamp, kDefaultStartTime + i / kGroundedRateHz);
    for (size_t ch = 0; ch < c; ++ch)
      for (size_t k = 0; k < d; ++k)
        EXPECT_EQ(rec.sweeps[i].at(static_cast<int>(ch), static_cast<int>(k)), static_cast<float>(run[(i * d + k) * c + ch]));
    EXPECT_DOUBLE_EQ(rec.positions[i].x, 500000.0 + i);
    EXPECT_DOUBLE_EQ(rec.positions[i].y, 4000000.0 + i);
    EXPECT_NEAR(rec.positions[i].yaw, M_PI / 4.0, 1e-9);
  }
  EXPECT_NEAR(rec.sweeps[0].channel_spacing_m, 0.1, 1e-9);
  EXPECT_EQ(rec.crs, "UTM");
  // A UTM file that does not match the run is refused.
  writeNpy(dir.file("run_UTM_point.npy"), {n - 1, c, 2}, std::vector<double>((n - 1) * c * 2, 1.0));
  EXPECT_THROW(readGrounded(dir.file("run.npy"), opt), ImportError);
}

TEST(Importer, PositionsOptionIsRefusedWhereItCannotApply) {
  // A positions table now places any format's traces (placement.hpp); what stays refused
  // by name is a table with --no-positions, and a .npy of channel points off GROUNDED.
  TempDir dir;
  std::vector<uint8_t> b(2 * 4 * 3, 0);
  edenet::test::writeBytes(dir.file("x.rd3"), b);
  edenet::test::writeText(dir.file("x.rad"), "SAMPLES:4\nFREQUENCY:1000.0\nTIME INTERVAL: 0.5\n");
  edenet::test::writeText(dir.file("points.txt"), "trace,E,N\n0,1,2\n2,3,4\n");
  ImportOptions opt;
  opt.positions_file = dir.file("points.txt");
  opt.no_positions = true;
  try {
    importRecording(Format::kMala, dir.file("x.rd3"), opt);
    FAIL();
  } catch (const ImportError& e) {
    EXPECT_EQ(e.field(), "--no-positions");
  }
  opt.no_positions = false;
  opt.positions_file = dir.file("points.npy");
  try {
    importRecording(Format::kMala, dir.file("x.rd3"), opt);
    FAIL();
  } catch (const ImportError& e) {
    EXPECT_EQ(e.field(), "--positions");
  }
  EXPECT_EQ(parseFormat("rd7"), Format::kMala);
  EXPECT_EQ(parseFormat("ipr"), Format::kIpr);
  EXPECT_THROW(parseFormat("segy"), std::invalid_argument);
}
