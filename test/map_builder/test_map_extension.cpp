// What may extend a map, and the --index-* settings: each refusal names the setting and
// both values.
#include <gtest/gtest.h>

#include <stdexcept>

#include "edenet_localization/offline/build_map_args.hpp"
#include "edenet_localization/localize/compatibility.hpp"
#include "edenet_localization/offline/map_extension.hpp"

using edenet::MapMetadata;
using edenet::mapMismatch;

namespace {

MapMetadata metadata() {
  MapMetadata m;
  m.utm_zone = 19;
  m.northern = true;
  m.weights_fingerprint = "aa11";
  m.preprocessing = "remove_dc=1;depth_bins=64";
  m.window_length = 100;
  m.window_spacing_m = 0.05;
  m.sources = {"0123abcd /data/a.bag", "4567ef00 /data/b.bag"};
  return m;
}

std::string indexError(const std::map<std::string, std::string>& flags) {
  try {
    edenet::offline::indexConfig({}, flags);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MapExtension, SameSettingsExtend) {
  MapMetadata build = metadata();
  EXPECT_EQ(mapMismatch(metadata(), 256, build, 256, "this build"), "");
  build.utm_zone = 0;  // the build does not fix a zone: the map's is taken
  EXPECT_EQ(mapMismatch(metadata(), 256, build, 256, "this build"), "");
}

TEST(MapExtension, EachMismatchIsNamedWithBothValues) {
  MapMetadata b = metadata();
  b.weights_fingerprint = "bb22";
  EXPECT_EQ(mapMismatch(metadata(), 256, b, 256, "this build"),
            "weights fingerprint: the map was built with aa11, these weights are bb22 (rebuild the map with these weights)");
  b = metadata();
  b.preprocessing = "remove_dc=0;depth_bins=64";
  EXPECT_EQ(mapMismatch(metadata(), 256, b, 256, "this build"),
            "preprocessing: remove_dc: 1 in the map, 0 this build");
  b = metadata();
  b.descriptor = "edenet*dec(weight=0.3,bands=8,segments=25)";
  EXPECT_EQ(mapMismatch(metadata(), 256, b, 256, "this build"),
            "descriptor: the map has 'edenet', this build 'edenet*dec(weight=0.3,bands=8,segments=25)' "
            "(descriptor_dec_weight)");
  b = metadata();
  b.window_length = 50;
  EXPECT_EQ(mapMismatch(metadata(), 256, b, 256, "this build"), "window_length: the map has 100, this build 50");
  b = metadata();
  b.window_spacing_m = 0.1;
  EXPECT_EQ(mapMismatch(metadata(), 256, b, 256, "this build"), "window_spacing_m: the map has 0.05, this build 0.1");
  EXPECT_EQ(mapMismatch(metadata(), 128, metadata(), 256, "this build"),
            "descriptor dimension: the map has 128, the engine produces 256");
  b = metadata();
  b.utm_zone = 18;
  EXPECT_EQ(mapMismatch(metadata(), 256, b, 256, "this build"), "UTM zone: the map is in zone 19N, --utm-zone says 18N");
  b.utm_zone = 19;
  b.northern = false;
  EXPECT_EQ(mapMismatch(metadata(), 256, b, 256, "this build"), "UTM zone: the map is in zone 19N, --utm-zone says 19S");
}

TEST(MapExtension, SourceIsFoundByWholeChecksumOnly) {
  EXPECT_EQ(edenet::offline::sourceWithChecksum(metadata(), "4567ef00"), "4567ef00 /data/b.bag");
  EXPECT_EQ(edenet::offline::sourceWithChecksum(metadata(), "4567"), "");  // a prefix is not the checksum
  EXPECT_EQ(edenet::offline::sourceWithChecksum(metadata(), "99"), "");
}

TEST(IndexFlags, AppliedOverTheBaseAndValidated) {
  edenet::IndexConfig base;
  base.type = "kmeans";
  base.branching = 16;
  const edenet::IndexConfig c = edenet::offline::indexConfig(base, {{"checks", "64"}, {"trees", "8"}});
  EXPECT_EQ(c.type, "kmeans");  // kept from the base (an extended map's own settings)
  EXPECT_EQ(c.branching, 16);
  EXPECT_EQ(c.checks, 64);
  EXPECT_EQ(c.trees, 8);

  EXPECT_EQ(indexError({{"trees", "0"}}), "--index-trees: index_trees = 0: must be in [1, 64]");
  EXPECT_EQ(indexError({{"type", "hnsw"}}), "--index-type: index_type = 'hnsw': must be linear, kdtree or kmeans");
  EXPECT_EQ(indexError({{"branching", "1"}}), "--index-branching: index_branching = 1: must be in [2, 1024]");
  EXPECT_EQ(indexError({{"checks", "0"}}), "--index-checks: index_checks = 0: must be >= 1");
  EXPECT_EQ(indexError({{"checks", "many"}}), "--index-checks 'many': not a number");
  EXPECT_EQ(indexError({{"trees", "2.5"}}), "--index-trees '2.5': not an integer");
  EXPECT_EQ(indexError({{"leaf", "3"}}), "unknown index flag --index-leaf");
}
