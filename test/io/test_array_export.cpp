// The .npy export folder: contents read back with the project's own reader, meta.json
// facts, and atomicity (an existing or failed target is never half-written).
#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/io/array_export.hpp"
#include "edenet_localization/io/npy.hpp"
#include "io_test_support.hpp"

using namespace edenet::io;

namespace {
GprRecording sample(int n) {
  GprRecording rec;
  for (int i = 0; i < n; ++i) {
    edenet::Sweep s;
    s.stamp = 100.0 + i * 0.5;
    s.channels = 2;
    s.samples = 3;
    s.sample_interval_ns = 0.125;
    s.channel_spacing_m = 0.2;
    for (int k = 0; k < 6; ++k) s.data.push_back(static_cast<float>(i * 10 + k) - 0.5f);
    rec.sweeps.push_back(s);
    TracePosition p;
    p.valid = i != 1;
    p.x = 47.5 + i, p.y = 8.25, p.z = 400.0;
    rec.positions.push_back(p);
  }
  rec.position_kind = PositionKind::kGeodetic;
  rec.crs = "WGS84";
  rec.metadata["antenna"] = "say \"400MHz\"";
  return rec;
}
}  // namespace

TEST(ArrayExport, WritesArraysAndMeta) {
  edenet::test::TempDir dir;
  const GprRecording rec = sample(4);
  writeArrayExport(dir.file("out"), rec);
  const NpyArray data = NpyArray::load(dir.file("out/data.npy"));
  EXPECT_EQ(data.descr(), "<f4");
  EXPECT_EQ(data.shape(), (std::vector<size_t>{4, 2, 3}));
  EXPECT_EQ(data.at({3, 1, 2}), rec.sweeps[3].at(1, 2));
  const NpyArray stamps = NpyArray::load(dir.file("out/stamps.npy"));
  EXPECT_EQ(stamps.atFlat(3), 101.5);
  const NpyArray pos = NpyArray::load(dir.file("out/positions.npy"));
  EXPECT_EQ(pos.shape(), (std::vector<size_t>{4, 5}));
  EXPECT_EQ(pos.at({1, 0}), 0.0);  // invalid
  EXPECT_EQ(pos.at({2, 0}), 1.0);
  EXPECT_EQ(pos.at({2, 1}), 49.5);
  EXPECT_TRUE(std::isnan(pos.at({2, 4})));  // no yaw given
  const std::vector<uint8_t> meta_bytes = edenet::test::readBytes(dir.file("out/meta.json"));
  const std::string meta(meta_bytes.begin(), meta_bytes.end());
  EXPECT_NE(meta.find("\"sample_interval_ns\": 0.125"), std::string::npos) << meta;
  EXPECT_NE(meta.find("\"position_kind\": \"geodetic\""), std::string::npos);
  EXPECT_NE(meta.find("\"antenna\": \"say \\\"400MHz\\\"\""), std::string::npos);  // escaped
}

TEST(ArrayExport, RefusesExistingTargetAndMixedShapesLeavingNothing) {
  edenet::test::TempDir dir;
  GprRecording rec = sample(3);
  writeArrayExport(dir.file("out"), rec);
  EXPECT_THROW(writeArrayExport(dir.file("out"), rec), std::runtime_error);
  rec.sweeps[2].samples = 2;
  rec.sweeps[2].data.resize(4);
  EXPECT_THROW(writeArrayExport(dir.file("mixed"), rec), std::runtime_error);
  EXPECT_FALSE(edenet::test::exists(dir.file("mixed")));
}
