#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "edenet_localization/map/descriptor_index.hpp"

using edenet::DescriptorIndex;
using edenet::IndexConfig;
using edenet::Neighbor;

namespace {

IndexConfig config(const std::string& type) {
  IndexConfig c;
  c.type = type;
  return c;
}

// n unit-norm descriptors (like EDENet's output) of dimension dim.
std::vector<float> randomDescriptors(size_t n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<float> d(n * dim);
  for (size_t i = 0; i < n; ++i) {
    double norm = 0;
    for (int j = 0; j < dim; ++j) norm += std::pow(d[i * dim + j] = g(rng), 2);
    for (int j = 0; j < dim; ++j) d[i * dim + j] /= std::sqrt(norm);
  }
  return d;
}

}  // namespace

TEST(DescriptorIndex, LinearFindsTheKnownNearest) {
  // Points on a line at x = 0, 1, 2, ..., 9 (2-D, y = 0).
  std::vector<float> pts;
  for (int i = 0; i < 10; ++i) pts.insert(pts.end(), {static_cast<float>(i), 0.0f});
  DescriptorIndex index(pts.data(), 10, 2, config("linear"));
  const float q[2] = {6.2f, 0.0f};
  std::vector<Neighbor> nn;
  index.knn(q, 3, &nn);
  ASSERT_EQ(nn.size(), 3u);
  EXPECT_EQ(nn[0].index, 6u);
  EXPECT_NEAR(nn[0].distance, 0.2f, 1e-6);
  EXPECT_EQ(nn[1].index, 7u);
  EXPECT_NEAR(nn[1].distance, 0.8f, 1e-6);
  EXPECT_EQ(nn[2].index, 5u);
  index.knn(q, 100, &nn);  // k larger than the map: everything, sorted
  EXPECT_EQ(nn.size(), 10u);
  EXPECT_EQ(nn.back().index, 0u);
}

TEST(DescriptorIndex, KnnAmongSearchesOnlyTheCandidates) {
  std::vector<float> pts;
  for (int i = 0; i < 10; ++i) pts.insert(pts.end(), {static_cast<float>(i), 0.0f});
  DescriptorIndex index(pts.data(), 10, 2, config("kdtree"));
  const float q[2] = {6.2f, 0.0f};
  std::vector<Neighbor> nn;
  index.knnAmong(q, 2, {0, 1, 2, 9, 42}, &nn);  // 42 is out of range: ignored
  ASSERT_EQ(nn.size(), 2u);
  EXPECT_EQ(nn[0].index, 9u);
  EXPECT_NEAR(nn[0].distance, 2.8f, 1e-5);
  EXPECT_EQ(nn[1].index, 2u);
}

// Several views of one window (the localizer's depth shifts): one pass over the candidates,
// each at its closest view, gives the same k as searching every view and merging them.
TEST(DescriptorIndex, KnnAmongSeveralQueriesEqualsEachQueryMerged) {
  std::vector<float> pts;
  for (int i = 0; i < 10; ++i) pts.insert(pts.end(), {static_cast<float>(i), 0.0f});
  DescriptorIndex index(pts.data(), 10, 2, config("linear"));
  const float views[4] = {6.2f, 0.0f, 0.9f, 0.0f};  // near 6 and near 1
  std::vector<Neighbor> nn;
  index.knnAmong(views, 3, {0, 1, 2, 5, 6, 7, 9}, &nn, 2);
  ASSERT_EQ(nn.size(), 3u);
  EXPECT_EQ(nn[0].index, 1u);  // 0.1 from the second view
  EXPECT_NEAR(nn[0].distance, 0.1f, 1e-6);
  EXPECT_EQ(nn[1].index, 6u);  // 0.2 from the first
  EXPECT_EQ(nn[2].index, 7u);  // 0.8 from the first (0 is 0.9 from the second)
  EXPECT_NEAR(nn[2].distance, 0.8f, 1e-6);

  // On random descriptors, against the per-view searches merged at each entry's closest.
  const int dim = 32, count = 3, k = 10;
  const std::vector<float> map = randomDescriptors(2000, dim, 5), queries = randomDescriptors(count, dim, 6);
  DescriptorIndex exact(map.data(), 2000, dim, config("linear"));
  std::vector<uint32_t> candidates;
  for (uint32_t i = 0; i < 2000; i += 3) candidates.push_back(i);
  std::vector<Neighbor> merged, one;
  for (int q = 0; q < count; ++q) {
    exact.knnAmong(queries.data() + q * dim, k, candidates, &one);
    for (const Neighbor& n : one) {
      auto same = std::find_if(merged.begin(), merged.end(), [&](const Neighbor& m) { return m.index == n.index; });
      if (same == merged.end()) merged.push_back(n);
      else same->distance = std::min(same->distance, n.distance);
    }
  }
  std::sort(merged.begin(), merged.end(), [](const Neighbor& a, const Neighbor& b) { return a.distance < b.distance; });
  merged.resize(k);
  exact.knnAmong(queries.data(), k, candidates, &nn, count);
  ASSERT_EQ(nn.size(), static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) {
    EXPECT_EQ(nn[i].index, merged[i].index) << "rank " << i;
    EXPECT_EQ(nn[i].distance, merged[i].distance) << "rank " << i;
  }
}

