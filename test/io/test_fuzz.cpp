// Damaged files: every real file truncated at many points and with header bytes
// flipped. A reader may only ever return a complete, valid recording or throw
// ImportError; any other exception, or a crash, fails (run under ASan for memory faults).
#include <gtest/gtest.h>

#include <functional>

#include "edenet_localization/io/importer.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/npy.hpp"
#include "format_writers.hpp"

using namespace edenet::io;
using edenet::test::TempDir;

namespace {
enum class Outcome { kValid, kImportError };

Outcome attempt(Format format, const std::string& path, const ImportOptions& opt, const std::string& what) {
  try {
    const GprRecording rec = importRecording(format, path, opt);
    EXPECT_FALSE(rec.sweeps.empty()) << what;
    return Outcome::kValid;
  } catch (const ImportError& e) {
    EXPECT_FALSE(e.field().empty()) << what;
    EXPECT_NE(std::string(e.what()).find(e.file()), std::string::npos) << what;
    return Outcome::kImportError;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": not an ImportError: " << e.what();
  }
  return Outcome::kImportError;
}

// Sizes to cut a file of `size` bytes at: the first bytes one by one, the header
// boundaries, and 48 points spread over the rest.
std::vector<size_t> cutPoints(size_t size, std::initializer_list<size_t> extra) {
  std::vector<size_t> cuts;
  for (size_t k = 0; k < 40 && k < size; ++k) cuts.push_back(k);
  for (size_t e : extra)
    for (size_t d : {e - 1, e, e + 1})
      if (d < size) cuts.push_back(d);
  for (size_t k = 1; k < 48; ++k) cuts.push_back(size * k / 48);
  cuts.push_back(size - 1);
  return cuts;
}

// Copies `files` (real paths) into `dir` under their base names; returns the copies.
std::vector<std::string> stage(const TempDir& dir, const std::vector<std::string>& files) {
  std::vector<std::string> out;
  for (const std::string& f : files) {
    const std::string copy = dir.file(f.substr(f.find_last_of('/') + 1));
    edenet::test::copyFile(f, copy);
    out.push_back(copy);
  }
  return out;
}

/// Truncates `victim` at every cut point (then restores it); `valid_ok(size)` says at which
/// sizes a shorter but complete file is a legitimate result.
void truncations(Format format, const std::string& data, const std::string& victim, const ImportOptions& opt,
                 std::initializer_list<size_t> extra, const std::function<bool(size_t)>& valid_ok) {
  const std::vector<uint8_t> original = edenet::test::readBytes(victim);
  ASSERT_FALSE(original.empty());
  ASSERT_EQ(attempt(format, data, opt, "intact " + victim), Outcome::kValid);
  for (size_t cut : cutPoints(original.size(), extra)) {
    edenet::test::writeBytes(victim, original, cut);
    const Outcome o = attempt(format, data, opt, victim + " cut at " + std::to_string(cut));
    if (o == Outcome::kValid) {
      EXPECT_TRUE(valid_ok(cut)) << victim << " cut at " << cut << " read as a valid recording";
    }
  }
  edenet::test::writeBytes(victim, original);
}

/// Sets each byte of [0, header) to ~b and to 0xFF, and every 31st byte up to `span` to ~b.
void flips(Format format, const std::string& data, const std::string& victim, const ImportOptions& opt, size_t header,
           size_t span) {
  const std::vector<uint8_t> original = edenet::test::readBytes(victim);
  std::vector<uint8_t> bytes = original;
  for (size_t k = 0; k < span && k < bytes.size(); k += k < header ? 1 : 31) {
    for (uint8_t v : {static_cast<uint8_t>(~original[k]), uint8_t{0xFF}}) {
      if (k >= header && v == 0xFF) continue;
      bytes[k] = v;
      edenet::test::writeBytes(victim, bytes);
      attempt(format, data, opt, victim + " byte " + std::to_string(k) + " = " + std::to_string(v));
    }
    bytes[k] = original[k];
  }
  edenet::test::writeBytes(victim, original);
}
}  // namespace

TEST(Fuzz, DztSir3000) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const auto f = stage(dir, {real + "/NSGeophysics_GPRPy/GSSI/FILE____032.DZT", real + "/NSGeophysics_GPRPy/GSSI/FILE____032.txt"});
  ImportOptions opt;
  opt.positions_file = f[1];
  // A DZT has no scan count: a cut exactly at a scan boundary is a shorter valid file.
  const auto boundary = [](size_t n) { return n > 1024 && (n - 1024) % 1024 == 0; };
  truncations(Format::kDzt, f[0], f[0], opt, {1024, 2048}, boundary);
  truncations(Format::kDzt, f[0], f[1], opt, {}, [](size_t) { return true; });  // fewer profile rows
  flips(Format::kDzt, f[0], f[0], opt, 128, 1024);
}

TEST(Fuzz, DztSir4000WithDzg) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const auto f = stage(dir, {real + "/dlilien_ImpDAR/test_gssi.DZT", real + "/dlilien_ImpDAR/test_gssi.DZG"});
  const auto boundary = [](size_t n) { return n > 131072 && (n - 131072) % 8192 == 0; };
  truncations(Format::kDzt, f[0], f[0], {}, {1024, 131072}, boundary);
  truncations(Format::kDzt, f[0], f[1], {}, {}, [](size_t) { return true; });  // fewer fixes, or a bad one
  flips(Format::kDzt, f[0], f[0], {}, 128, 1024);
  flips(Format::kDzt, f[0], f[1], {}, 200, 1004);
}

