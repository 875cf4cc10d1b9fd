#include "edenet_localization/map/descriptor_index.hpp"

#include <flann/flann.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace edenet {

std::string IndexConfig::validate() const {
  std::ostringstream s;
  if (type != "linear" && type != "kdtree" && type != "kmeans") {
    s << "index_type = '" << type << "': must be linear, kdtree or kmeans";
  } else if (trees < 1 || trees > 64) {
    s << "index_trees = " << trees << ": must be in [1, 64]";
  } else if (branching < 2 || branching > 1024) {
    s << "index_branching = " << branching << ": must be in [2, 1024]";
  } else if (iterations < 1 || iterations > 1000) {
    s << "index_iterations = " << iterations << ": must be in [1, 1000]";
  } else if (checks < 1) {
    s << "index_checks = " << checks << ": must be >= 1";
  }
  return s.str();
}

struct DescriptorIndex::Flann {
  flann::Matrix<float> dataset;
  std::unique_ptr<flann::Index<flann::L2<float>>> index;
};

namespace {

// FLANN serialises only to files: a private temporary file carries the bytes.
class TempFile {
 public:
  TempFile() {
    char name[] = "/tmp/edenet_index_XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) throw std::runtime_error("descriptor index: cannot create a temporary file");
    close(fd);
    path_ = name;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

void DescriptorIndex::checkArguments() const {
  const std::string error = config_.validate();
  if (!error.empty()) throw std::invalid_argument("descriptor index: " + error);
  if (n_ == 0 || dim_ < 1 || data_ == nullptr) {
    throw std::invalid_argument("descriptor index: needs at least one descriptor of dimension >= 1");
  }
  if (n_ > UINT32_MAX) throw std::invalid_argument("descriptor index: more than 2^32 entries");
}

DescriptorIndex::DescriptorIndex(const float* descriptors, size_t n, int dim, const IndexConfig& config,
                                 const std::vector<uint8_t>& saved)
    : data_(descriptors), n_(n), dim_(dim), config_(config) {
  checkArguments();
  if (config.type == "linear") return;
  if (saved.empty()) throw std::runtime_error("descriptor index: no saved " + config.type + " index");
  TempFile file;
  {
    std::ofstream out(file.path(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(saved.data()), static_cast<std::streamsize>(saved.size()));
    if (!out) throw std::runtime_error("descriptor index: cannot write " + file.path());
  }
  flann_ = std::make_unique<Flann>();
  flann_->dataset = flann::Matrix<float>(const_cast<float*>(descriptors), n, dim);
  try {
    flann_->index = std::make_unique<flann::Index<flann::L2<float>>>(flann_->dataset,
                                                                     flann::SavedIndexParams(file.path()));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("descriptor index: the saved index does not fit the map: ") + e.what());
  }
}

std::vector<uint8_t> DescriptorIndex::serialize() const {
  if (!flann_) return {};
  TempFile file;
  flann_->index->save(file.path());
  std::ifstream in(file.path(), std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

DescriptorIndex::DescriptorIndex(const float* descriptors, size_t n, int dim, const IndexConfig& config)
    : data_(descriptors), n_(n), dim_(dim), config_(config) {
  checkArguments();
  if (config.type == "linear") return;
  flann_ = std::make_unique<Flann>();
  flann_->dataset = flann::Matrix<float>(const_cast<float*>(descriptors), n, dim);
  flann::IndexParams params;
  if (config.type == "kdtree") {
    params = flann::KDTreeIndexParams(config.trees);
  } else {
    params = flann::KMeansIndexParams(config.branching, config.iterations);
  }
  flann::seed_random(config.seed);  // FLANN draws from rand(): seed right before building
  flann_->index = std::make_unique<flann::Index<flann::L2<float>>>(flann_->dataset, params);
  flann_->index->buildIndex();
}

DescriptorIndex::~DescriptorIndex() = default;

float DescriptorIndex::squaredDistance(const float* query, uint32_t i) const {
  const float* row = data_ + static_cast<size_t>(i) * dim_;
  float acc = 0.0f;
  for (int j = 0; j < dim_; ++j) {
    const float diff = row[j] - query[j];
    acc += diff * diff;
  }
  return acc;
}

namespace {
void keepBest(int k, std::vector<Neighbor>* out) {
  const size_t keep = std::min(out->size(), static_cast<size_t>(k));
  auto closer = [](const Neighbor& a, const Neighbor& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.index < b.index);
  };
  std::partial_sort(out->begin(), out->begin() + keep, out->end(), closer);
  out->resize(keep);
  for (Neighbor& nb : *out) nb.distance = std::sqrt(nb.distance);
}
}  // namespace

void DescriptorIndex::linearKnn(const float* query, int k, std::vector<Neighbor>* out) const {
  out->resize(n_);
  for (uint32_t i = 0; i < n_; ++i) (*out)[i] = {i, squaredDistance(query, i)};
  keepBest(k, out);
}

void DescriptorIndex::knn(const float* query, int k, std::vector<Neighbor>* out) const {
  k = std::max(1, std::min<int>(k, static_cast<int>(n_)));
  if (!flann_) return linearKnn(query, k, out);
  std::vector<size_t> indices(k);
  std::vector<float> dists(k);
  flann::Matrix<float> q(const_cast<float*>(query), 1, dim_);
  flann::Matrix<size_t> idx(indices.data(), 1, k);
  flann::Matrix<float> dst(dists.data(), 1, k);
  flann::SearchParams search(config_.checks);
  search.cores = 1;  // the localizer runs on one core; threads are the caller's choice
  const int found = flann_->index->knnSearch(q, idx, dst, k, search);
  out->clear();
  for (int j = 0; j < found; ++j) {
    out->push_back({static_cast<uint32_t>(indices[j]), std::sqrt(std::max(0.0f, dists[j]))});
  }
}

void DescriptorIndex::knnAmong(const float* query, int k, const std::vector<uint32_t>& candidates,
                               std::vector<Neighbor>* out) const {
  out->clear();
  for (uint32_t i : candidates) {
    if (i < n_) out->push_back({i, squaredDistance(query, i)});
  }
  keepBest(std::max(1, k), out);
}

}  // namespace edenet
