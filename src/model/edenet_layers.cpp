// The arithmetic shared by EdenetEngine's full and incremental forward: one LGF output
// column, the per-bank global part (DAA, shift-invariant unit) and the aggregation.
#include <algorithm>
#include <cmath>

#include "edenet_localization/model/edenet.hpp"

namespace edenet {
namespace {

// Zero-padded ('same') im2col of a map stored [x][y][c] (W x H x C): column x*H + y holds
// rows (c*k + dy)*k + dx, the order of a PyTorch weight [out][c][dy][dx] flattened.
void im2col(const float* in, int width, int height, int chans, int k, Eigen::MatrixXf& cols) {
  const int h = k / 2;
  cols.resize(static_cast<Eigen::Index>(chans) * k * k, static_cast<Eigen::Index>(width) * height);
  for (int x = 0; x < width; ++x)
    for (int y = 0; y < height; ++y) {
      float* dst = cols.data() + static_cast<size_t>(x * height + y) * cols.rows();
      for (int c = 0; c < chans; ++c)
        for (int dy = 0; dy < k; ++dy)
          for (int dx = 0; dx < k; ++dx) {
            const int xx = x + dx - h, yy = y + dy - h;
            const bool inside = xx >= 0 && xx < width && yy >= 0 && yy < height;
            dst[(c * k + dy) * k + dx] = inside ? in[(static_cast<size_t>(xx) * height + yy) * chans + c] : 0.0f;
          }
    }
}

// Max pooling (floor) of a map [x][y][c] by ph rows x pw columns into [x'][y'][c].
void maxPool(const float* in, int height, int chans, int ph, int pw, int out_w, int out_h, float* out) {
  for (int x = 0; x < out_w; ++x)
    for (int y = 0; y < out_h; ++y)
      for (int c = 0; c < chans; ++c) {
        float best = -INFINITY;
        for (int b = 0; b < pw; ++b)
          for (int a = 0; a < ph; ++a)
            best = std::max(best, in[(static_cast<size_t>(x * pw + b) * height + y * ph + a) * chans + c]);
        out[(static_cast<size_t>(x) * out_h + y) * chans + c] = best;
      }
}

}  // namespace

// out[y][k] = sum_{dx, dy} G_k(dy, dx) * cols[dx][y + dy][k]: cross-correlation like
// PyTorch's conv2d; cols are mixed columns with K/2 zero rows on each side ('same' depth
// padding), so every output row sees all K x K taps. R output rows are computed together so
// each kernel load serves R multiply-adds, and the R x N sums stay in registers; the inner
// loop runs over the N directions, contiguous in kernels and columns. target_clones: GCC
// emits an x86-64-v3 (AVX2 + FMA) and a baseline version and picks one at load time, so the
// binary stays portable. (Clang cannot clone templates: its builds, the fuzzers, get the
// baseline only.)
#if defined(__clang__)
#define EDENET_AVX2_CLONES
#else
#define EDENET_AVX2_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
template <int N, int R>
EDENET_AVX2_CLONES void lgfRows(
    const float* kernel_t, int k, int n, const float* const* cols, int y, float* out) {
  const int nn = N > 0 ? N : n;
  float acc_fixed[N > 0 ? R * N : 1] = {};
  std::vector<float> acc_dyn(N > 0 ? 0 : R * n, 0.0f);
  float* acc = N > 0 ? acc_fixed : acc_dyn.data();
  for (int dx = 0; dx < k; ++dx) {
    const float* __restrict g = kernel_t + static_cast<size_t>(dx) * k * nn;
    const float* __restrict src = cols[dx] + static_cast<size_t>(y) * nn;
    for (int dy = 0; dy < k; ++dy, g += nn, src += nn)
      for (int r = 0; r < R; ++r)
        for (int d = 0; d < nn; ++d) acc[r * nn + d] += g[d] * src[r * nn + d];
  }
  std::copy(acc, acc + R * nn, out + static_cast<size_t>(y) * nn);
}

template <int N, int R>
void lgfColumnFixed(const float* kernel_t, int k, int dp, int n, const float* const* cols, float* out) {
  int y = 0;
  for (; y + R <= dp; y += R) lgfRows<N, R>(kernel_t, k, n, cols, y, out);
  for (; y < dp; ++y) lgfRows<N, 1>(kernel_t, k, n, cols, y, out);
}

void EdenetEngine::lgfColumn(const detail::Bank& bank, const float* const* cols, float* out) const {
  const int n = arch_.directions, dp = arch_.pooledDepth();
  const float* kt = bank.kernel_t.data();
  switch (n) {  // R x N = 64 sums: 8 AVX registers
    case 8: lgfColumnFixed<8, 8>(kt, bank.k, dp, n, cols, out); break;
    case 16: lgfColumnFixed<16, 4>(kt, bank.k, dp, n, cols, out); break;
    case 32: lgfColumnFixed<32, 2>(kt, bank.k, dp, n, cols, out); break;
    case 64: lgfColumnFixed<64, 1>(kt, bank.k, dp, n, cols, out); break;
    default: lgfColumnFixed<0, 1>(kt, bank.k, dp, n, cols, out); break;
  }
}

void EdenetEngine::head(detail::Bank& bk, int b) {
  const EdenetArch& a = arch_;
  const int n = a.directions, dp = a.pooledDepth(), m = a.si_channels;
  const Eigen::Index pixels = static_cast<Eigen::Index>(bk.width) * dp;
  Eigen::Map<const Eigen::MatrixXf> v(bk.v.data(), n, pixels);
  Eigen::Map<Eigen::MatrixXf> vt(bk.vt.data(), n, pixels);
  if (a.daa) {  // T = sigmoid(F2 relu(F1 d)); V~ = T * V + V
    const Eigen::VectorXf d = a.daa_squeeze == "abs_mean" ? Eigen::VectorXf(v.cwiseAbs().rowwise().mean())
                                                          : Eigen::VectorXf(v.rowwise().mean());
    const Eigen::VectorXf hidden = (bk.f1 * d).cwiseMax(0.0f);
    const Eigen::ArrayXf t = 1.0f / (1.0f + (-(bk.f2 * hidden).array()).exp());
    vt = (v.array().colwise() * (t + 1.0f)).matrix();
  } else {
    vt = v;
  }
  if (a.si_kernel1 == 1) {
    bk.h1.noalias() = bk.w1 * vt;
  } else {
    im2col(bk.vt.data(), bk.width, dp, n, a.si_kernel1, bk.cols);
    bk.h1.noalias() = bk.w1 * bk.cols;
  }
  bk.h1.colwise() += bk.b1;
  const int hs = a.siDepth(), ws = a.siWidth(b);
  bk.hp.resize(m, static_cast<Eigen::Index>(ws) * hs);
  maxPool(bk.h1.data(), dp, m, a.si_pool_depth, a.si_pool_time, ws, hs, bk.hp.data());
  if (a.si_kernel2 == 1) {
    bk.h2.noalias() = bk.w2 * bk.hp;
  } else {
    im2col(bk.hp.data(), ws, hs, m, a.si_kernel2, bk.cols2);
    bk.h2.noalias() = bk.w2 * bk.cols2;
  }
  bk.h2.colwise() += bk.b2;
  int offset = 0;
  for (int i = 0; i < b; ++i) offset += m * hs * a.siWidth(i);
  eta_.segment(offset, bk.h2.size()) = Eigen::Map<const Eigen::VectorXf>(bk.h2.data(), bk.h2.size());
}

void EdenetEngine::aggregate(float* descriptor) {
  out_.noalias() = agg_ * eta_;
  finish(out_, descriptor);
}

void EdenetEngine::aggregateMany(const Eigen::MatrixXf& embeddings, float* descriptors, size_t stride) {
  // A block of rows at a time, every embedding while the block is in cache (a general
  // product would first copy the whole matrix into its panels, which costs more than it
  // saves for a few columns): the matrix crosses the memory bus once, not once per view.
  outs_.resize(agg_.rows(), embeddings.cols());
  constexpr Eigen::Index kRows = 16;  // 16 x E floats: ~120 KB for the default weights, inside L2
  for (Eigen::Index r = 0; r < agg_.rows(); r += kRows) {
    const Eigen::Index rows = std::min(kRows, agg_.rows() - r);
    for (Eigen::Index c = 0; c < embeddings.cols(); ++c) {
      outs_.col(c).segment(r, rows).noalias() = agg_.middleRows(r, rows) * embeddings.col(c);
    }
  }
  for (Eigen::Index c = 0; c < outs_.cols(); ++c) {
    out_ = outs_.col(c);
    finish(out_, descriptors + static_cast<size_t>(c) * stride);
  }
}

void EdenetEngine::finish(Eigen::VectorXf& out, float* descriptor) const {
  out += agg_bias_;
  out = (1.0f / (1.0f + (-out.array()).exp())).matrix();
  const float norm = std::max(out.norm(), 1e-12f);  // as torch.nn.functional.normalize
  for (int i = 0; i < out.size(); ++i) descriptor[i] = out[i] / norm;
}

}  // namespace edenet