// FLANN is approximate: on noisy re-observations of 20 000 unit descriptors it must find
// the same nearest entry as the exact search almost always; an index saved and loaded
// again answers exactly as the one that was saved.
TEST(DescriptorIndex, FlannAgreesWithExactSearchAndIsDeterministic) {
  const int dim = 64;
  const size_t n = 20000;
  const std::vector<float> map = randomDescriptors(n, dim, 7);
  DescriptorIndex exact(map.data(), n, dim, config("linear"));
  for (const std::string type : {"kdtree", "kmeans"}) {
    DescriptorIndex approx(map.data(), n, dim, config(type));
    const std::vector<uint8_t> saved = approx.serialize();
    ASSERT_GT(saved.size(), 1000u) << type;
    DescriptorIndex again(map.data(), n, dim, config(type), saved);
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.0f, 0.03f);
    std::uniform_int_distribution<size_t> pick(0, n - 1);
    int agree = 0, same_twice = 0;
    const int queries = 300;
    std::vector<Neighbor> a, b, e;
    for (int qi = 0; qi < queries; ++qi) {
      const size_t target = pick(rng);
      std::vector<float> q(map.begin() + target * dim, map.begin() + (target + 1) * dim);
      for (float& v : q) v += noise(rng);
      exact.knn(q.data(), 1, &e);
      approx.knn(q.data(), 5, &a);
      again.knn(q.data(), 5, &b);
      ASSERT_EQ(e[0].index, target);  // the noise is small: the truth is the nearest
      agree += a[0].index == e[0].index;
      bool same = a.size() == b.size();
      for (size_t j = 0; same && j < a.size(); ++j) same = a[j].index == b[j].index && a[j].distance == b[j].distance;
      same_twice += same;
    }
    EXPECT_GE(agree, 0.95 * queries) << type;
    EXPECT_EQ(same_twice, queries) << type;
  }
}

TEST(DescriptorIndex, SavedIndexOfAnotherMapIsRefused) {
  const std::vector<float> map = randomDescriptors(500, 16, 1);
  DescriptorIndex built(map.data(), 500, 16, config("kdtree"));
  const std::vector<uint8_t> saved = built.serialize();
  EXPECT_THROW(DescriptorIndex(map.data(), 400, 16, config("kdtree"), saved), std::runtime_error);
  EXPECT_THROW(DescriptorIndex(map.data(), 500, 16, config("kdtree"), {}), std::runtime_error);
  std::vector<uint8_t> cut(saved.begin(), saved.begin() + saved.size() / 2);
  EXPECT_THROW(DescriptorIndex(map.data(), 500, 16, config("kdtree"), cut), std::runtime_error);
}

TEST(IndexConfig, ValidateNamesTheParameter) {
  IndexConfig c;
  EXPECT_EQ(c.validate(), "");
  c.type = "faiss";
  EXPECT_NE(c.validate().find("index_type = 'faiss'"), std::string::npos);
  c = IndexConfig();
  c.trees = 0;
  EXPECT_NE(c.validate().find("index_trees = 0"), std::string::npos);
  const float one = 1.0f;
  EXPECT_THROW(DescriptorIndex(&one, 1, 1, c), std::invalid_argument);
  EXPECT_THROW(DescriptorIndex(&one, 0, 1, IndexConfig()), std::invalid_argument);
}

// The same descriptors and seed give the same index bytes (FLANN's own kd-tree build
// shuffles from std::random_device: every map build differed, and so did its replays).
TEST(DescriptorIndex, TheSameDescriptorsAndSeedGiveTheSameIndex) {
  const std::vector<float> d = randomDescriptors(3000, 32, 5);
  for (const char* type : {"kdtree", "kmeans"}) {
    IndexConfig c = config(type);
    c.trees = 4;
    c.branching = 8;
    const std::vector<uint8_t> a = DescriptorIndex(d.data(), 3000, 32, c).serialize();
    const std::vector<uint8_t> b = DescriptorIndex(d.data(), 3000, 32, c).serialize();
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b) << type << ": " << a.size() << " vs " << b.size() << " bytes";
    c.seed = 2;
    EXPECT_FALSE(DescriptorIndex(d.data(), 3000, 32, c).serialize() == a) << type << ": the seed is not used";
  }
}