TEST(Fuzz, Dt1PulseEkkoWithGps) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const std::string src = real + "/NSGeophysics_GPRPy/SnS_ComOffs/";
  const auto f = stage(dir, {src + "XLINE00.DT1", src + "XLINE00.HD", src + "GPS.xyz"});
  ImportOptions opt;
  opt.positions_file = f[2];
  const auto never = [](size_t) { return false; };  // the HD gives the trace count
  truncations(Format::kDt1, f[0], f[0], opt, {128, 3128}, never);
  // The HD is complete enough once its last required key (POSITION UNITS) is whole.
  const std::vector<uint8_t> hd_bytes = edenet::test::readBytes(f[1]);
  const std::string hd(hd_bytes.begin(), hd_bytes.end());
  const size_t units_end = hd.find("POSITION UNITS     = ft") + std::string("POSITION UNITS     = ft").size();
  truncations(Format::kDt1, f[0], f[1], opt, {}, [units_end](size_t n) { return n >= units_end; });
  truncations(Format::kDt1, f[0], f[2], opt, {}, [](size_t) { return true; });  // fewer GPS points
  flips(Format::kDt1, f[0], f[0], opt, 128, 3128 + 128);
  flips(Format::kDt1, f[0], f[1], opt, 300, 749);
}

TEST(Fuzz, Dt1FrenkeWithTopo) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const std::string src = real + "/emanuelhuber_RGPR_gh-pages/2014_04_25_frenke/";
  const auto f = stage(dir, {src + "rawGPR/LINE01.DT1", src + "rawGPR/LINE01.HD", src + "coord/topo/LINE01.txt"});
  ImportOptions opt;
  opt.positions_file = f[2];
  truncations(Format::kDt1, f[0], f[0], opt, {128, 2128}, [](size_t) { return false; });
  // Fewer topo rows than traces turns them into sparse points: still a valid result.
  truncations(Format::kDt1, f[0], f[2], opt, {}, [](size_t) { return true; });
  flips(Format::kDt1, f[0], f[0], opt, 128, 2128 + 128);
}

TEST(Fuzz, MalaRd3WithRadAndCor) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const std::string src = real + "/dlilien_ImpDAR/";
  const auto f = stage(dir, {src + "ten_col.rd3", src + "ten_col.rad", src + "ten_col.cor"});
  truncations(Format::kMala, f[0], f[0], {}, {1024}, [](size_t) { return false; });  // LAST TRACE
  // A cut .rad may lose LAST TRACE or keys after SAMPLES (still readable) or SAMPLES itself.
  truncations(Format::kMala, f[0], f[1], {}, {}, [](size_t) { return true; });
  truncations(Format::kMala, f[0], f[2], {}, {}, [](size_t) { return true; });
  flips(Format::kMala, f[0], f[1], {}, 761, 761);
  flips(Format::kMala, f[0], f[2], {}, 224, 224);
}

TEST(Fuzz, IprBeachLine) {
  IOTEST_REQUIRE_REAL(real);
  TempDir dir;
  const std::string src = real + "/jhunziker_GPR_SEAL/beach/";
  const auto f = stage(dir, {src + "beach_0001_0.iprh", src + "beach_0001_0.iprb"});
  const auto never = [](size_t) { return false; };  // LAST TRACE gives the trace count
  truncations(Format::kIpr, f[0], f[1], {}, {1404, 2808}, never);
  // A cut header may lose optional keys (STOP TIME: other stamps) and still read.
  truncations(Format::kIpr, f[0], f[0], {}, {}, [](size_t) { return true; });
  flips(Format::kIpr, f[0], f[0], {}, 520, 1200);
  flips(Format::kIpr, f[0], f[1], {}, 0, 4096);  // sample bytes: any value is a valid sample
}

TEST(Fuzz, SyntheticCmuAndGrounded) {
  TempDir dir;
  std::string meas;
  for (int i = 0; i < 20; ++i) meas += std::to_string(10 + i * 0.05) + ",1,-2,300,4000\n";
  edenet::test::writeText(dir.file("gpr_meas.csv"), meas);
  edenet::test::writeText(dir.file("ts_meas.csv"), "10.0,0,0,0\n11.0,1,1,0\n");
  ImportOptions opt;
  opt.sample_interval_ns = 0.1;
  truncations(Format::kCmu, dir.path(), dir.file("gpr_meas.csv"), opt, {}, [](size_t) { return true; });
  flips(Format::kCmu, dir.path(), dir.file("gpr_meas.csv"), opt, 200, 200);

  std::vector<float> run(6 * 5 * 3, 1.5f);
  writeNpy(dir.file("run.npy"), {6, 5, 3}, run);
  std::vector<double> utm;
  for (int i = 0; i < 6; ++i)
    for (int c = 0; c < 3; ++c) utm.insert(utm.end(), {100.0 + i, 200.0 - c});
  writeNpy(dir.file("run_UTM_point.npy"), {6, 3, 2}, utm);
  const auto never = [](size_t) { return false; };  // .npy sizes are exact
  truncations(Format::kGrounded, dir.file("run.npy"), dir.file("run.npy"), opt, {64, 128}, never);
  truncations(Format::kGrounded, dir.file("run.npy"), dir.file("run_UTM_point.npy"), opt, {64, 128}, never);
  flips(Format::kGrounded, dir.file("run.npy"), dir.file("run.npy"), opt, 128, 128);
}
