#include "edenet_localization/model/dec_curves.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace edenet {
namespace {

// The largest divisor of n not above at_most: a window of other size still splits evenly
// (dec.py's _divisor).
int largestDivisor(int n, int at_most) {
  for (int k = std::min(n, at_most); k > 1; --k) {
    if (n % k == 0) return k;
  }
  return 1;
}

}  // namespace

int decBands(int depth_bins) { return largestDivisor(depth_bins, kDecBands); }
int decSegments(int length) { return largestDivisor(length, kDecSegments); }

std::string DescriptorConfig::validate() const {
  if (!std::isfinite(dec_weight) || dec_weight < 0.0 || dec_weight >= 1.0) {
    std::ostringstream s;
    s << "descriptor_dec_weight = " << dec_weight << ": must be in [0, 1) (0 = the EDENet descriptor alone)";
    return s.str();
  }
  return "";
}

std::string DescriptorConfig::canonical(int depth_bins, int length) const {
  if (!fused()) return "edenet";
  std::ostringstream s;
  s.precision(10);
  s << "edenet*dec(weight=" << dec_weight << ",bands=" << decBands(depth_bins) << ",segments=" << decSegments(length)
    << ")";
  return s.str();
}

DecCurves::DecCurves(int channels, int depth_bins, int length, bool zscore)
    : channels_(channels),
      depth_bins_(depth_bins),
      length_(length),
      bands_(decBands(depth_bins)),
      segments_(decSegments(length)),
      zscore_(zscore) {
  if (channels < 1 || depth_bins < 1 || length < 1) {
    throw std::invalid_argument("DEC curves of a " + std::to_string(channels) + " x " + std::to_string(depth_bins) +
                                " x " + std::to_string(length) + " window: every size must be positive");
  }
  band_x_.assign(static_cast<size_t>(length) * bands_, 0.0);
  band_xx_.assign(band_x_.size(), 0.0);
  col_sum_.assign(length, 0.0);
  col_sumsq_.assign(length, 0.0);
  cells_.resize(static_cast<size_t>(dim()));
}

void DecCurves::pushColumn(const float* column) {
  const int slot = static_cast<int>(pushed_ % length_);
  double* bx = &band_x_[static_cast<size_t>(slot) * bands_];
  double* bxx = &band_xx_[static_cast<size_t>(slot) * bands_];
  std::fill(bx, bx + bands_, 0.0);
  std::fill(bxx, bxx + bands_, 0.0);
  const int per_band = depth_bins_ / bands_;
  double sum = 0.0, sumsq = 0.0;
  for (int c = 0; c < channels_; ++c) {
    const float* x = column + static_cast<size_t>(c) * depth_bins_;
    for (int d = 0; d < depth_bins_; ++d) {
      const double v = x[d];
      bx[d / per_band] += v;
      bxx[d / per_band] += v * v;
    }
  }
  for (int b = 0; b < bands_; ++b) {
    sum += bx[b];
    sumsq += bxx[b];
    bx[b] /= channels_;  // channel means
    bxx[b] /= channels_;
  }
  col_sum_[slot] = sum;
  col_sumsq_[slot] = sumsq;
  ++pushed_;
}

bool DecCurves::describe(float* out) {
  if (pushed_ < length_) return false;
  // The window's z-score as RollingWindow::copyTo computes it: population spread over every
  // value, a constant window only shifted.
  double mean = 0.0, scale = 1.0;
  if (zscore_) {
    double sum = 0.0, sumsq = 0.0;
    for (int l = 0; l < length_; ++l) {
      sum += col_sum_[l];
      sumsq += col_sumsq_[l];
    }
    const double n = static_cast<double>(channels_) * depth_bins_ * length_;
    mean = sum / n;
    const double sd = std::sqrt(std::max(0.0, sumsq / n - mean * mean));
    if (sd > 1e-12) scale = 1.0 / sd;
  }
  // Energy of a cell: sum over its bins and columns of the channel mean of ((x - mean) s)^2
  // = s^2 (sum of mean x^2 - 2 mean (sum of mean x) + bins mean^2).
  const int per_segment = length_ / segments_;
  const double cell_values = static_cast<double>(depth_bins_ / bands_) * per_segment;
  const long oldest = pushed_ - length_;
  std::fill(cells_.begin(), cells_.end(), 0.0);
  for (int l = 0; l < length_; ++l) {
    const size_t slot = static_cast<size_t>((oldest + l) % length_);
    const int g = l / per_segment;
    for (int b = 0; b < bands_; ++b) {
      // band-major, segment fastest: dec.py's reshape(n, bands, ., segments, .).
      cells_[static_cast<size_t>(b) * segments_ + g] +=
          band_xx_[slot * bands_ + b] - 2.0 * mean * band_x_[slot * bands_ + b];
    }
  }
  double centre = 0.0;
  for (double& e : cells_) {
    e = std::log1p(std::max(0.0, scale * scale * (e + cell_values * mean * mean)));
    centre += e;
  }
  centre /= static_cast<double>(cells_.size());
  double norm = 0.0;
  for (double& e : cells_) {
    e -= centre;
    norm += e * e;
  }
  const double inv = 1.0 / std::max(std::sqrt(norm), 1e-12);
  for (size_t i = 0; i < cells_.size(); ++i) out[i] = static_cast<float>(cells_[i] * inv);
  return true;
}

void fuseDescriptor(const float* edenet, int edenet_dim, const float* dec, int dec_dim, double dec_weight,
                    float* out) {
  const float a = static_cast<float>(std::sqrt(1.0 - dec_weight)), b = static_cast<float>(std::sqrt(dec_weight));
  for (int i = 0; i < edenet_dim; ++i) out[i] = a * edenet[i];
  for (int i = 0; i < dec_dim; ++i) out[edenet_dim + i] = b * dec[i];
}

}  // namespace edenet
