#include "edenet_localization/localize/place_filter.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace edenet {
namespace {
constexpr double kMassTieTolerance = 1e-12;  // of a posterior mass <= 1
}  // namespace

std::string FilterConfig::validate() const {
  std::ostringstream s;
  auto bad = [&s](const char* name, double v, const char* allowed) {
    s << name << " = " << v << ": " << allowed;
    return s.str();
  };
  if (particles < 10 || particles > 100000) return bad("filter_particles", particles, "must be in [10, 100000]");
  if (!(likelihood_sigma > 0)) return bad("filter_likelihood_sigma", likelihood_sigma, "must be > 0");
  if (!(outlier_distance > 0)) return bad("filter_outlier_distance", outlier_distance, "must be > 0");
  if (!(evidence_length_m > 0)) return bad("filter_evidence_length_m", evidence_length_m, "must be > 0");
  if (!(null_distance >= 0)) return bad("filter_null_distance", null_distance, "must be >= 0 (0: no off-map hypothesis)");
  if (!(null_alternative_weight >= 0 && null_alternative_weight <= 1))
    return bad("filter_null_alternative_weight", null_alternative_weight, "must be in [0, 1]");
  if (!(null_alternative_radius_m > 0))
    return bad("filter_null_alternative_radius_m", null_alternative_radius_m, "must be > 0");
  if (!(null_transition >= 0 && null_transition < 0.5))
    return bad("filter_null_transition", null_transition, "must be in [0, 0.5)");
  if (!(motion_noise >= 0 && motion_noise < 1)) return bad("filter_motion_noise", motion_noise, "must be in [0, 1)");
  if (!(motion_noise_floor_m >= 0)) return bad("filter_motion_noise_floor_m", motion_noise_floor_m, "must be >= 0");
  if (!(injection_fraction > 0 && injection_fraction <= 0.5))
    return bad("filter_injection_fraction", injection_fraction, "must be in (0, 0.5]");
  if (!(injection_weight > 0 && injection_weight <= 1))
    return bad("filter_injection_weight", injection_weight, "must be in (0, 1]");
  if (!(cluster_radius_m > 0)) return bad("filter_cluster_radius_m", cluster_radius_m, "must be > 0");
  if (!(confidence_radius_m > 0)) return bad("filter_confidence_radius_m", confidence_radius_m, "must be > 0");
  if (!(lost_confidence >= 0 && lost_confidence <= tracking_confidence && tracking_confidence <= 1))
    return bad("filter_lost_confidence", lost_confidence, "must satisfy 0 <= lost <= tracking <= 1");
  if (!(match_prior_m >= 0 && match_prior_m <= 1000))
    return bad("filter_match_prior_m", match_prior_m, "must be in [0, 1000]");
  if (!(verify_length_m >= 0 && verify_length_m <= 1000))
    return bad("filter_verify_length_m", verify_length_m, "must be in [0, 1000]");
  if (!(hold_baseline_m >= 0 && hold_baseline_m <= 1000))
    return bad("filter_hold_baseline_m", hold_baseline_m, "must be in [0, 1000]");
  if (!(gap_sample_entries >= 0 && gap_sample_entries <= 1000000))
    return bad("filter_gap_sample_entries", gap_sample_entries, "must be in [0, 1000000]");
  return "";
}

std::vector<std::pair<double, double>> parseCalibration(const std::string& text) {
  std::vector<std::pair<double, double>> knots;
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    const size_t colon = item.find(':');
    double raw = 0, cal = 0;
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no ':'");
      raw = std::stod(item.substr(0, colon));
      cal = std::stod(item.substr(colon + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("knot '" + item + "': expected raw:calibrated, e.g. 0.5:0.4");
    }
    if (!(raw > 0 && raw <= 1 && cal >= 0 && cal <= 1)) {
      throw std::invalid_argument("knot '" + item + "': both values must be in (0, 1] resp. [0, 1]");
    }
    if (!knots.empty() && (raw <= knots.back().first || cal < knots.back().second)) {
      throw std::invalid_argument("knot '" + item + "': raw values must increase and calibrated ones not decrease");
    }
    knots.emplace_back(raw, cal);
  }
  return knots;
}

