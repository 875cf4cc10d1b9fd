// The readers against measured files no one in the project wrote. Facts come from
// ../shared/data/real/README.md; sample values were read independently with
//   /usr/bin/python3 + numpy: np.fromfile(path, dtype, offset).reshape(traces, -1)
// (DZT: '<u2' at offset 1024 minus 32768, or '<i4' at offset 131072; DT1: uint8 records of
// 128 + 2*nsamp bytes, bytes 128.. viewed as '<i2'; RD3: '<i2') and copied here.
#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/io/dt1.hpp"
#include "edenet_localization/io/dzt.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/io/mala.hpp"
#include "io_test_support.hpp"

using namespace edenet::io;

TEST(RealDzt, Sir3000DistanceTriggered16Bit) {
  IOTEST_REQUIRE_REAL(real);
  ImportOptions opt;
  opt.positions_file = real + "/NSGeophysics_GPRPy/GSSI/FILE____032.txt";
  const GprRecording rec = readDzt(real + "/NSGeophysics_GPRPy/GSSI/FILE____032.DZT", opt);
  ASSERT_EQ(rec.sweeps.size(), 1040u);
  const edenet::Sweep& s0 = rec.sweeps[0];
  EXPECT_EQ(s0.channels, 1);
  EXPECT_EQ(s0.samples, 512);
  EXPECT_DOUBLE_EQ(s0.sample_interval_ns, 48.0 / 512.0);  // 48 ns range
  EXPECT_EQ(rec.metadata.at("trigger"), "distance");
  EXPECT_EQ(rec.metadata.at("antenna"), "400MHz");
  // Header creation date 2017-03-21 00:36:46 UTC (Python datetime), then 100 scans/s.
  EXPECT_DOUBLE_EQ(s0.stamp, 1490056606.0);
  EXPECT_NEAR(rec.sweeps[1039].stamp - s0.stamp, 10.39, 1e-6);
  // Offset binary: raw u16 - 32768 (numpy: trace 500 samples 100..103, trace 1039 sample 511).
  EXPECT_EQ(rec.sweeps[500].data[100], 52.f);
  EXPECT_EQ(rec.sweeps[500].data[101], 162.f);
  EXPECT_EQ(rec.sweeps[500].data[102], 294.f);
  EXPECT_EQ(rec.sweeps[500].data[103], 528.f);
  EXPECT_EQ(rec.sweeps[1039].data[511], 757.f);
  // Samples 0-1 (trace number 500, mark word) replaced by sample 2.
  EXPECT_EQ(rec.sweeps[500].data[0], rec.sweeps[500].data[2]);
  EXPECT_EQ(rec.sweeps[500].data[1], rec.sweeps[500].data[2]);
  // numpy: np.nonzero(raw[:, 1]) -> every 100th trace carries a mark word.
  EXPECT_EQ(rec.metadata.at("marks"), "11");
  EXPECT_EQ(rec.metadata.at("mark_traces"), "0 100 200 300 400 500 600 700 800 900 1000");
  // 50 scans/m: local x = i / 50 m; elevation from the profile's first row (0 m, 18.749 m).
  ASSERT_EQ(rec.position_kind, PositionKind::kLocal);
  ASSERT_EQ(rec.positions.size(), 1040u);
  EXPECT_TRUE(rec.positions[0].valid);
  EXPECT_DOUBLE_EQ(rec.positions[0].z, 18.749);
  EXPECT_NEAR(rec.positions[1039].x, 20.78, 1e-9);
  EXPECT_NEAR(rec.positions[1].x - rec.positions[0].x, 0.02, 1e-12);
}

TEST(RealDzt, KeepHeaderSamplesShowsTraceNumbers) {
  IOTEST_REQUIRE_REAL(real);
  ImportOptions opt;
  opt.keep_header_samples = true;
  const GprRecording rec = readDzt(real + "/NSGeophysics_GPRPy/GSSI/FILE____032.DZT", opt);
  EXPECT_EQ(rec.sweeps[500].data[0], 500.f - 32768.f);  // trace number word, offset binary
  EXPECT_EQ(rec.sweeps[0].data[1], 25600.f - 32768.f);  // the mark word of trace 0
}

