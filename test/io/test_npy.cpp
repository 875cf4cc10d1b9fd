// The .npy reader/writer: round trips in every supported dtype, Fortran order, and the
// header faults a damaged or foreign file shows.
#include <gtest/gtest.h>

#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/npy.hpp"
#include "io_test_support.hpp"

using namespace edenet::io;

namespace {
// A valid 3-element .npy and the ImportError field of reading a damaged copy of it.
struct DamagedNpy {
  edenet::test::TempDir dir;
  std::vector<uint8_t> good;
  size_t header_size = 0;
  DamagedNpy() {
    writeNpy(dir.file("ok.npy"), {3}, std::vector<float>{1, 2, 3});
    good = edenet::test::readBytes(dir.file("ok.npy"));
    header_size = good[8];
  }
  std::string fieldOf(const std::vector<uint8_t>& bytes) const {
    edenet::test::writeBytes(dir.file("bad.npy"), bytes);
    try {
      NpyArray::load(dir.file("bad.npy"));
    } catch (const ImportError& e) {
      return e.field();
    }
    return "(no error)";
  }
  // The good file with its header dict replaced by `h` (padded to the same length).
  std::vector<uint8_t> withHeader(std::string h) const {
    h.resize(header_size, ' ');
    std::vector<uint8_t> b = good;
    std::copy(h.begin(), h.end(), b.begin() + 10);
    return b;
  }
};
}  // namespace

TEST(Npy, FloatAndDoubleRoundTrip) {
  edenet::test::TempDir dir;
  const std::vector<float> f = {1.5f, -2.25f, 3e7f, -0.f, 5.f, 6.f};
  writeNpy(dir.file("f.npy"), {2, 3}, f);
  const NpyArray a = NpyArray::load(dir.file("f.npy"));
  EXPECT_EQ(a.descr(), "<f4");
  EXPECT_EQ(a.shape(), (std::vector<size_t>{2, 3}));
  for (size_t k = 0; k < f.size(); ++k) EXPECT_EQ(a.atFlat(k), f[k]);
  EXPECT_EQ(a.at({1, 2}), 6.0);
  const std::vector<double> d = {1e-300, 12345.678901234567};
  writeNpy(dir.file("d.npy"), {2}, d);
  const NpyArray b = NpyArray::load(dir.file("d.npy"));
  EXPECT_EQ(b.shape(), (std::vector<size_t>{2}));
  EXPECT_EQ(b.atFlat(0), d[0]);
  EXPECT_EQ(b.atFlat(1), d[1]);
  // The header is 64-byte aligned as NumPy writes it (data starts at a multiple of 64).
  EXPECT_EQ((edenet::test::readBytes(dir.file("d.npy")).size() - 16) % 64, 0u);
}

TEST(Npy, IntegerTypesAndFortranOrder) {
  edenet::test::TempDir dir;
  const uint8_t u8[] = {0, 255, 7, 8};
  writeNpyRaw(dir.file("u1.npy"), "|u1", {4}, u8, sizeof(u8));
  EXPECT_EQ(NpyArray::load(dir.file("u1.npy")).atFlat(1), 255.0);
  const int16_t i16[] = {-32768, 32767};
  writeNpyRaw(dir.file("i2.npy"), "<i2", {2}, i16, sizeof(i16));
  EXPECT_EQ(NpyArray::load(dir.file("i2.npy")).atFlat(0), -32768.0);
  const int64_t i64[] = {-5, 1LL << 40};
  writeNpyRaw(dir.file("i8.npy"), "<i8", {2}, i64, sizeof(i64));
  EXPECT_EQ(NpyArray::load(dir.file("i8.npy")).atFlat(1), static_cast<double>(1LL << 40));
  // Fortran order: storage is column-major; at() still takes C-order indices.
  const int32_t col_major[] = {1, 4, 2, 5, 3, 6};  // the 2x3 matrix [[1,2,3],[4,5,6]]
  writeNpyRaw(dir.file("fo.npy"), "<i4", {2, 3}, col_major, sizeof(col_major), true);
  const NpyArray a = NpyArray::load(dir.file("fo.npy"));
  EXPECT_TRUE(a.fortranOrder());
  for (size_t k = 0; k < 6; ++k) EXPECT_EQ(a.atFlat(k), static_cast<double>(k + 1));
}

