// The map file: exact round trip, atomic writes under SIGKILL, and every refusal.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "edenet_localization/map/h5_file.hpp"
#include "edenet_localization/map/map_file.hpp"

using edenet::DescriptorMap;
using edenet::MapExpectations;
using edenet::MapFileError;

namespace {

DescriptorMap makeMap(size_t n, int dim, unsigned seed, bool with_index) {
  DescriptorMap m;
  m.dim = dim;
  m.meta.utm_zone = 19;
  m.meta.northern = true;
  m.meta.weights_fingerprint = "weights-" + std::to_string(seed);
  m.meta.preprocessing = "remove_dc=1;depth_bins=64";
  m.meta.window_length = 100;
  m.meta.window_spacing_m = 0.05;
  m.meta.runs = {"sunny_a.bag", "sunny_b.bag"};
  m.meta.sources = {"ab12 /data/sunny_a.bag", "cd34 /data/sunny_b.bag"};
  m.meta.build_time = "2026-12-12T23:00:00Z";
  m.meta.builder = "test_map_file";
  m.meta.index.type = with_index ? "kdtree" : "linear";
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  std::vector<float> d(dim);
  for (size_t i = 0; i < n; ++i) {
    for (float& v : d) v = g(rng);
    m.add(d.data(), 330000.0 + 0.05 * i, 4690000.0 + 0.01 * i, i % 7 ? 0.1f * i : NAN, i % 2, 1e9 + i / 126.0);
  }
  if (with_index) {
    edenet::DescriptorIndex index(m.descriptors.data(), n, dim, m.meta.index);
    m.index_blob = index.serialize();
  }
  return m;
}

std::string tempPath(const std::string& name) {
  return "/tmp/edenet_test_" + std::to_string(getpid()) + "_" + name + ".h5";
}

void expectSame(const DescriptorMap& a, const DescriptorMap& b) {
  EXPECT_EQ(a.dim, b.dim);
  ASSERT_EQ(a.descriptorCount(), b.descriptorCount());
  EXPECT_TRUE(std::equal(a.descriptorData(), a.descriptorData() + a.descriptorCount(), b.descriptorData()));
  EXPECT_EQ(a.easting, b.easting);
  EXPECT_EQ(a.northing, b.northing);
  ASSERT_EQ(a.heading.size(), b.heading.size());
  for (size_t i = 0; i < a.heading.size(); ++i) {
    EXPECT_TRUE(a.heading[i] == b.heading[i] || (std::isnan(a.heading[i]) && std::isnan(b.heading[i])));
  }
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.index_blob, b.index_blob);
  EXPECT_EQ(a.meta.runs, b.meta.runs);
  EXPECT_EQ(a.meta.sources, b.meta.sources);
  EXPECT_EQ(a.meta.weights_fingerprint, b.meta.weights_fingerprint);
  EXPECT_EQ(a.meta.preprocessing, b.meta.preprocessing);
  EXPECT_EQ(a.meta.utm_zone, b.meta.utm_zone);
  EXPECT_EQ(a.meta.index.type, b.meta.index.type);
  EXPECT_EQ(a.meta.window_spacing_m, b.meta.window_spacing_m);
}

std::string errorOf(const std::string& path, const MapExpectations& expect = {}) {
  try {
    edenet::readMapFile(path, expect);
  } catch (const MapFileError& e) {
    return e.what();
  }
  return "";
}

// Where the raw bytes of a (contiguous) dataset start in the file.
haddr_t datasetOffset(const std::string& path, const char* name) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  const haddr_t offset = H5Dget_offset(set);
  H5Dclose(set);
  H5Fclose(file);
  return offset;
}

haddr_t descriptorsOffset(const std::string& path) { return datasetOffset(path, "descriptors"); }

}  // namespace