TEST(RealDzt, Sir4000TimeTriggered32BitWithDzg) {
  IOTEST_REQUIRE_REAL(real);
  const GprRecording rec = readDzt(real + "/dlilien_ImpDAR/test_gssi.DZT", ImportOptions{});
  ASSERT_EQ(rec.sweeps.size(), 345u);  // (2957312 - 131072) / (2048 * 4): rh_data = 128 blocks
  EXPECT_EQ(rec.sweeps[0].samples, 2048);
  EXPECT_DOUBLE_EQ(rec.sweeps[0].sample_interval_ns, 2300.0 / 2048.0);
  EXPECT_EQ(rec.metadata.at("trigger"), "time");
  EXPECT_DOUBLE_EQ(rec.sweeps[0].stamp, 1513466666.0);  // 2017-12-16 23:24:26 UTC
  EXPECT_NEAR(rec.sweeps[24].stamp - rec.sweeps[0].stamp, 1.0, 1e-9);  // 24 scans/s
  EXPECT_EQ(rec.sweeps[100].data[1000], 73216.f);  // numpy '<i4' trace 100 samples 1000..1003
  EXPECT_EQ(rec.sweeps[100].data[1003], 72576.f);
  EXPECT_EQ(rec.sweeps[344].data[2047], 73088.f);
  // 14 fixes at scans 23..335, all 4739.2552 N 12218.5815 W, quality 0, no altitude.
  ASSERT_EQ(rec.position_kind, PositionKind::kGeodetic);
  EXPECT_EQ(rec.validPositions(), 313u);
  EXPECT_FALSE(rec.positions[22].valid);  // before the first fix: not extrapolated
  EXPECT_TRUE(rec.positions[23].valid);
  EXPECT_TRUE(rec.positions[335].valid);
  EXPECT_FALSE(rec.positions[336].valid);
  EXPECT_NEAR(rec.positions[100].x, 47.0 + 39.2552 / 60.0, 1e-12);
  EXPECT_NEAR(rec.positions[100].y, -(122.0 + 18.5815 / 60.0), 1e-12);
  EXPECT_TRUE(std::isnan(rec.positions[100].z));
  EXPECT_EQ(rec.positions[100].fix_status, kFixNone);
}

TEST(RealDt1, PulseEkkoFeetWithSparseGps) {
  IOTEST_REQUIRE_REAL(real);
  const std::string dir = real + "/NSGeophysics_GPRPy/SnS_ComOffs/";
  ImportOptions opt;
  opt.positions_file = dir + "GPS.xyz";
  const GprRecording rec = readDt1(dir + "XLINE00.DT1", opt);
  ASSERT_EQ(rec.sweeps.size(), 531u);
  EXPECT_EQ(rec.sweeps[0].samples, 1500);
  EXPECT_DOUBLE_EQ(rec.sweeps[0].sample_interval_ns, 1200.0 / 1500.0);
  EXPECT_EQ(rec.sweeps[0].data[0], -279.f);  // numpy '<i2' after the 128-byte header
  EXPECT_EQ(rec.sweeps[0].data[2], -143.f);
  EXPECT_EQ(rec.sweeps[530].data[1499], -135.f);
  // HD date 2017-04-10 + header[23] time of day 38177.227 s (float32).
  EXPECT_NEAR(rec.sweeps[0].stamp, 1491782400.0 + 38177.227, 2e-3);
  // GPS points placed by fraction of the line: first and last trace on the end points.
  ASSERT_EQ(rec.position_kind, PositionKind::kProjected);
  EXPECT_EQ(rec.validPositions(), 531u);
  EXPECT_NEAR(rec.positions[0].x, 267918.654, 1e-6);
  EXPECT_NEAR(rec.positions[0].y, 4178496.403, 1e-6);
  EXPECT_NEAR(rec.positions[530].x, 267826.945, 1e-6);  // last GPS.xyz row
  EXPECT_NEAR(rec.positions[530].y, 4178786.927, 1e-6);
  EXPECT_NEAR(rec.positions[530].z, 1224.331250846693, 1e-6);
}

TEST(RealDt1, PositionsWithoutGpsAreFeetConvertedToMetres) {
  IOTEST_REQUIRE_REAL(real);
  const GprRecording rec = readDt1(real + "/NSGeophysics_GPRPy/SnS_ComOffs/XLINE00.DT1", ImportOptions{});
  ASSERT_EQ(rec.position_kind, PositionKind::kLocal);
  EXPECT_NEAR(rec.positions[1].x - rec.positions[0].x, 2 * 0.3048, 1e-6);  // 2 ft step
  EXPECT_NEAR(rec.positions[530].x, 1060 * 0.3048, 1e-4);                 // 323 m line
}

