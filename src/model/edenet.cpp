// EdenetEngine: loading, the full forward and the incremental forward. The per-layer
// arithmetic both share (LGF column, DAA, shift-invariant unit, aggregation) is in
// edenet_layers.cpp, so the two paths cannot drift apart.
#include "edenet_localization/model/edenet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "edenet_localization/model/gabor.hpp"

namespace edenet {
namespace {

[[noreturn]] void refuse(const WeightsFile& w, const std::string& what) {
  throw WeightsFileError(w.path + ": does not match the engine request: " + what);
}

void checkRequest(const WeightsFile& w, const EngineRequest& r) {
  const EdenetArch& a = w.arch;
  auto same = [&](const char* name, int file, int asked) {
    if (file != asked)
      refuse(w, std::string(name) + " is " + std::to_string(file) + " in the file, " +
                    std::to_string(asked) + " requested");
  };
  same("channels (C)", a.channels, r.channels);
  same("depth_bins (D')", a.depth_bins, r.depth_bins);
  same("length (L)", a.length, r.length);
  if (!r.filter.empty() && r.filter != a.filter)
    refuse(w, "filter is '" + a.filter + "' in the file, '" + r.filter + "' requested");
  if (r.descriptor_dim != 0) same("descriptor_dim", a.descriptor_dim, r.descriptor_dim);
  if (r.preprocess && r.preprocess->canonical() != w.preprocess.canonical())
    refuse(w, "preprocessing differs (" +
                  canonicalDifferences(w.preprocess.canonical(), r.preprocess->canonical(), "the file", "requested") +
                  "): run the weights on the input they were trained with, or declare them for this one with "
                  "scripts/weights_for_input.py");
}

Eigen::MatrixXf matrixOf(const Tensor& t) {  // PyTorch row-major [r][c] -> Eigen
  Eigen::MatrixXf m(t.shape[0], t.data.size() / t.shape[0]);
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) m(i, j) = t.data[static_cast<size_t>(i) * m.cols() + j];
  return m;
}

Eigen::VectorXf vectorOf(const Tensor& t) {
  return Eigen::Map<const Eigen::VectorXf>(t.data.data(), static_cast<Eigen::Index>(t.data.size()));
}

}  // namespace