TEST(MapFile, RoundTripIsExactAndLoadsItsIndex) {
  const DescriptorMap map = makeMap(3000, 32, 1, true);
  const std::string path = tempPath("roundtrip");
  edenet::writeMapFile(path, map);
  const DescriptorMap back = edenet::readMapFile(path);
  expectSame(map, back);
  // The stored index loads over the loaded descriptors and finds an entry itself.
  edenet::DescriptorIndex index(back.descriptorData(), back.size(), back.dim, back.meta.index, back.index_blob);
  std::vector<edenet::Neighbor> nn;
  index.knn(back.descriptor(1234), 1, &nn);
  EXPECT_EQ(nn[0].index, 1234u);
  EXPECT_FLOAT_EQ(nn[0].distance, 0.0f);
  std::remove(path.c_str());
}

// The caller's settings check (edenet::mapMismatch for the localizer) sees the file's
// settings and descriptor size, and its answer refuses the map naming the file.
TEST(MapFile, RefusesAMapTheSettingsCheckRejects) {
  const DescriptorMap map = makeMap(50, 8, 2, false);
  const std::string path = tempPath("mismatch");
  edenet::writeMapFile(path, map);
  MapExpectations expect;
  std::string seen;
  expect.settings_check = [&](const edenet::MapMetadata& meta, int dim) {
    seen = meta.weights_fingerprint + " " + meta.preprocessing + " " + std::to_string(dim);
    return meta.weights_fingerprint == "weights-99" ? "" : "built with weights " + meta.weights_fingerprint;
  };
  const std::string e = errorOf(path, expect);
  EXPECT_EQ(seen, "weights-2 " + map.meta.preprocessing + " 8");
  EXPECT_NE(e.find("built with weights weights-2"), std::string::npos) << e;
  EXPECT_NE(e.find(path), std::string::npos) << e;
  expect.settings_check = [](const edenet::MapMetadata&, int) { return std::string(); };
  EXPECT_EQ(errorOf(path, expect), "");
  std::remove(path.c_str());
}

TEST(MapFile, DetectsFlippedBytesTruncationAndWrongVersion) {
  const DescriptorMap map = makeMap(500, 16, 3, false);
  const std::string path = tempPath("corrupt");
  edenet::writeMapFile(path, map);
  const haddr_t offset = descriptorsOffset(path);
  ASSERT_NE(offset, HADDR_UNDEF);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();

  std::string flipped = bytes;
  flipped[offset + 4 * 777 + 2] ^= 0x10;  // one bit of descriptor 48
  const std::string bad = tempPath("flipped");
  std::ofstream(bad, std::ios::binary) << flipped;
  EXPECT_NE(errorOf(bad).find("checksum mismatch"), std::string::npos) << errorOf(bad);

  for (size_t cut : {size_t(0), size_t(100), size_t(2048), bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(bad, std::ios::binary | std::ios::trunc) << bytes.substr(0, cut);
    const std::string e = errorOf(bad);
    EXPECT_NE(e.find("map file " + bad), std::string::npos) << "cut at " << cut << ": " << e;
  }

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t attr = H5Aopen(file, "version", H5P_DEFAULT);
  const double future = 99.0;
  H5Awrite(attr, H5T_NATIVE_DOUBLE, &future);
  H5Aclose(attr);
  H5Fclose(file);
  EXPECT_NE(errorOf(path).find("checksum mismatch"), std::string::npos) << errorOf(path);  // edited: the seal breaks
  edenet::sealMapFile(path);
  EXPECT_NE(errorOf(path).find("format version 99"), std::string::npos) << errorOf(path);
  EXPECT_NE(errorOf("/nonexistent/map.h5").find("cannot be read"), std::string::npos);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

// A writer killed at a random moment leaves either the old map or the new one, complete,
// and never a half-written file at the target path.
TEST(MapFile, KilledWriterNeverLeavesAHalfWrittenTarget) {
  const std::string path = tempPath("atomic");
  const DescriptorMap old_map = makeMap(100, 8, 4, false);
  edenet::writeMapFile(path, old_map);
  const DescriptorMap new_map = makeMap(200000, 64, 5, false);  // ~50 MB: takes a while
  std::mt19937 rng(11);
  int saw_old = 0, saw_new = 0, interrupted = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      edenet::writeMapFile(path, trial % 2 ? new_map : old_map);
      _exit(0);
    }
    usleep(std::uniform_int_distribution<int>(0, 300000)(rng));
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    // Killed mid-write: its temporary (<path>.tmp-XXXXXX, beside the target) is left behind.
    const std::filesystem::path target(path);
    bool left = false;
    for (const auto& entry : std::filesystem::directory_iterator(target.parent_path())) {
      if (entry.path().filename().string().rfind(target.filename().string() + ".tmp-", 0) != 0) continue;
      left = true;
      std::filesystem::remove(entry.path());
    }
    interrupted += left;
    const DescriptorMap now = edenet::readMapFile(path);  // must verify, whatever happened
    (now.size() == old_map.size() ? saw_old : saw_new) += 1;
    EXPECT_TRUE(now.size() == old_map.size() || now.size() == new_map.size());
  }
  EXPECT_EQ(saw_old + saw_new, 6);
  EXPECT_GE(interrupted, 2) << "the kills should land inside writes for this test to mean something";
  std::printf("killed writers: %d of 6 mid-write; target then held the old map %d times\n", interrupted, saw_old);
  edenet::writeMapFile(path, new_map);  // an uninterrupted write replaces it
  EXPECT_EQ(edenet::readMapFile(path).size(), new_map.size());
  std::remove(path.c_str());
}

