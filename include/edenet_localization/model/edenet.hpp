// EDENet inference engine (ROS-free; Eigen + STL), held equal to scripts/edenet/model.py.
//
// Two ways in, one arithmetic:
//  - forward(window): the model input [C][D'][L] (L fastest, normalised as the weights'
//    preprocessing says: RollingWindow::copyTo output) -> L2-normalised descriptor.
//  - pushColumn(column) (= push, then describe): one raw (not normalised) C x D' column as
//    RollingWindow::push takes it. Everything up to the LGF responses is linear and 'valid'
//    in time, so each push computes only the new pooled column's LGF responses into
//    per-phase ring buffers (one per time-pooling phase); describe rescales them for the
//    window's z-score by linearity, LGF((x - mu) s) = s (LGF(x) - mu LGF(1)), and
//    recomputes the global part (DAA, shift-invariant unit, aggregation) over them.
// Not thread-safe (scratch buffers): one engine per thread; copies are independent.
// Single-threaded.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "edenet_localization/core/preprocess.hpp"
#include "edenet_localization/model/weights_file.hpp"

namespace edenet {

/// What the caller will feed; a weights file that disagrees is refused, naming the field.
struct EngineRequest {
  int channels = 0, depth_bins = 0, length = 0;  ///< required
  const PreprocessConfig* preprocess = nullptr;  ///< if set: must equal the file's
  std::string filter;                            ///< "" = any, else "gabor" | "conv"
  int descriptor_dim = 0;                        ///< 0 = any
};

/// Multiply-accumulates (the count of scripts/edenet/macs.py): per full forward of a window
/// and per incremental push (new column + global part).
struct EdenetMacs {
  long long window = 0, column = 0, lgf_window = 0, lgf_column = 0, global = 0;
};
EdenetMacs countMacs(const EdenetArch& arch);

namespace detail {
using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One EDE block. Maps are stored [x][y][k]: time column, depth row, channel fastest.
struct Bank {
  int k = 0, width = 0;
  int padded = 0;                   // floats per mixed column: (D'p + 2 (K/2)) x n, zero borders
  Eigen::MatrixXf mix;              // n x C'
  std::vector<float> kernel_t;      // [dx][dy][n]: the K x K kernels, direction fastest
  std::vector<float> ones;          // [y][n]: LGF response of an all-ones window
  Eigen::MatrixXf f1, f2;           // DAA
  RowMatrixXf w1, w2;               // m x (n k1 k1), m x (m k2 k2), rows as PyTorch's
  Eigen::VectorXf b1, b2;
  std::vector<float> mixed;         // full forward: [Lp][padded y][n]
  std::vector<float> v, vt;         // LGF output V, DAA output V~: [W][y][n]
  Eigen::MatrixXf cols, h1, hp, cols2, h2;
  std::vector<std::vector<float>> mixed_ring, resp_ring;  // per phase: K resp. W slots
  std::vector<long> mixed_count, resp_count;
};
}  // namespace detail

class EdenetEngine {
 public:
  /// Throws WeightsFileError naming the file and the mismatch.
  EdenetEngine(const WeightsFile& weights, const EngineRequest& request);

  const EdenetArch& arch() const { return arch_; }
  int descriptorDim() const { return arch_.descriptor_dim; }

  /// Full forward: `window` holds C * D' * L floats, `descriptor` receives d floats.
  void forward(const float* window, float* descriptor);

  /// Incremental forward: appends one raw column (C * D', channel-major). Returns true and
  /// writes the descriptor of the newest L columns once L columns have been pushed.
  /// The same as push(column) and, once ready(), describe(descriptor).
  bool pushColumn(const float* column, float* descriptor);
  /// Appends one raw column without describing the window: the LGF responses of the new
  /// column only. A caller that adds several columns at once (a fast vehicle, a map
  /// entry every few columns) describes only the windows it uses.
  void push(const float* column);
  /// Whether L columns have been pushed since the last reset.
  bool ready() const { return pushed_ >= arch_.length; }
  /// The descriptor of the newest L pushed columns (the global part: DAA, shift-invariant
  /// unit, aggregation). Throws std::logic_error before ready().
  void describe(float* descriptor);
  /// describe in two steps, for several views through the same weights: embed() computes
  /// the newest window's embedding (the input of the aggregation); aggregateMany turns the
  /// columns of `embeddings` into descriptors `stride` floats apart, reading the
  /// aggregation matrix (the model's largest) once for all of them.
  void embed();
  const Eigen::VectorXf& embedding() const { return eta_; }
  void aggregateMany(const Eigen::MatrixXf& embeddings, float* descriptors, size_t stride);
  /// Forgets every pushed column (e.g. after a gap in the input).
  void reset();

  /// After a forward or a descriptor-producing push: bank b's LGF output V and DAA output
  /// V~ (V~ = V without DAA), layout [x][y][k], sizes bankWidth(b) x pooledDepth x n.
  const std::vector<float>& lgfOutput(int bank) const { return banks_[bank].v; }
  const std::vector<float>& daaOutput(int bank) const { return banks_[bank].vt; }

 private:
  void poolWindowColumn(const float* window, int j);
  void poolRawColumns();
  void lgfColumn(const detail::Bank& bank, const float* const* cols, float* out) const;
  void head(detail::Bank& bank, int b);
  void aggregate(float* descriptor);
  void finish(Eigen::VectorXf& out, float* descriptor) const;  // bias, sigmoid, L2 norm

  EdenetArch arch_;
  bool zscore_ = true;
  Eigen::MatrixXf compress_;           // C' x C
  detail::RowMatrixXf agg_;            // d x E, columns in this engine's eta order
  Eigen::VectorXf agg_bias_, eta_, out_;
  Eigen::MatrixXf outs_;               // aggregateMany's d x views
  std::vector<detail::Bank> banks_;
  Eigen::MatrixXf xp_, z_;             // pooled column C x D'p, compressed C' x D'p
  std::vector<const float*> ptrs_;
  // Incremental state.
  std::vector<std::vector<float>> raw_;          // last pool_time raw columns
  std::vector<double> col_sum_, col_sumsq_;      // per window slot, for the z-score
  long pushed_ = 0;
  float offset_ = 0.0f, scale_ = 1.0f;           // the current window's z-score
};

}  // namespace edenet
