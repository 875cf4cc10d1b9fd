#include "edenet_localization/localize/confidence_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "edenet_localization/util/text.hpp"

namespace edenet {

std::vector<double> parseConfidenceModel(const std::string& text) {
  std::vector<double> w;
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    double v = NAN;
    if (!parseWholeNumber(item, &v) || !std::isfinite(v)) {
      throw std::invalid_argument("coefficient '" + item + "' is not a finite number");
    }
    w.push_back(v);
  }
  if (!w.empty() && w.size() != 4 && w.size() != 5) {
    throw std::invalid_argument(std::to_string(w.size()) +
                                " coefficients, expected 5 (bias w_confidence w_match w_held w_gap), 4 (no"
                                " w_gap) or none");
  }
  return w;
}

double applyConfidenceModel(const std::vector<double>& model, const ConfidenceFeatures& f) {
  if (model.empty()) return f.base_confidence;
  // The base is clamped away from 0 and 1 so its logit stays finite (and a knot at 1.0
  // still leaves the other features a say).
  const double p = std::clamp(f.base_confidence, 1e-3, 1.0 - 1e-3);
  const double z = model[0] + model[1] * std::log(p / (1.0 - p)) + model[2] * f.match_mean +
                   model[3] * std::min(std::max(f.held_m, 0.0), kHeldCapM) / kHeldCapM +
                   (model.size() > 4 ? model[4] * f.match_gap : 0.0);
  return 1.0 / (1.0 + std::exp(-z));
}

void MatchMemory::reset(double prior, double prior_m) {
  weight_ = 1.0 - std::exp(-std::max(prior_m, 0.0) / kMatchMemoryM);
  sum_ = weight_ * prior;
}

void MatchMemory::add(double travel_m, double distance) {
  // The first distance after a reset without prior is the whole average.
  const double keep = weight_ > 0 ? std::exp(-std::max(travel_m, 0.0) / kMatchMemoryM) : 0.0;
  sum_ = keep * sum_ + (1.0 - keep) * distance;
  weight_ = keep * weight_ + (1.0 - keep);
}

void HeldTravel::reset() {
  recent_.clear();
  travel_ = held_ = 0.0;
}

void HeldTravel::pin(double easting, double northing, double held_m) {
  reset();
  held_ = held_m;
  recent_.push_back({0.0, easting, northing});
}

double HeldTravel::update(double moved, double easting, double northing, double radius_m, double baseline_m) {
  moved = std::max(moved, 0.0);
  bool held = false;
  if (!recent_.empty()) {
    const Sample& last = recent_.back();
    held = std::hypot(easting - last.easting, northing - last.northing) <= moved + radius_m;
  }
  travel_ += moved;
  if (held && baseline_m > 0) {
    // Keep one sample at or beyond the baseline: the displacement is compared over it.
    while (recent_.size() > 1 && travel_ - recent_[1].travel >= baseline_m) recent_.pop_front();
    const Sample& first = recent_.front();
    const double along = travel_ - first.travel;
    // The chord of a curved road is shorter than its arc by a few centimetres over 10 m.
    if (along >= baseline_m &&
        std::fabs(std::hypot(easting - first.easting, northing - first.northing) - along) > radius_m) {
      held = false;
    }
  }
  if (!held || baseline_m <= 0) {
    // A broken place starts again; without a baseline only the last sample is compared.
    recent_.clear();
    if (!held) travel_ = 0.0;
  }
  held_ = held ? held_ + moved : 0.0;
  recent_.push_back({travel_, easting, northing});
  return held_;
}

double MatchMemory::mean() const { return weight_ > 0 ? sum_ / weight_ : 0.0; }

}  // namespace edenet