TEST(MapFile, RefusesInconsistentMapsBeforeWriting) {
  DescriptorMap map = makeMap(10, 4, 6, false);
  map.run[3] = 7;  // no such run
  const std::string path = tempPath("inconsistent");
  EXPECT_THROW(edenet::writeMapFile(path, map), MapFileError);
  EXPECT_NE(access(path.c_str(), F_OK), 0) << "nothing may be left at the target";
}

// A map whose descriptors exceed 64 MiB is sealed in several chunks hashed on two threads:
// exact round trip, a flipped bit in any chunk and
// a cut inside the descriptors refused. The same file with the descriptors rewritten
// chunked and compressed takes the H5Dread path and still loads.
TEST(MapFile, LargeDescriptorsReadWhileHashingAndOtherLayouts) {
  const DescriptorMap map = makeMap(40000, 64, 4, false);  // 10.24 MB of descriptors
  const std::string path = tempPath("large");
  edenet::writeMapFile(path, map);
  expectSame(map, edenet::readMapFile(path));

  const haddr_t offset = descriptorsOffset(path);
  ASSERT_NE(offset, HADDR_UNDEF);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const size_t size = map.descriptors.size() * sizeof(float);
  const std::string bad = tempPath("large_bad");
  for (size_t at : {size_t(5), size / 2 + 3, size - 2}) {
    std::string flipped = bytes;
    flipped[offset + at] ^= 0x01;
    std::ofstream(bad, std::ios::binary | std::ios::trunc) << flipped;
    EXPECT_NE(errorOf(bad).find("checksum mismatch"), std::string::npos) << "byte " << at << ": " << errorOf(bad);
  }
  for (size_t cut : {offset + 4096, offset + size / 2, offset + size - 1}) {
    std::ofstream(bad, std::ios::binary | std::ios::trunc) << bytes.substr(0, cut);
    const std::string e = errorOf(bad);
    EXPECT_NE(e.find("map file " + bad), std::string::npos) << "cut at " << cut << ": " << e;
  }

  // Descriptors rewritten chunked + deflate: same bytes, another layout.
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Ldelete(file, "descriptors", H5P_DEFAULT), 0);
    const hsize_t dims[2] = {map.size(), 64}, chunk[2] = {1000, 64};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 2, chunk);
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(dcpl, 1);
    const hid_t set = H5Dcreate2(file, "descriptors", H5T_IEEE_F32LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    ASSERT_GE(H5Dwrite(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, map.descriptors.data()), 0);
    H5Dclose(set);
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Fclose(file);
  }
  edenet::sealMapFile(path);
  expectSame(map, edenet::readMapFile(path));
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