TEST(RealDt1, FrenkeLinesWithPerTraceTopo) {
  IOTEST_REQUIRE_REAL(real);
  const std::string dir = real + "/emanuelhuber_RGPR_gh-pages/2014_04_25_frenke/";
  const size_t traces[] = {223, 46, 275, 360, 445};
  for (int line = 0; line < 5; ++line) {
    const std::string name = "LINE0" + std::to_string(line);
    ImportOptions opt;
    opt.positions_file = dir + "coord/topo/" + name + ".txt";
    const GprRecording rec = readDt1(dir + "rawGPR/" + name + ".DT1", opt);
    ASSERT_EQ(rec.sweeps.size(), traces[line]) << name;
    EXPECT_EQ(rec.sweeps[0].samples, 1000) << name;
    EXPECT_DOUBLE_EQ(rec.sweeps[0].sample_interval_ns, 0.4) << name;  // 400 ns / 1000
    EXPECT_EQ(rec.validPositions(), traces[line]) << name;
  }
  ImportOptions opt;
  opt.positions_file = dir + "coord/topo/LINE00.txt";
  const GprRecording rec = readDt1(dir + "rawGPR/LINE00.DT1", opt);
  EXPECT_EQ(rec.sweeps[111].data[500], -924.f);  // numpy
  EXPECT_EQ(rec.sweeps[222].data[999], -929.f);
  EXPECT_DOUBLE_EQ(rec.positions[0].x, 2622172.58);  // first topo row (LV95)
  EXPECT_DOUBLE_EQ(rec.positions[0].z, 346.7);
  EXPECT_DOUBLE_EQ(rec.positions[222].x, 2622229.68);  // last row
  EXPECT_DOUBLE_EQ(rec.positions[222].y, 1256905.16);
  const GprRecording local = readDt1(dir + "rawGPR/LINE00.DT1", ImportOptions{});
  EXPECT_NEAR(local.positions[1].x - local.positions[0].x, 0.25, 1e-6);  // 0.25 m step
  EXPECT_NEAR(local.sweeps[0].stamp, 1398384000.0 + 32161.293, 2e-3);    // 2014-04-25 + tod
}

TEST(RealMala, TenColumnRd3WithCor) {
  IOTEST_REQUIRE_REAL(real);
  const GprRecording rec = readMala(real + "/dlilien_ImpDAR/ten_col.rd3", ImportOptions{});
  ASSERT_EQ(rec.sweeps.size(), 10u);  // 10240 / (2 * 512)
  EXPECT_EQ(rec.sweeps[0].samples, 512);
  EXPECT_DOUBLE_EQ(rec.sweeps[0].sample_interval_ns, 1000.0 / 2426.187744);
  EXPECT_NEAR(rec.sweeps[1].stamp - rec.sweeps[0].stamp, 0.1, 1e-12);  // TIME INTERVAL 0.1 s
  EXPECT_EQ(rec.sweeps[0].data[0], 2062.f);  // numpy '<i2'
  EXPECT_EQ(rec.sweeps[5].data[257], 2066.f);
  EXPECT_EQ(rec.sweeps[9].data[511], 2056.f);
  // .COR trace numbers 7, 18, 27 (1-based): only traces 6..9 lie inside the fixes.
  ASSERT_EQ(rec.position_kind, PositionKind::kGeodetic);
  EXPECT_EQ(rec.validPositions(), 4u);
  EXPECT_FALSE(rec.positions[5].valid);
  EXPECT_DOUBLE_EQ(rec.positions[6].x, 75.63203);
  EXPECT_DOUBLE_EQ(rec.positions[6].y, -35.98767333333);
  EXPECT_DOUBLE_EQ(rec.positions[6].z, 2663.65);
}

TEST(RealFiles, FormatDetectedFromExtension) {
  IOTEST_REQUIRE_REAL(real);
  EXPECT_EQ(detectFormat(real + "/dlilien_ImpDAR/test_gssi.DZT"), Format::kDzt);
  EXPECT_EQ(detectFormat(real + "/dlilien_ImpDAR/ten_col.rd3"), Format::kMala);
  EXPECT_EQ(detectFormat(real + "/NSGeophysics_GPRPy/SnS_ComOffs/XLINE00.DT1"), Format::kDt1);
  EXPECT_THROW(detectFormat(real + "/dlilien_ImpDAR/ten_col.rad"), ImportError);
}
