// The published confidence from more than the posterior. The filter's calibrated mass near
// its estimate says how concentrated the hypotheses are, not whether the ground matches:
// on a lane the map never drove the particles still gather on the least-bad place, and
// the calibrated mass alone puts a tenth of those outputs above 0.5 (docs/localizer.md).
// What gives such a place away is that its matches have been poor for tens of metres and
// that it has not held while the vehicle drove. A logistic model over those features,
// fitted on validation replays (scripts/fit_confidence_model.py), gives the
// probability of being within confidence_radius_m.
#pragma once

#include <deque>
#include <string>
#include <vector>

namespace edenet {

/// Travel over which the match distances are averaged (exponential memory): long enough
/// that a few bad windows do not look like another road, short enough that leaving the
/// map shows within tens of metres (validation worlds: 10-160 m measured, docs/localizer.md).
constexpr double kMatchMemoryM = 40.0;
/// The held distance counts up to this much travel: on the unmapped lane of the validation
/// worlds look-alikes held 15-60 m with good matches, right places mostly hundreds, so
/// the model must tell 50 m from 100 m (a cap of 50 m: confident false fixes on that lane
/// 1.95 % of outputs, 100 m: 1.55 %, at calibration errors no worse; docs/localizer.md,
/// "Sixteen validation worlds").
constexpr double kHeldCapM = 100.0;

struct ConfidenceFeatures {
  double base_confidence = 0.0;  ///< the filter's calibrated confidence (its knots)
  double match_mean = 0.0;       ///< descriptor distance to the estimate's entry, over kMatchMemoryM
  double held_m = 0.0;           ///< travel over which the winning place has held
  /// How much closer the window's best retrieval away from the estimate (beyond
  /// null_alternative_radius_m) is than the estimate's own entry (descriptor distance
  /// alternative - estimate), over kMatchMemoryM: near zero or above where the estimate is
  /// the place, negative where the ground matches elsewhere better than the place followed
  /// (validation worlds: right places -0.03..0.06 (p10-p90), the unmapped lane's confident
  /// outputs -0.14..-0.08).
  double match_gap = 0.0;
};

/// "bias w_confidence w_match w_held [w_gap]" (what filter_confidence_model holds): the
/// confidence is sigmoid(bias + w_confidence logit(base) + w_match match_mean + w_held
/// min(held, kHeldCapM) / kHeldCapM + w_gap match_gap); four coefficients: w_gap 0 (a
/// model fitted before the gap was a feature). Empty text: no model (the base confidence).
/// Throws std::invalid_argument naming the fault.
std::vector<double> parseConfidenceModel(const std::string& text);

/// The confidence under `model` (empty: f.base_confidence).
double applyConfidenceModel(const std::vector<double>& model, const ConfidenceFeatures& f);

/// The exponential average of the match distance over kMatchMemoryM of travel.
class MatchMemory {
 public:
  /// Forget the history. The average then starts at `prior` as if `prior_m` of travel had
  /// matched that well: one good window is no evidence, so a fresh start earns its match
  /// over the first metres instead of inheriting its first window's (validation worlds: in
  /// snow every confident false fix was in the first 5 s; docs/localizer.md, "The match
  /// history starts from a prior"). prior_m 0: start at the first distance added.
  void reset(double prior = 0.0, double prior_m = 0.0);
  /// One update: `travel_m` moved since the last (>= 0), `distance` its match.
  void add(double travel_m, double distance);
  double mean() const;

 private:
  // Decayed sums of the weighted distances and of the weights (the prior's included: it
  // decays as data does).
  double sum_ = 0.0, weight_ = 0.0;
};

/// How far the winning place has held: the travel over which the estimate moved as the
/// odometry says. A place breaks when one update jumps further than the travel plus
/// `radius_m`, or when over the last `baseline_m` of travel the estimate's displacement and
/// the travel differ by more than `radius_m`: a slip along the road to a look-alike a few
/// metres away moves the estimate a little at each update, never a jump, and the old rule
/// let such a place keep its held travel, and its confidence, after it had slipped
/// (validation worlds: rain's 4-5 m slips at 0.9 confidence; docs/localizer.md, "A place
/// holds while it moves as the odometry says").
class HeldTravel {
 public:
  /// No place yet.
  void reset();
  /// `easting, northing` vouched for as if it had held over `held_m` (an operator's seed).
  void pin(double easting, double northing, double held_m);
  /// The estimate after `moved` (>= 0) of travel; returns the held travel.
  double update(double moved, double easting, double northing, double radius_m, double baseline_m);
  double held() const { return held_; }

 private:
  struct Sample {
    double travel, easting, northing;  // the hold's travel when the estimate was there
  };
  std::deque<Sample> recent_;  // the hold's last baseline_m (and the sample just before)
  double travel_ = 0.0, held_ = 0.0;
};

}  // namespace edenet