// writeMapFile's layout is mapped, not copied: the read map holds a read-only view of the
// file's bytes, equal to the copying read (H5Reader::floats) and to the written map, also
// past 32 MiB (a view of the sealed file's mapping). Copies share the view; it
// stays valid when the file is replaced by rename or removed; add() copies it first
// (copy-on-write) and the extended map writes and verifies.
TEST(MapFile, MappedDescriptorsEqualTheCopiedReadAndCopyOnWrite) {
  const DescriptorMap map = makeMap(140000, 64, 8, true);  // 35.8 MB of descriptors
  const std::string path = tempPath("mapped");
  edenet::writeMapFile(path, map);
  DescriptorMap back = edenet::readMapFile(path);
  ASSERT_TRUE(back.descriptorsAreView());
  EXPECT_TRUE(back.descriptors.empty());
  expectSame(map, back);
  const std::vector<float> copied =
      edenet::H5Reader(path, "map file").floats("descriptors", {map.size(), 64});
  ASSERT_EQ(copied.size(), back.descriptorCount());
  EXPECT_TRUE(std::equal(copied.begin(), copied.end(), back.descriptorData()));
  edenet::DescriptorIndex index(back.descriptorData(), back.size(), back.dim, back.meta.index, back.index_blob);
  std::vector<edenet::Neighbor> nn;
  index.knn(back.descriptor(99999), 1, &nn);
  EXPECT_EQ(nn[0].index, 99999u);

  const DescriptorMap shared = back;  // shares the view
  EXPECT_EQ(shared.descriptorData(), back.descriptorData());
  edenet::writeMapFile(path, makeMap(10, 64, 9, false));  // renamed over the mapped file
  EXPECT_EQ(edenet::readMapFile(path).size(), 10u);
  std::remove(path.c_str());
  expectSame(map, back);  // still the bytes that were read

  const std::vector<float> extra(64, 0.5f);
  back.add(extra.data(), 1.0, 2.0, 0.0f, 1, 3.0);
  back.add(back.descriptor(7), 1.0, 2.0, 0.0f, 1, 3.0);  // a row of the map itself
  EXPECT_FALSE(back.descriptorsAreView());
  ASSERT_EQ(back.size(), map.size() + 2);
  EXPECT_TRUE(std::equal(map.descriptorData(), map.descriptorData() + map.descriptorCount(), back.descriptorData()));
  EXPECT_TRUE(std::equal(extra.begin(), extra.end(), back.descriptor(map.size())));
  EXPECT_TRUE(std::equal(map.descriptor(7), map.descriptor(8), back.descriptor(map.size() + 1)));
  expectSame(map, shared);  // the copy keeps the view
  back.index_blob.clear();
  back.meta.index.type = "linear";
  edenet::writeMapFile(path, back);
  expectSame(back, edenet::readMapFile(path));
  std::remove(path.c_str());
}

TEST(MapFile, LoadsTheStoredIndexAlongsideTheChecksum) {
  // load_index: the stored FLANN index comes back loaded (once the seal held) and answers
  // exactly as one loaded from the bytes after
  // the read; without load_index, for a linear map, or once the descriptors change: none.
  const DescriptorMap map = makeMap(140000, 64, 11, true);
  const std::string path = tempPath("with_index");
  edenet::writeMapFile(path, map);
  edenet::MapExpectations with_index;
  with_index.load_index = true;
  DescriptorMap back = edenet::readMapFile(path, with_index);
  ASSERT_TRUE(back.descriptorsAreView());
  ASSERT_NE(back.index, nullptr);
  EXPECT_EQ(edenet::readMapFile(path).index, nullptr);
  const edenet::DescriptorIndex after(back.descriptorData(), back.size(), back.dim, back.meta.index, back.index_blob);
  std::vector<edenet::Neighbor> a, b;
  for (uint32_t i : {0u, 777u, 99999u, 139999u}) {
    back.index->knn(back.descriptor(i), 5, &a);
    after.knn(back.descriptor(i), 5, &b);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].index, b[k].index);
    EXPECT_EQ(a[0].index, i);
  }
  const std::vector<float> extra(64, 0.25f);
  back.add(extra.data(), 1.0, 2.0, 0.0f, 1, 3.0);
  EXPECT_EQ(back.index, nullptr);  // it pointed into the old descriptors
  std::remove(path.c_str());
  const DescriptorMap linear = makeMap(500, 16, 12, false);
  edenet::writeMapFile(path, linear);
  EXPECT_EQ(edenet::readMapFile(path, with_index).index, nullptr);
  std::remove(path.c_str());
}

