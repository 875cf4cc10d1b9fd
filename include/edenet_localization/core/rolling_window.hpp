// The rolling window: the newest L preprocessed columns (C x D' each) as a C x D' x L
// tensor, in a ring buffer, O(C * D') per push whatever L is.
#pragma once

#include <vector>

#include "edenet_localization/core/preprocess.hpp"

namespace edenet {

class RollingWindow {
 public:
  RollingWindow() = default;
  RollingWindow(int length, int channels, int depth_bins) { reset(length, channels, depth_bins); }

  /// Empties the window and (re)shapes it. Allocation happens only here.
  void reset(int length, int channels, int depth_bins);
  /// Empties the window, keeping its shape.
  void clear();

  /// Appends one column of channels * depth_bins floats (channel-major), evicting the
  /// oldest when full. `stamp` and `distance` label the column (distance may be NaN).
  void push(const float* column, double stamp, double distance);

  int length() const { return length_; }
  int channels() const { return channels_; }
  int depthBins() const { return depth_bins_; }
  int size() const { return size_; }
  bool full() const { return size_ == length_ && length_ > 0; }
  double fill() const { return length_ > 0 ? static_cast<double>(size_) / length_ : 0.0; }

  /// Column i, 0 = oldest, size() - 1 = newest.
  const float* column(int i) const { return &columns_[slot(i) * column_size_]; }
  double stamp(int i) const { return stamps_[slot(i)]; }
  double distance(int i) const { return distances_[slot(i)]; }

  /// Mean and standard deviation over every value in the window (O(1): kept from
  /// per-column sums). stddev() is 0 for a constant window.
  double mean() const;
  double stddev() const;

  /// Copies the window into `out` as [C][D'][L] (L fastest, oldest first), optionally
  /// z-score normalised. Requires full(). Cost C * D' * L.
  void copyTo(float* out, Normalization normalization) const;

 private:
  int slot(int i) const { return (head_ + i) % length_; }

  int length_ = 0, channels_ = 0, depth_bins_ = 0, column_size_ = 0;
  int head_ = 0;  // slot of the oldest column
  int size_ = 0;
  int pushes_since_resum_ = 0;
  std::vector<float> columns_;
  std::vector<double> stamps_, distances_;
  std::vector<double> col_sum_, col_sumsq_;  // per slot
  double sum_ = 0.0, sumsq_ = 0.0;           // over the window
};

}  // namespace edenet