EdenetEngine::EdenetEngine(const WeightsFile& w, const EngineRequest& request) : arch_(w.arch) {
  checkRequest(w, request);
  const EdenetArch& a = arch_;
  const int n = a.directions, dp = a.pooledDepth(), lp = a.pooledLength(), m = a.si_channels;
  zscore_ = w.preprocess.normalization == Normalization::kZScore;
  compress_ = matrixOf(w.tensor("compress"));
  xp_.resize(a.channels, dp);
  z_.resize(a.compressed_channels, dp);
  // The all-ones window: pooling keeps 1, compression and mixing give a constant per
  // direction, a_k = sum_c' mix(k, c') sum_c compress(c', c).
  const Eigen::VectorXf compressed_ones = compress_.rowwise().sum();

  banks_.resize(a.kernel_sizes.size());
  int eta_offset = 0;
  const Tensor& agg = w.tensor("agg.weight");
  const int e = a.embeddingDim();
  agg_.resize(a.descriptor_dim, e);
  for (std::size_t b = 0; b < banks_.size(); ++b) {
    detail::Bank& bk = banks_[b];
    const std::string p = "bank" + std::to_string(b) + ".";
    bk.k = a.kernel_sizes[b];
    bk.width = a.bankWidth(static_cast<int>(b));
    const int k = bk.k;
    bk.mix = matrixOf(w.tensor(p + "mix"));
    // Kernels once, at load: Gabor from its parameters (in double), or the free kernels.
    bk.kernel_t.assign(static_cast<size_t>(k) * k * n, 0.0f);
    for (int d = 0; d < n; ++d) {
      std::vector<double> g;
      if (a.filter == "gabor") {
        g = gaborKernel(k, gaborTheta(d, n), w.tensor(p + "lambda").data[d],
                        w.tensor(p + "gamma").data[d], w.tensor(p + "phi").data[d],
                        w.tensor(p + "sigma").data[0]);
      } else {
        const auto& kt = w.tensor(p + "kernel").data;
        g.assign(kt.begin() + static_cast<long>(d) * k * k, kt.begin() + static_cast<long>(d + 1) * k * k);
      }
      for (int dy = 0; dy < k; ++dy)
        for (int dx = 0; dx < k; ++dx)
          bk.kernel_t[(static_cast<size_t>(dx) * k + dy) * n + d] = static_cast<float>(g[dy * k + dx]);
    }
    if (a.daa) {
      bk.f1 = matrixOf(w.tensor(p + "daa.f1"));
      bk.f2 = matrixOf(w.tensor(p + "daa.f2"));
    }
    const Tensor& w1 = w.tensor(p + "si.w1");
    const Tensor& w2 = w.tensor(p + "si.w2");
    bk.w1 = Eigen::Map<const detail::RowMatrixXf>(w1.data.data(), m, w1.data.size() / m);
    bk.w2 = Eigen::Map<const detail::RowMatrixXf>(w2.data.data(), m, w2.data.size() / m);
    bk.b1 = vectorOf(w.tensor(p + "si.b1"));
    bk.b2 = vectorOf(w.tensor(p + "si.b2"));
    // Response of the all-ones window (the z-score offset term), by the same column code.
    const Eigen::VectorXf a_k = bk.mix * compressed_ones;
    // Mixed columns carry K/2 zero rows above and below ('same' depth padding), so the
    // LGF loop has no border cases; only the middle rows are ever written.
    bk.padded = (dp + 2 * (k / 2)) * n;
    std::vector<float> const_col(bk.padded, 0.0f);
    for (int y = 0; y < dp; ++y)
      for (int d = 0; d < n; ++d) const_col[static_cast<size_t>(y + k / 2) * n + d] = a_k[d];
    std::vector<const float*> cols(k, const_col.data());
    bk.ones.assign(static_cast<size_t>(dp) * n, 0.0f);
    lgfColumn(bk, cols.data(), bk.ones.data());
    // Buffers.
    const size_t col = static_cast<size_t>(dp) * n;
    bk.mixed.assign(static_cast<size_t>(bk.padded) * lp, 0.0f);
    bk.v.assign(col * bk.width, 0.0f);
    bk.vt.assign(col * bk.width, 0.0f);
    bk.mixed_ring.assign(a.pool_time, std::vector<float>(static_cast<size_t>(bk.padded) * k, 0.0f));
    bk.resp_ring.assign(a.pool_time, std::vector<float>(col * bk.width));
    bk.mixed_count.assign(a.pool_time, 0);
    bk.resp_count.assign(a.pool_time, 0);
    // Aggregation columns: PyTorch flattens [c][y][x]; this engine's eta is [x][y][c].
    const int hs = a.siDepth(), ws = a.siWidth(static_cast<int>(b));
    for (int x = 0; x < ws; ++x)
      for (int y = 0; y < hs; ++y)
        for (int c = 0; c < m; ++c) {
          const int mine = eta_offset + (x * hs + y) * m + c;
          const int torch = eta_offset + (c * hs + y) * ws + x;
          for (int o = 0; o < a.descriptor_dim; ++o)
            agg_(o, mine) = agg.data[static_cast<size_t>(o) * e + torch];
        }
    eta_offset += m * hs * ws;
  }
  agg_bias_ = vectorOf(w.tensor("agg.bias"));
  eta_.resize(e);
  out_.resize(a.descriptor_dim);
  raw_.assign(a.pool_time, std::vector<float>(static_cast<size_t>(a.channels) * a.depth_bins));
  col_sum_.assign(a.length, 0.0);
  col_sumsq_.assign(a.length, 0.0);
  ptrs_.resize(*std::max_element(a.kernel_sizes.begin(), a.kernel_sizes.end()));
}

void EdenetEngine::poolWindowColumn(const float* window, int j) {
  const EdenetArch& a = arch_;
  const float inv = 1.0f / static_cast<float>(a.pool_depth * a.pool_time);
  for (int c = 0; c < a.channels; ++c)
    for (int y = 0; y < a.pooledDepth(); ++y) {
      float s = 0.0f;
      for (int i = 0; i < a.pool_depth; ++i) {
        const float* row = window + (static_cast<size_t>(c) * a.depth_bins + y * a.pool_depth + i) * a.length;
        for (int t = 0; t < a.pool_time; ++t) s += row[j * a.pool_time + t];
      }
      xp_(c, y) = s * inv;
    }
}

void EdenetEngine::poolRawColumns() {
  const EdenetArch& a = arch_;
  const float inv = 1.0f / static_cast<float>(a.pool_depth * a.pool_time);
  const long first = pushed_ - a.pool_time;  // oldest raw column of the pooled one
  for (int c = 0; c < a.channels; ++c)
    for (int y = 0; y < a.pooledDepth(); ++y) {
      float s = 0.0f;
      for (int i = 0; i < a.pool_depth; ++i)
        for (int t = 0; t < a.pool_time; ++t)  // same summation order as poolWindowColumn
          s += raw_[(first + t) % a.pool_time][static_cast<size_t>(c) * a.depth_bins + y * a.pool_depth + i];
      xp_(c, y) = s * inv;
    }
}