// One changed byte in the stored FLANN index used to crash the reader: the index was
// parsed on the loader thread before the checksum was checked, and FLANN follows the
// bytes it reads (a wild read in KDTreeIndex::Node::serialize). Every mutant must now be
// refused by name by the seal, before libhdf5 or FLANN sees a byte.
TEST(MapFile, CorruptedIndexIsRefusedBeforeItIsParsed) {
  const DescriptorMap map = makeMap(3000, 32, 21, true);
  const std::string path = tempPath("index_ok");
  edenet::writeMapFile(path, map);
  const haddr_t offset = datasetOffset(path, "index");
  ASSERT_NE(offset, HADDR_UNDEF);
  const size_t size = map.index_blob.size();
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  edenet::MapExpectations with_index;
  with_index.load_index = true;
  const std::string bad = tempPath("index_bad");
  int refused = 0, mutants = 0;
  for (size_t k = 0; k < 200; ++k) {
    const size_t at = offset + k * (size - 1) / 199;
    for (const char value : {char(0x45), char(0x00), char(0xff)}) {
      std::string mutated = bytes;
      if (mutated[at] == value) continue;
      mutated[at] = value;
      ++mutants;
      std::ofstream(bad, std::ios::binary | std::ios::trunc) << mutated;
      const std::string e = errorOf(bad, with_index);
      refused += e.find("checksum mismatch") != std::string::npos;
      EXPECT_NE(e.find("map file " + bad), std::string::npos) << "byte " << at - offset << ": " << e;
    }
  }
  EXPECT_EQ(refused, mutants);
  // An unsealed file (another writer, an older format) is refused before it is parsed.
  std::string unsealed = bytes;
  unsealed[0] ^= 0x01;
  std::ofstream(bad, std::ios::binary | std::ios::trunc) << unsealed;
  EXPECT_NE(errorOf(bad, with_index).find("no seal"), std::string::npos) << errorOf(bad, with_index);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

// A file cut anywhere inside (or right after) the mapped descriptors is refused with the
// file named, never mapped past its end (which would raise SIGBUS on first touch).
TEST(MapFile, TruncatedMappedFileIsRefused) {
  const DescriptorMap map = makeMap(140000, 64, 10, false);
  const std::string path = tempPath("mapped_cut");
  edenet::writeMapFile(path, map);
  const haddr_t offset = descriptorsOffset(path);
  ASSERT_NE(offset, HADDR_UNDEF);
  const size_t size = map.descriptorCount() * sizeof(float);
  for (size_t cut : {offset + 1, offset + size / 3, offset + size - 4096, offset + size - 1, offset + size}) {
    ASSERT_EQ(truncate(path.c_str(), static_cast<off_t>(cut)), 0);
    const std::string e = errorOf(path);
    EXPECT_NE(e.find("map file " + path), std::string::npos) << "cut at " << cut << ": " << e;
    edenet::writeMapFile(path, map);
  }
  // The H5Reader refuses to place a dataset past the end of the file by itself.
  ASSERT_EQ(truncate(path.c_str(), static_cast<off_t>(offset + size / 2)), 0);
  bool refused = false;
  try {
    const edenet::H5Reader r(path, "map file");
    (void)r.floatsOffset("descriptors", {map.size(), 64});
  } catch (const edenet::H5Error& e) {
    refused = true;
  }
  EXPECT_TRUE(refused);
  std::remove(path.c_str());
}
