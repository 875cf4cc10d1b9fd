#include "edenet_localization/model/place_describer.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "edenet_localization/core/channel_shift.hpp"
#include "edenet_localization/core/depth_shift.hpp"

namespace edenet {

PlaceDescriber::PlaceDescriber(const WeightsFile& weights, const EngineRequest& request,
                               const DescriptorConfig& descriptor, const std::vector<double>& shift_bins,
                               const std::vector<int>& channel_shifts)
    : shift_bins_(shift_bins),
      channel_shifts_(shift_bins.size(), 0),
      descriptor_(descriptor),
      // The engine refuses a request whose preprocessing differs from the weights': the
      // weights' normalisation is the window's.
      dec_(weights.arch.channels, request.depth_bins, request.length,
           weights.preprocess.normalization == Normalization::kZScore),
      depth_bins_(request.depth_bins) {
  if (shift_bins.empty()) throw std::invalid_argument("a place describer needs at least one view (depth shift)");
  const std::string bad = descriptor.validate();
  if (!bad.empty()) throw std::invalid_argument(bad);
  for (const int c : channel_shifts) {
    if (c == 0 || std::abs(c) >= weights.arch.channels) {
      throw std::invalid_argument("search_channel_shifts: a shift of " + std::to_string(c) + " for weights of " +
                                  std::to_string(weights.arch.channels) +
                                  " channel(s): must be non-zero and smaller than the channel count");
    }
    shift_bins_.push_back(0.0);
    channel_shifts_.push_back(c);
  }
  for (size_t s = 0; s < shift_bins_.size(); ++s) engines_.emplace_back(weights, request);
  edenet_dim_ = engines_.front().descriptorDim();
  dim_ = dimFor(weights, request, descriptor);
  shifted_.resize(static_cast<size_t>(channels()) * depth_bins_);
  curves_.resize(static_cast<size_t>(dec_.dim()));
}

int PlaceDescriber::dimFor(const WeightsFile& weights, const EngineRequest& request,
                           const DescriptorConfig& descriptor) {
  return weights.arch.descriptor_dim + (descriptor.fused() ? decBands(request.depth_bins) * decSegments(request.length) : 0);
}

void PlaceDescriber::reset() {
  for (EdenetEngine& e : engines_) e.reset();
  dec_.reset();
}

bool PlaceDescriber::pushColumn(const float* column, float* out) {
  push(column);
  if (!ready()) return false;
  describe(out);
  return true;
}

void PlaceDescriber::push(const float* column) {
  for (size_t s = 0; s < engines_.size(); ++s) {
    const float* in = column;
    if (channel_shifts_[s] != 0) {
      shiftChannels(column, channels(), depth_bins_, channel_shifts_[s], shifted_.data());
      in = shifted_.data();
    } else if (shift_bins_[s] != 0.0) {
      shiftDepth(column, channels(), depth_bins_, shift_bins_[s], shifted_.data());
      in = shifted_.data();
    }
    engines_[s].push(in);  // every engine sees the same columns, so they are ready together
  }
  if (descriptor_.fused()) dec_.pushColumn(column);
}

void PlaceDescriber::describe(float* out) {
  if (engines_.size() == 1) {
    engines_.front().describe(out);
  } else {
    // One aggregation for every view: its matrix is shared and the views' largest cost.
    embeddings_.resize(engines_.front().embedding().size(), static_cast<Eigen::Index>(engines_.size()));
    for (size_t s = 0; s < engines_.size(); ++s) {
      engines_[s].embed();
      embeddings_.col(static_cast<Eigen::Index>(s)) = engines_[s].embedding();
    }
    engines_.front().aggregateMany(embeddings_, out, static_cast<size_t>(dim_));
  }
  if (!descriptor_.fused()) return;
  dec_.describe(curves_.data());
  for (size_t s = 0; s < engines_.size(); ++s) {
    float* view = out + s * static_cast<size_t>(dim_);
    fuseDescriptor(view, edenet_dim_, curves_.data(), dec_.dim(), descriptor_.dec_weight, view);
  }
}

}  // namespace edenet
