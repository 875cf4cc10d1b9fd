#include "edenet_localization/map/descriptor_index.hpp"

#include <flann/flann.hpp>

#include "flann_deterministic.hpp"  // before any use of the kd-tree index

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
  // FLANN's index class itself (what flann::Index wraps): it loads from and saves to a
  // FILE*, so the saved bytes go through memory streams, never through a file.
  std::unique_ptr<flann::NNIndex<flann::L2<float>>> index;
};

namespace {

flann::flann_algorithm_t flannType(const std::string& type) {
  return type == "kmeans" ? flann::FLANN_INDEX_KMEANS : flann::FLANN_INDEX_KDTREE;
}

// A FILE* closed on scope exit.
struct StreamCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
using Stream = std::unique_ptr<FILE, StreamCloser>;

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
  // What flann::Index does with SavedIndexParams (flann.hpp, load_saved_index), from the
  // bytes in memory: FLANN's header says what the bytes hold; the index of that type is
  // created over the descriptors and loads the whole stream (header included).
  flann::IndexHeaderStruct header;
  if (saved.size() < sizeof(header)) throw std::runtime_error("descriptor index: the saved index is truncated");
  std::memcpy(&header, saved.data(), sizeof(header));
  const char* signature = "FLANN_INDEX_v";  // FLANN_SIGNATURE_ without its version, as FLANN compares
  std::string fault;
  if (std::strncmp(header.signature, signature, std::strlen(signature)) != 0) {
    fault = "not a FLANN index";
  } else if (header.data_type != flann::flann_datatype_value<float>::value) {
    fault = "not over float descriptors";
  } else if (header.index_type != flannType(config.type)) {
    fault = "not a " + config.type + " index";
  } else if (header.rows != n || header.cols != static_cast<size_t>(dim)) {
    fault = "built over " + std::to_string(header.rows) + " x " + std::to_string(header.cols) +
            " descriptors, the map has " + std::to_string(n) + " x " + std::to_string(dim);
  }
  if (!fault.empty()) throw std::runtime_error("descriptor index: the saved index does not fit the map: " + fault);
  flann_ = std::make_unique<Flann>();
  flann_->dataset = flann::Matrix<float>(const_cast<float*>(descriptors), n, dim);
  try {
    // fmemopen only reads the buffer ("rb"); the cast is its C signature.
    Stream in(fmemopen(const_cast<uint8_t*>(saved.data()), saved.size(), "rb"));
    if (!in) throw std::runtime_error("cannot open a memory stream");
    flann::IndexParams params;
    params["algorithm"] = header.index_type;
    flann_->index.reset(flann::create_index_by_type<flann::L2<float>>(header.index_type, flann_->dataset, params,
                                                                      flann::L2<float>()));
    flann_->index->loadIndex(in.get());
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("descriptor index: the saved index does not fit the map: ") + e.what());
  }
}

std::vector<uint8_t> DescriptorIndex::serialize() const {
  if (!flann_) return {};
  char* buffer = nullptr;
  size_t size = 0;
  FILE* out = open_memstream(&buffer, &size);
  if (out == nullptr) throw std::runtime_error("descriptor index: cannot open a memory stream");
  bool ok = false;
  try {
    flann_->index->saveIndex(out);
    ok = std::ferror(out) == 0;
  } catch (...) {
  }
  ok = std::fclose(out) == 0 && ok;  // buffer and size are final once closed
  std::vector<uint8_t> bytes;
  if (ok) bytes.assign(buffer, buffer + size);
  std::free(buffer);
  if (!ok) throw std::runtime_error("descriptor index: cannot serialise the index");
  return bytes;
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
    // k-means++ centres draw from rand() (seeded below); FLANN's default random centres
    // draw from std::random_device and would make every build differ.
    params = flann::KMeansIndexParams(config.branching, config.iterations, flann::FLANN_CENTERS_KMEANSPP);
  }
  flann::seed_random(config.seed);  // FLANN draws from rand(): seed right before building
  // As flann::Index(dataset, params) + buildIndex() do: the same index, the same draws.
  flann_->index.reset(flann::create_index_by_type<flann::L2<float>>(flannType(config.type), flann_->dataset, params,
                                                                    flann::L2<float>()));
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

namespace {
// The smallest of Q squared distances from `row`, each summed in squaredDistance's order
// (the same floats); the Q sums interleaved, so they run in parallel instead of each
// waiting on its own previous addition.
template <int Q>
float closestOf(const float* queries, const float* row, int dim) {
  float acc[Q] = {};
  for (int j = 0; j < dim; ++j) {
    for (int q = 0; q < Q; ++q) {
      const float diff = row[j] - queries[static_cast<size_t>(q) * dim + j];
      acc[q] += diff * diff;
    }
  }
  float best = acc[0];
  for (int q = 1; q < Q; ++q) best = std::min(best, acc[q]);
  return best;
}
}  // namespace

float DescriptorIndex::closestSquaredDistance(const float* queries, int count, uint32_t i) const {
  const float* row = data_ + static_cast<size_t>(i) * dim_;
  switch (count) {
    case 1: return closestOf<1>(queries, row, dim_);
    case 2: return closestOf<2>(queries, row, dim_);
    case 3: return closestOf<3>(queries, row, dim_);
    case 4: return closestOf<4>(queries, row, dim_);
    default: break;
  }
  float best = closestOf<4>(queries, row, dim_);
  for (int q = 4; q < count; ++q) best = std::min(best, squaredDistance(queries + static_cast<size_t>(q) * dim_, i));
  return best;
}

void DescriptorIndex::knnAmong(const float* query, int k, const std::vector<uint32_t>& candidates,
                               std::vector<Neighbor>* out, int queries) const {
  out->clear();
  for (uint32_t i : candidates) {
    if (i < n_) out->push_back({i, closestSquaredDistance(query, std::max(1, queries), i)});
  }
  keepBest(std::max(1, k), out);
}

}  // namespace edenet
