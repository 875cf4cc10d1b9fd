// Deterministic FLANN randomised kd-trees.
//
// FLANN 1.9.2 shuffles the points of each tree with a std::mt19937 seeded from
// std::random_device (KDTreeIndex::buildIndexImpl), so two builds of one map differ and so
// do the replays against them. This explicit specialisation builds the same trees the same
// way, from a generator seeded by rand(), which DescriptorIndex seeds from the map's
// recorded index seed (flann::seed_random) right before building. FLANN also leaves a
// leaf's divval unset (pool memory) and then serialises it; it is zeroed here, so the same
// descriptors and seed give the same index bytes, and no uninitialised byte is written.
//
// Include it right after <flann/flann.hpp>, before anything instantiates the index, and
// only from descriptor_index.cpp (the one place FLANN is used), so no translation unit
// sees the unspecialised member.
#pragma once

#include <cstdlib>
#include <random>
#include <vector>

#include <flann/flann.hpp>

namespace flann {

template <>
inline void KDTreeIndex<L2<float>>::buildIndexImpl() {
  std::vector<int> ind(size_);
  for (size_t i = 0; i < size_; ++i) ind[i] = static_cast<int>(i);
  mean_ = new DistanceType[veclen_];
  var_ = new DistanceType[veclen_];
  tree_roots_.resize(trees_);
  std::mt19937 shuffle_rng(static_cast<unsigned>(std::rand()));
  for (int i = 0; i < trees_; i++) {
    // As FLANN: shuffled so the mean/variance sample of each split is unbiased.
    std::shuffle(ind.begin(), ind.end(), shuffle_rng);
    tree_roots_[i] = divideTree(&ind[0], static_cast<int>(size_));
  }
  std::vector<NodePtr> stack(tree_roots_.begin(), tree_roots_.end());
  while (!stack.empty()) {
    const NodePtr node = stack.back();
    stack.pop_back();
    if (node->child1 == nullptr && node->child2 == nullptr) {
      node->divval = 0;  // a leaf: FLANN never reads it, but saveIndex writes it
    } else {
      stack.push_back(node->child1);
      stack.push_back(node->child2);
    }
  }
  delete[] mean_;
  delete[] var_;
  mean_ = var_ = nullptr;
}

}  // namespace flann