double calibrate(const std::vector<std::pair<double, double>>& knots, double raw) {
  if (knots.empty()) return raw;
  double x0 = 0.0, y0 = 0.0;
  for (const auto& [x1, y1] : knots) {
    if (raw <= x1) return y0 + (y1 - y0) * (raw - x0) / (x1 - x0);
    x0 = x1;
    y0 = y1;
  }
  return y0;  // beyond the last knot: no evidence that it gets better
}

const char* filterStatusName(FilterStatus status) {
  switch (status) {
    case FilterStatus::kInitializing: return "initializing";
    case FilterStatus::kLost: return "lost";
    case FilterStatus::kRelocalizing: return "relocalizing";
    case FilterStatus::kTracking: return "tracking";
  }
  return "unknown";
}

double alternativeDistance(const DescriptorMap& map, const std::vector<Neighbor>& retrieved, double x, double y,
                           double radius_m) {
  for (const Neighbor& n : retrieved) {  // best first
    if (std::hypot(map.easting[n.index] - x, map.northing[n.index] - y) > radius_m) return n.distance;
  }
  return retrieved.back().distance;
}

FilterStatus statusOfConfidence(const FilterConfig& config, double confidence) {
  return confidence >= config.tracking_confidence ? FilterStatus::kTracking
         : confidence < config.lost_confidence    ? FilterStatus::kLost
                                                  : FilterStatus::kRelocalizing;
}

PlaceFilter::PlaceFilter(const MapTrack& track, const FilterConfig& config)
    : track_(track), config_(config), rng_(config.seed), null_weight_(config.null_distance > 0 ? 0.5 : 0.0) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("filter parameter " + error);
  if (track.map().size() == 0) throw std::invalid_argument("filter: the map is empty");
}

void PlaceFilter::reset() {
  particles_.clear();
  null_weight_ = config_.null_distance > 0 ? 0.5 : 0.0;
  rng_.seed(config_.seed);
}

void PlaceFilter::predict(double distance_m) {
  const double sigma = config_.motion_noise * std::fabs(distance_m) + config_.motion_noise_floor_m;
  std::normal_distribution<double> noise(0.0, sigma);
  for (Particle& p : particles_) {
    p.arc = std::clamp(p.arc + distance_m + noise(rng_), 0.0, track_.length(p.run));
  }
}

double PlaceFilter::likelihood(const float* queries, int count, uint32_t entry, double evidence) const {
  const DescriptorMap& map = track_.map();
  const double sq = closestSquaredDistance(queries, count, map.descriptor(entry), map.dim);
  // The floor (in matchLikelihood): beyond outlier_distance a match carries no information.
  return matchLikelihood(sq, evidence);
}

double PlaceFilter::matchLikelihood(double squared_distance, double evidence) const {
  const double two_s2 = 2.0 * config_.likelihood_sigma * config_.likelihood_sigma;
  const double l = std::exp(-squared_distance / two_s2) +
                   std::exp(-config_.outlier_distance * config_.outlier_distance / two_s2);
  return evidence == 1.0 ? l : std::pow(l, evidence);
}

void PlaceFilter::inject(const std::vector<Neighbor>& retrieved, double weight, size_t count) {
  if (retrieved.empty()) return;
  // Lowest weights make room; the new particles go to the retrievals in rank order.
  std::sort(particles_.begin(), particles_.end(), [](const Particle& a, const Particle& b) { return a.weight > b.weight; });
  if (particles_.size() + count > static_cast<size_t>(config_.particles)) {
    const size_t capacity = static_cast<size_t>(config_.particles);
    particles_.resize(count >= capacity ? 0 : capacity - count);
  }
  for (size_t k = 0; k < count; ++k) {
    const uint32_t entry = retrieved[k % retrieved.size()].index;
    particles_.push_back({track_.runOf(entry), track_.arcOf(entry), weight});
  }
}

