// Nearest-neighbour search over the map's descriptors behind one small interface:
// exact (linear scan; small maps, tests, the ground truth for recall) or FLANN
// (randomised k-d trees or hierarchical k-means; large maps). The index type and its
// parameters are configuration.
//
// Determinism: Debian's FLANN 1.9 shuffles with std::random_device when it builds k-d
// trees, so two builds over the same map differ slightly in which approximate neighbours
// they return. The map builder therefore stores the built index with the map
// (serialize()), and the localizer loads that exact index: the same map file always
// answers the same way.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace edenet {

struct IndexConfig {
  std::string type = "kdtree";  ///< linear | kdtree | kmeans
  int trees = 4;                ///< kdtree: randomised trees
  int branching = 32;           ///< kmeans: branching factor
  int iterations = 11;          ///< kmeans: clustering iterations
  int checks = 256;             ///< leaves visited per query (recall vs. time)
  unsigned seed = 1;            ///< FLANN's random seed: same map -> same index

  /// Empty when valid, otherwise "name = value: what is allowed".
  std::string validate() const;
};

struct Neighbor {
  uint32_t index;  ///< map entry
  float distance;  ///< Euclidean (not squared) descriptor distance
};

class DescriptorIndex {
 public:
  /// `descriptors`: n x dim row-major, borrowed: it must outlive the index.
  /// Throws std::invalid_argument on a bad config or shape.
  DescriptorIndex(const float* descriptors, size_t n, int dim, const IndexConfig& config);
  /// Loads an index serialize()d over the same descriptors and config. Throws
  /// std::runtime_error when the bytes do not fit the descriptors.
  DescriptorIndex(const float* descriptors, size_t n, int dim, const IndexConfig& config,
                  const std::vector<uint8_t>& saved);
  ~DescriptorIndex();
  DescriptorIndex(const DescriptorIndex&) = delete;
  DescriptorIndex& operator=(const DescriptorIndex&) = delete;

  /// The k nearest entries to `query` (dim floats), closest first.
  void knn(const float* query, int k, std::vector<Neighbor>* out) const;
  /// Exact k nearest among `candidates` only (a prior-bounded search while tracking).
  /// With `queries` > 1, `query` holds that many vectors dim floats apart (views of one
  /// window) and each candidate counts at its distance to the closest of them: the same k
  /// as searching each view and merging, in one pass over the candidates.
  void knnAmong(const float* query, int k, const std::vector<uint32_t>& candidates, std::vector<Neighbor>* out,
                int queries = 1) const;

  /// FLANN's own bytes for this index (empty for the linear index).
  std::vector<uint8_t> serialize() const;

  size_t size() const { return n_; }
  int dim() const { return dim_; }
  const IndexConfig& config() const { return config_; }

 private:
  void checkArguments() const;
  float squaredDistance(const float* query, uint32_t i) const;
  float closestSquaredDistance(const float* queries, int count, uint32_t i) const;
  void linearKnn(const float* query, int k, std::vector<Neighbor>* out) const;

  const float* data_;
  size_t n_;
  int dim_;
  IndexConfig config_;
  struct Flann;
  std::unique_ptr<Flann> flann_;  // null for the linear index
};

}  // namespace edenet
