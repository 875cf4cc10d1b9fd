// What a window of raw columns is described by, for the map builder and the localizer
// alike (ROS-free): one incremental EDENet engine per depth- or channel-shifted view of the
// columns (the localizer's shift search; the map builder's one view is the columns as they
// are) and, with descriptor_dec_weight > 0, DEC's energy curves of the columns as recorded
// fused into each view's descriptor (model/dec_curves.hpp). DEC's depth bands already
// absorb the shift the search is for; the best of several views would otherwise also take
// the best of several noisy DEC similarities (docs/evaluation.md, "EDENet and DEC fused").
#pragma once

#include <vector>

#include "edenet_localization/model/dec_curves.hpp"
#include "edenet_localization/model/edenet.hpp"

namespace edenet {

class PlaceDescriber {
 public:
  /// `shift_bins`: one view per entry, the columns moved by that many depth bins (0: as
  /// they are); at least one. `channel_shifts`: one more view per entry after those, the
  /// columns as they are moved across that many channels (core/channel_shift.hpp); each
  /// must be smaller than the weights' channel count. Throws WeightsFileError as
  /// EdenetEngine does, std::invalid_argument on a shift the array cannot take.
  PlaceDescriber(const WeightsFile& weights, const EngineRequest& request, const DescriptorConfig& descriptor,
                 const std::vector<double>& shift_bins, const std::vector<int>& channel_shifts = {});

  /// Floats of one view's descriptor: EDENet's, plus DEC's when fused.
  int dim() const { return dim_; }
  int views() const { return static_cast<int>(engines_.size()); }
  int channels() const { return engines_.front().arch().channels; }

  /// Appends one raw column (C x D', as RollingWindow::push takes it). Once a full window
  /// has been pushed: writes views() x dim() floats (view-major) to `out` and returns true.
  bool pushColumn(const float* column, float* out);
  /// pushColumn in two steps (EdenetEngine's): append a column; describe the newest window
  /// (throws std::logic_error before ready()).
  void push(const float* column);
  bool ready() const { return engines_.front().ready(); }
  void describe(float* out);
  /// Forgets every pushed column (the window emptied).
  void reset();

  /// dim() for these weights and descriptor settings, before any engine is built.
  static int dimFor(const WeightsFile& weights, const EngineRequest& request, const DescriptorConfig& descriptor);

 private:
  std::vector<EdenetEngine> engines_;
  std::vector<double> shift_bins_;
  std::vector<int> channel_shifts_;  // per view: 0 for the depth views
  DescriptorConfig descriptor_;
  DecCurves dec_;
  int depth_bins_, edenet_dim_ = 0, dim_ = 0;
  std::vector<float> shifted_, curves_;
  Eigen::MatrixXf embeddings_;  // E x views: the views' aggregation input
};

}  // namespace edenet