void PlaceFilter::normalize() {
  double total = null_weight_;
  for (const Particle& p : particles_) total += p.weight;
  if (!(total > 0)) {
    null_weight_ = config_.null_distance > 0 ? 0.5 : 0.0;
    for (Particle& p : particles_) p.weight = (1.0 - null_weight_) / particles_.size();
    return;
  }
  for (Particle& p : particles_) p.weight /= total;
  // Neither side may reach certainty: both must stay able to win back the mass.
  null_weight_ = config_.null_distance > 0 ? std::clamp(null_weight_ / total, 1e-9, 1.0 - 1e-9) : 0.0;
}

void PlaceFilter::resampleIfDegenerate() {
  const double mass = 1.0 - null_weight_;  // the particles' share of the posterior
  double sum_sq = 0.0;
  for (const Particle& p : particles_) sum_sq += p.weight * p.weight;
  const double ess = mass * mass / sum_sq;
  if (ess >= 0.5 * particles_.size()) return;
  // Systematic resampling: low variance, keeps the particle count.
  std::vector<Particle>& out = resampled_;
  out.clear();
  const size_t n = particles_.size();
  const double step = mass / n;
  double u = std::uniform_real_distribution<double>(0.0, step)(rng_);
  double cumulative = particles_[0].weight;
  size_t i = 0;
  for (size_t k = 0; k < n; ++k, u += step) {
    while (u > cumulative && i + 1 < n) cumulative += particles_[++i].weight;
    out.push_back({particles_[i].run, particles_[i].arc, step});
  }
  particles_.swap(out);
}

double PlaceFilter::nullSquaredDistance(const std::vector<Neighbor>& retrieved) const {
  const double fixed = config_.null_distance;
  const double w = config_.null_alternative_weight;
  if (w <= 0 || particles_.empty() || retrieved.empty()) return fixed * fixed;
  // The leading place (the heaviest particle) and the best retrieval away from it: off the
  // map, the place the filter follows matches no better than somewhere else does.
  const Particle* lead = &particles_[0];
  for (const Particle& p : particles_) {
    if (p.weight > lead->weight) lead = &p;
  }
  double x = 0.0, y = 0.0;
  track_.positionAt(lead->run, lead->arc, &x, &y);
  const double alternative = alternativeDistance(track_.map(), retrieved, x, y, config_.null_alternative_radius_m);
  const double d = (1.0 - w) * fixed + w * alternative;
  return d * d;
}

void PlaceFilter::update(const float* queries, int count, const std::vector<Neighbor>& retrieved, double evidence) {
  if (particles_.empty()) {
    // First evidence: every particle starts at a retrieval.
    inject(retrieved, 1.0, static_cast<size_t>(config_.particles));
  } else {
    const size_t count = std::max<size_t>(1, static_cast<size_t>(config_.injection_fraction * config_.particles));
    inject(retrieved, config_.injection_weight * (1.0 - null_weight_) / particles_.size(), count);
  }
  if (particles_.empty()) return;
  if (config_.null_distance > 0) {
    // Transition first (the vehicle may have driven onto or off the mapped road), then
    // the off-map hypothesis is weighed like a match at null_distance (blended with the
    // best alternative's distance by null_alternative_weight).
    const double a = config_.null_transition * evidence;
    const double moved = null_weight_ * (1.0 - a) + (1.0 - null_weight_) * a;
    const double scale = (1.0 - moved) / std::max(1e-12, 1.0 - null_weight_);
    for (Particle& p : particles_) p.weight *= scale;
    null_weight_ = moved * matchLikelihood(nullSquaredDistance(retrieved), evidence);
  }
  // Particles crowd onto a few map entries: each entry's likelihood is computed once
  // (sorted scratch vectors, which keep their capacity: nothing allocated per update).
  particle_entries_.resize(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) particle_entries_[i] = track_.entryAt(particles_[i].run, particles_[i].arc);
  entries_.assign(particle_entries_.begin(), particle_entries_.end());
  std::sort(entries_.begin(), entries_.end());
  entries_.erase(std::unique(entries_.begin(), entries_.end()), entries_.end());
  entry_likelihoods_.resize(entries_.size());
  for (size_t k = 0; k < entries_.size(); ++k) entry_likelihoods_[k] = likelihood(queries, count, entries_[k], evidence);
  for (size_t i = 0; i < particles_.size(); ++i) {
    const size_t k = static_cast<size_t>(
        std::lower_bound(entries_.begin(), entries_.end(), particle_entries_[i]) - entries_.begin());
    particles_[i].weight *= entry_likelihoods_[k];
  }
  normalize();
  resampleIfDegenerate();
}

