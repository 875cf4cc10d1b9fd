// DEC energy curves of the rolling window, and their fusion with the EDENet descriptor
// (ROS-free), held equal to dec_descriptor() and Fused of
// src/edenet_localization/evaluation/methods (test/python/test_dec_parity.py).
//
// DEC: the window as the model sees it (normalised as the preprocessing says), squared
// and averaged over the channels, summed into depth bands x along-track segments, log1p,
// centred, unit norm. The z-score is linear, so each column is reduced on arrival to its
// bands' sums of the channel means of x and x^2 (and its sums for the window's mean and
// spread): a descriptor costs bands x segments, not C x D' x L.
//
// Fused: [sqrt(1 - w) EDENet, sqrt(w) DEC], so the dot product of two fused descriptors is
// (1 - w) times EDENet's similarity plus w times DEC's and the result is again a unit
// vector: one nearest-neighbour search. DEC ignores polarity, a depth shift within a band
// and which side of the array saw an echo; on real ground the learned descriptor, trained
// on few lines, does not (docs/evaluation.md, "EDENet and DEC fused").
#pragma once

#include <string>
#include <vector>

namespace edenet {

/// descriptor_dec_weight of config/localizer.yaml: 0 = the EDENet descriptor alone.
struct DescriptorConfig {
  double dec_weight = 0.0;
  /// "" if valid, else "descriptor_dec_weight = ...: why".
  std::string validate() const;
  bool fused() const { return dec_weight > 0.0; }
  /// The map metadata's name of this descriptor for windows of D' x L: a map is matched
  /// only by the same one ("edenet" alone, the name maps had before the fusion).
  std::string canonical(int depth_bins, int length) const;
};

/// Depth bands and along-track segments of DEC at most (the largest divisors of D' and L
/// up to these). 25 segments did as well as 50 on the validation sets at half the size.
constexpr int kDecBands = 8;
constexpr int kDecSegments = 25;
int decBands(int depth_bins);
int decSegments(int length);

class DecCurves {
 public:
  DecCurves(int channels, int depth_bins, int length, bool zscore);

  int dim() const { return bands_ * segments_; }
  int bands() const { return bands_; }
  int segments() const { return segments_; }

  /// Appends one raw column (C x D', channel-major, as RollingWindow::push takes it).
  void pushColumn(const float* column);
  /// Once `length` columns have been pushed: writes the newest window's dim() values and
  /// returns true.
  bool describe(float* out);
  void reset() { pushed_ = 0; }

 private:
  int channels_, depth_bins_, length_, bands_, segments_;
  bool zscore_;
  // Per window slot (ring of `length`): per band the sums of the channel means of x and
  // x^2, and the column's sum and sum of squares over every value.
  std::vector<double> band_x_, band_xx_, col_sum_, col_sumsq_;
  std::vector<double> cells_;
  long pushed_ = 0;
};

/// Writes [sqrt(1 - w) edenet, sqrt(w) dec] into `out` (edenet_dim + dec_dim floats);
/// `out` may be `edenet` itself.
void fuseDescriptor(const float* edenet, int edenet_dim, const float* dec, int dec_dim, double dec_weight,
                    float* out);

}  // namespace edenet