TEST(Npy, MalformedHeadersNameTheField) {
  const DamagedNpy npy;
  const std::vector<uint8_t>& good = npy.good;
  const auto fieldOf = [&npy](const std::vector<uint8_t>& bytes) { return npy.fieldOf(bytes); };
  const auto withHeader = [&npy](const std::string& h) { return npy.withHeader(h); };
  std::vector<uint8_t> b = good;
  b[1] = 'X';
  EXPECT_EQ(fieldOf(b), "npy magic");
  b = good;
  b[6] = 9;
  EXPECT_EQ(fieldOf(b), "npy version");
  b = good;
  b[8] = 0xF0, b[9] = 0xFF;
  EXPECT_EQ(fieldOf(b), "npy header");  // header length past the end
  EXPECT_EQ(fieldOf(withHeader("{'descr': '>f4', 'fortran_order': False, 'shape': (3,), }")), "npy header 'descr'");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<c8', 'fortran_order': False, 'shape': (3,), }")), "npy header 'descr'");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'fortran_order': Maybe, 'shape': (3,), }")), "npy header 'fortran_order'");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }")), "npy data");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (x,), }")), "npy header 'shape'");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (99999999999,99999999999), }")),
            "npy header 'shape'");
  EXPECT_EQ(fieldOf(withHeader("{'fortran_order': False, 'shape': (3,), }")), "npy header 'descr'");
  EXPECT_EQ(fieldOf(std::vector<uint8_t>(good.begin(), good.end() - 1)), "npy data");  // truncated
}

TEST(Npy, ReadsWhatNumpyWrote) {
  // Bytes of np.save(f, np.array([[1, 2], [3, 4]], dtype='<i2')) with NumPy 1.24
  // (/usr/bin/python3): version 1.0, header padded with spaces to 118 bytes + '\n'.
  std::string header = "{'descr': '<i2', 'fortran_order': False, 'shape': (2, 2), }";
  header.append(117 - header.size(), ' ');
  header += '\n';
  std::vector<uint8_t> bytes = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<uint8_t>(header.size()), 0};
  bytes.insert(bytes.end(), header.begin(), header.end());
  for (int16_t v : {1, 2, 3, 4}) edenet::test::put<int16_t>(&bytes, bytes.size(), v);
  const NpyArray a = NpyArray::parse(ByteBuffer("np.npy", bytes));
  EXPECT_EQ(a.shape(), (std::vector<size_t>{2, 2}));
  EXPECT_EQ(a.at({1, 0}), 3.0);
}

TEST(Npy, WriterMatchesNumpyByteForByte) {
  // np.save of the same [[1, 2], [3, 4]] '<i2' array is 136 bytes: magic, 1.0, header
  // length 118 (0x76), the dict padded with spaces, '\n', then 8 data bytes.
  edenet::test::TempDir dir;
  const int16_t v[] = {1, 2, 3, 4};
  writeNpyRaw(dir.file("w.npy"), "<i2", {2, 2}, v, sizeof(v));
  const std::vector<uint8_t> b = edenet::test::readBytes(dir.file("w.npy"));
  ASSERT_EQ(b.size(), 136u);
  EXPECT_EQ(b[8], 0x76);
  std::string numpy_header = "{'descr': '<i2', 'fortran_order': False, 'shape': (2, 2), }";
  numpy_header.append(117 - numpy_header.size(), ' ');
  EXPECT_EQ(std::string(b.begin() + 10, b.begin() + 128), numpy_header + "\n");
  EXPECT_EQ(b[128], 1);  // first element, little-endian
}

TEST(Npy, RepeatedKeysAndMinorVersionsAreRefused) {
  // numpy's header is a Python dict literal: a repeated key means its last value (numpy
  // reads it with ast.literal_eval), a substring search the first. Neither guess is
  // safe, so the header is refused; numpy itself only reads versions 1.0, 2.0 and 3.0.
  const DamagedNpy npy;
  const std::vector<uint8_t>& good = npy.good;
  const auto fieldOf = [&npy](const std::vector<uint8_t>& bytes) { return npy.fieldOf(bytes); };
  const auto withHeader = [&npy](const std::string& h) { return npy.withHeader(h); };
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (3,), 'shape': (1,), }")),
            "npy header 'shape'");
  EXPECT_EQ(fieldOf(withHeader("{'shape': (1,), 'descr': '<f4', 'fortran_order': False, 'shape': (3,), }")),
            "npy header 'shape'");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'descr': '<i4', 'fortran_order': False, 'shape': (3,), }")),
            "npy header 'descr'");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'fortran_order': False, 'shape': (3,), 'extra': 1, }")),
            "npy header 'extra'");
  EXPECT_EQ(fieldOf(withHeader("{'descr': '<f4', 'fortran_order': False, }")), "npy header 'shape'");
  EXPECT_EQ(fieldOf(withHeader("{'shape': (3,), 'fortran_order': False, 'descr': '<f4'}")), "(no error)");  // any order
  std::vector<uint8_t> b = good;
  b[7] = 255;  // version (1, 255)
  EXPECT_EQ(fieldOf(b), "npy version");
  b[6] = 2, b[7] = 1;
  EXPECT_EQ(fieldOf(b), "npy version");
}