void EdenetEngine::forward(const float* window, float* descriptor) {
  const int lp = arch_.pooledLength(), col = arch_.pooledDepth() * arch_.directions;
  for (int j = 0; j < lp; ++j) {
    poolWindowColumn(window, j);
    z_.noalias() = compress_ * xp_;
    for (auto& bk : banks_) {
      float* middle = bk.mixed.data() + static_cast<size_t>(j) * bk.padded + (bk.k / 2) * arch_.directions;
      Eigen::Map<Eigen::MatrixXf>(middle, arch_.directions, arch_.pooledDepth()).noalias() = bk.mix * z_;
    }
  }
  for (std::size_t b = 0; b < banks_.size(); ++b) {
    detail::Bank& bk = banks_[b];
    for (int x = 0; x < bk.width; ++x) {
      for (int i = 0; i < bk.k; ++i) ptrs_[i] = bk.mixed.data() + static_cast<size_t>(x + i) * bk.padded;
      lgfColumn(bk, ptrs_.data(), bk.v.data() + static_cast<size_t>(x) * col);
    }
    head(bk, static_cast<int>(b));
  }
  aggregate(descriptor);
}

void EdenetEngine::reset() {
  pushed_ = 0;
  for (auto& bk : banks_) {
    std::fill(bk.mixed_count.begin(), bk.mixed_count.end(), 0);
    std::fill(bk.resp_count.begin(), bk.resp_count.end(), 0);
  }
}

bool EdenetEngine::pushColumn(const float* column, float* descriptor) {
  push(column);
  if (!ready()) return false;
  describe(descriptor);
  return true;
}

void EdenetEngine::push(const float* column) {
  const EdenetArch& a = arch_;
  const int csize = a.channels * a.depth_bins, col = a.pooledDepth() * a.directions;
  double s = 0.0, ss = 0.0;
  for (int i = 0; i < csize; ++i) {
    s += column[i];
    ss += static_cast<double>(column[i]) * column[i];
  }
  col_sum_[pushed_ % a.length] = s;
  col_sumsq_[pushed_ % a.length] = ss;
  std::copy(column, column + csize, raw_[pushed_ % a.pool_time].begin());
  const int phase = static_cast<int>(pushed_ % a.pool_time);
  ++pushed_;
  if (pushed_ >= a.pool_time) {
    poolRawColumns();
    z_.noalias() = compress_ * xp_;
    for (auto& bk : banks_) {
      float* slot = bk.mixed_ring[phase].data() + (bk.mixed_count[phase] % bk.k) * bk.padded +
                    (bk.k / 2) * a.directions;  // middle rows; the zero borders stay zero
      Eigen::Map<Eigen::MatrixXf>(slot, a.directions, a.pooledDepth()).noalias() = bk.mix * z_;
      const long mc = ++bk.mixed_count[phase];
      if (mc < bk.k) continue;
      for (int i = 0; i < bk.k; ++i)
        ptrs_[i] = bk.mixed_ring[phase].data() + ((mc - bk.k + i) % bk.k) * bk.padded;
      lgfColumn(bk, ptrs_.data(), bk.resp_ring[phase].data() + (bk.resp_count[phase] % bk.width) * col);
      ++bk.resp_count[phase];
    }
  }
}

void EdenetEngine::describe(float* descriptor) {
  embed();
  aggregate(descriptor);
}

void EdenetEngine::embed() {
  const EdenetArch& a = arch_;
  if (!ready()) throw std::logic_error("EdenetEngine: a window described before it was full");
  const int csize = a.channels * a.depth_bins, col = a.pooledDepth() * a.directions;
  const int phase = static_cast<int>((pushed_ - 1) % a.pool_time);  // the newest column's
  // The window's z-score, exactly as RollingWindow::copyTo computes it.
  offset_ = 0.0f;
  scale_ = 1.0f;
  if (zscore_) {
    double sum = 0.0, sumsq = 0.0;
    for (int i = 0; i < a.length; ++i) {
      sum += col_sum_[i];
      sumsq += col_sumsq_[i];
    }
    const double cnt = static_cast<double>(a.length) * csize, mean = sum / cnt;
    const double sd = std::sqrt(std::max(0.0, sumsq / cnt - mean * mean));
    offset_ = static_cast<float>(mean);
    scale_ = sd > 1e-12 ? static_cast<float>(1.0 / sd) : 1.0f;
  }
  for (std::size_t b = 0; b < banks_.size(); ++b) {
    detail::Bank& bk = banks_[b];
    const long rc = bk.resp_count[phase];
    const float* ring = bk.resp_ring[phase].data();
    for (int x = 0; x < bk.width; ++x) {  // oldest first, rescaled for this window's z-score
      const float* src = ring + ((rc - bk.width + x) % bk.width) * col;
      float* dst = bk.v.data() + static_cast<size_t>(x) * col;
      for (int i = 0; i < col; ++i) dst[i] = (src[i] - offset_ * bk.ones[i]) * scale_;
    }
    head(bk, static_cast<int>(b));
  }
}

}  // namespace edenet
