#include "edenet_localization/core/rolling_window.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace edenet {

void RollingWindow::reset(int length, int channels, int depth_bins) {
  if (length < 1 || channels < 1 || depth_bins < 1) {
    throw std::invalid_argument("RollingWindow: length, channels and depth_bins must be >= 1");
  }
  length_ = length;
  channels_ = channels;
  depth_bins_ = depth_bins;
  column_size_ = channels * depth_bins;
  columns_.assign(static_cast<size_t>(length) * column_size_, 0.0f);
  stamps_.assign(length, 0.0);
  distances_.assign(length, 0.0);
  col_sum_.assign(length, 0.0);
  col_sumsq_.assign(length, 0.0);
  clear();
}

void RollingWindow::clear() {
  head_ = 0;
  size_ = 0;
  sum_ = sumsq_ = 0.0;
  pushes_since_resum_ = 0;
}

void RollingWindow::push(const float* column, double stamp, double distance) {
  int s;
  if (size_ < length_) {
    s = slot(size_);
    ++size_;
  } else {
    s = head_;  // overwrite the oldest
    sum_ -= col_sum_[s];
    sumsq_ -= col_sumsq_[s];
    head_ = (head_ + 1) % length_;
  }
  std::copy(column, column + column_size_, &columns_[static_cast<size_t>(s) * column_size_]);
  double cs = 0.0, css = 0.0;
  for (int k = 0; k < column_size_; ++k) {
    cs += column[k];
    css += static_cast<double>(column[k]) * column[k];
  }
  col_sum_[s] = cs;
  col_sumsq_[s] = css;
  stamps_[s] = stamp;
  distances_[s] = distance;
  sum_ += cs;
  sumsq_ += css;
  // Adding and subtracting column sums accumulates rounding; re-add the stored sums every
  // L pushes (O(L) every L pushes: O(1) amortised).
  if (++pushes_since_resum_ >= length_) {
    sum_ = sumsq_ = 0.0;
    for (int i = 0; i < size_; ++i) {
      sum_ += col_sum_[slot(i)];
      sumsq_ += col_sumsq_[slot(i)];
    }
    pushes_since_resum_ = 0;
  }
}

double RollingWindow::mean() const {
  if (size_ == 0) return 0.0;
  return sum_ / (static_cast<double>(size_) * column_size_);
}

double RollingWindow::stddev() const {
  if (size_ == 0) return 0.0;
  const double n = static_cast<double>(size_) * column_size_;
  const double m = sum_ / n;
  return std::sqrt(std::max(0.0, sumsq_ / n - m * m));
}

void RollingWindow::copyTo(float* out, Normalization normalization) const {
  if (!full()) throw std::logic_error("RollingWindow::copyTo: window is not full");
  float offset = 0.0f, scale = 1.0f;
  if (normalization == Normalization::kZScore) {
    offset = static_cast<float>(mean());
    const double sd = stddev();
    // A constant window (all zeros after dewow, say) has no contrast to normalise.
    scale = sd > 1e-12 ? static_cast<float>(1.0 / sd) : 1.0f;
  }
  for (int i = 0; i < length_; ++i) {
    const float* col = column(i);
    for (int k = 0; k < column_size_; ++k) {
      out[static_cast<size_t>(k) * length_ + i] = (col[k] - offset) * scale;
    }
  }
}

}  // namespace edenet