void PlaceFilter::applyPrior(double easting, double northing, double sigma_m, double evidence) {
  if (particles_.empty() || !(sigma_m > 0)) return;
  const double two_s2 = 2.0 * sigma_m * sigma_m;
  const double floor = std::exp(-9.0 / 2.0);  // beyond 3 sigma the fix says nothing more
  double x = 0.0, y = 0.0;
  for (Particle& p : particles_) {
    track_.positionAt(p.run, p.arc, &x, &y);
    const double d2 = (x - easting) * (x - easting) + (y - northing) * (y - northing);
    p.weight *= std::pow(std::exp(-d2 / two_s2) + floor, evidence);
  }
  // The off-map hypothesis is as likely as a place at the fix's 1-sigma distance.
  null_weight_ *= std::pow(std::exp(-0.5) + floor, evidence);
  normalize();
}

std::string PlaceFilter::seedAround(double easting, double northing, double sigma_m, double yaw) {
  std::ostringstream why;
  why << std::fixed << std::setprecision(2) << "initial pose (" << easting << ", " << northing << ") sigma "
      << sigma_m << " m: ";
  if (!std::isfinite(easting) || !std::isfinite(northing) || !std::isfinite(sigma_m) || !(sigma_m > 0)) {
    return why.str() + "position and sigma must be finite, sigma > 0";
  }
  // One pass over the map: a seed is rare (an operator's click), so no spatial index.
  const DescriptorMap& map = track_.map();
  const double r2 = kSeedSigmas * kSeedSigmas * sigma_m * sigma_m;
  const double two_s2 = 2.0 * sigma_m * sigma_m;
  std::vector<uint32_t> entries;
  std::vector<double> weights;
  double nearest2 = INFINITY;
  // With a yaw, the entries heading its way first; none near (a one-way map driven the
  // other way, a careless arrow): all of them, and the evidence decides.
  for (const bool directed : {std::isfinite(yaw), false}) {
    for (uint32_t i = 0; i < map.size(); ++i) {
      if (directed && std::isfinite(map.heading[i]) && std::cos(map.heading[i] - yaw) < 0.0) continue;
      const double dx = map.easting[i] - easting, dy = map.northing[i] - northing;
      const double d2 = dx * dx + dy * dy;
      nearest2 = std::min(nearest2, d2);
      if (d2 > r2) continue;
      entries.push_back(i);
      weights.push_back(std::exp(-d2 / two_s2));
    }
    if (!entries.empty() || !std::isfinite(yaw)) break;
  }
  if (entries.empty()) {
    why << "no map entry within " << std::setprecision(0) << kSeedSigmas << " sigma (" << std::setprecision(2)
        << kSeedSigmas * sigma_m << " m); the nearest is " << std::sqrt(nearest2) << " m away";
    return why.str();
  }
  reset();
  std::discrete_distribution<size_t> pick(weights.begin(), weights.end());
  const double weight = (1.0 - null_weight_) / config_.particles;
  for (int k = 0; k < config_.particles; ++k) {
    const uint32_t e = entries[pick(rng_)];
    particles_.push_back({track_.runOf(e), track_.arcOf(e), weight});
  }
  return "";
}

void PlaceFilter::particlePoses(std::vector<ParticlePose>* out) const {
  out->resize(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) {
    const Particle& p = particles_[i];
    ParticlePose& o = (*out)[i];
    track_.positionAt(p.run, p.arc, &o.easting, &o.northing);
    o.heading = track_.headingAt(p.run, p.arc);
    o.weight = p.weight;
  }
}