namespace edenet {

EdenetMacs countMacs(const EdenetArch& a) {
  const long long dp = a.pooledDepth(), lp = a.pooledLength(), n = a.directions, m = a.si_channels;
  const long long banks = static_cast<long long>(a.kernel_sizes.size());
  const long long compress_col = static_cast<long long>(a.compressed_channels) * a.channels * dp;
  const long long mix_col = banks * n * a.compressed_channels * dp;
  EdenetMacs r;
  for (std::size_t b = 0; b < a.kernel_sizes.size(); ++b) {
    const long long k = a.kernel_sizes[b], w = a.bankWidth(static_cast<int>(b));
    r.lgf_column += n * dp * k * k;
    r.lgf_window += n * dp * k * k * w;
    if (a.daa) r.global += 2 * n * (n / a.daa_reduction);
    r.global += m * n * a.si_kernel1 * a.si_kernel1 * dp * w;
    r.global += m * m * a.si_kernel2 * a.si_kernel2 * a.siDepth() * a.siWidth(static_cast<int>(b));
  }
  r.global += static_cast<long long>(a.embeddingDim()) * a.descriptor_dim;
  r.window = (compress_col + mix_col) * lp + r.lgf_window + r.global;
  r.column = compress_col + mix_col + r.lgf_column + r.global;
  return r;
}

}  // namespace edenet