FilterEstimate PlaceFilter::estimate() const {
  FilterEstimate e;
  if (particles_.empty()) return e;
  const size_t n = particles_.size();
  x_.resize(n);
  y_.resize(n);
  for (size_t i = 0; i < n; ++i) track_.positionAt(particles_[i].run, particles_[i].arc, &x_[i], &y_[i]);
  // The densest place: the particle with the most posterior mass within cluster_radius_m.
  const double r2 = config_.cluster_radius_m * config_.cluster_radius_m;
  weights_.resize(n);
  for (size_t i = 0; i < n; ++i) weights_[i] = particles_[i].weight;
  const std::vector<double>& mass = disc_mass_.compute(x_, y_, weights_, config_.cluster_radius_m);
  // The first of the densest: particles with the same neighbours have the same mass up to
  // the order of its sums.
  const double densest = *std::max_element(mass.begin(), mass.end());
  const size_t best = static_cast<size_t>(
      std::find_if(mass.begin(), mass.end(), [densest](double m) { return m >= densest - kMassTieTolerance; }) -
      mass.begin());
  double mx = 0.0, my = 0.0, mw = 0.0;
  for (size_t j = 0; j < n; ++j) {
    const double dx = x_[best] - x_[j], dy = y_[best] - y_[j];
    if (dx * dx + dy * dy <= r2) {
      mx += particles_[j].weight * x_[j];
      my += particles_[j].weight * y_[j];
      mw += particles_[j].weight;
    }
  }
  e.easting = mx / mw;
  e.northing = my / mw;
  double var = 0.0, near = 0.0;
  const double c2 = config_.confidence_radius_m * config_.confidence_radius_m;
  for (size_t j = 0; j < n; ++j) {
    const double dx = x_[j] - e.easting, dy = y_[j] - e.northing;
    const double d2 = dx * dx + dy * dy;
    if (d2 <= r2) var += particles_[j].weight * d2;
    if (d2 <= c2) near += particles_[j].weight;
  }
  e.stddev_m = std::sqrt(var / mw);
  // near is a share of the whole posterior (the particles' and the off-map hypothesis's);
  // given the map, a share of the particles' alone.
  const double given = config_.confidence_given_on_map ? near / std::max(1e-12, 1.0 - null_weight_) : near;
  e.raw_confidence = std::min(1.0, given);
  e.confidence = calibrate(config_.calibration, e.raw_confidence);
  e.off_map = null_weight_;
  const Particle& p = particles_[best];
  e.entry = track_.entryAt(p.run, p.arc);
  const float yaw = track_.map().heading[e.entry];
  e.heading_valid = std::isfinite(yaw);
  e.heading = e.heading_valid ? yaw : 0.0;
  e.status = statusOfConfidence(config_, e.confidence);
  return e;
}

void PlaceFilter::entriesNear(double radius_m, std::vector<uint32_t>* out) const {
  out->clear();
  // Merge the particles' [arc - r, arc + r] intervals per run, then collect each merged
  // interval's entries once: O(particles log particles + entries found).
  places_.clear();
  for (const Particle& p : particles_) places_.emplace_back(p.run, p.arc);
  std::sort(places_.begin(), places_.end());
  for (size_t i = 0; i < places_.size();) {
    const int run = places_[i].first;
    const double lo = places_[i].second - radius_m;
    double hi = places_[i].second + radius_m;
    size_t j = i + 1;
    while (j < places_.size() && places_[j].first == run && places_[j].second - radius_m <= hi) {
      hi = std::max(hi, places_[j].second + radius_m);
      ++j;
    }
    track_.entriesBetween(run, lo, hi, out);
    i = j;
  }
  std::sort(out->begin(), out->end());
}

double PlaceFilter::massNear(double easting, double northing, double radius_m) const {
  double mass = 0.0;
  const double r2 = radius_m * radius_m;
  for (size_t j = 0; j < x_.size() && j < particles_.size(); ++j) {
    const double dx = x_[j] - easting, dy = y_[j] - northing;
    if (dx * dx + dy * dy <= r2) mass += particles_[j].weight;
  }
  return mass;
}

}  // namespace edenet
