// Temporal consistency over single-window retrievals: a particle filter whose particles
// live ON the map's trajectories (a run and an arc length along it), moved by the
// travelled distance and weighed by how well the query descriptor matches the map entry
// under each particle.
//
// Why this shape: the vehicle can only be where the map was recorded, so a hypothesis
// is one number along a known road, not a free 2-D pose; motion is then exact up to the
// odometry's scale error. Retrievals are noisy and consecutive windows overlap almost
// completely, so (1) the likelihood has a floor (a match worse than outlier_distance is
// "no information", which caps what one wrong window can do) and (2) a few particles are
// re-seeded every update at the global retrievals, so a kidnapped vehicle is found again
// as soon as consistent evidence accumulates somewhere else. (3) One more hypothesis,
// "off the map" (a lane or road the map never drove), competes with the particles: its
// likelihood is that of a match at null_distance, so the posterior only concentrates on a
// place whose matches are consistently better than that; otherwise the confidence falls
// and the filter says it is lost instead of confidently tracking the least-bad place.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "edenet_localization/localize/confidence_model.hpp"
#include "edenet_localization/localize/disc_mass.hpp"
#include "edenet_localization/localize/map_track.hpp"
#include "edenet_localization/map/descriptor_index.hpp"

namespace edenet {

/// Parses "raw:calibrated raw:calibrated ..." (what filter_confidence_calibration holds).
/// Throws std::invalid_argument naming the fault.
std::vector<std::pair<double, double>> parseCalibration(const std::string& text);

/// The default weights' calibration, fitted by scripts/calibrate_confidence.py on their
/// replays of validation worlds 301-302 (docs/localizer.md).
constexpr char kDefaultConfidenceCalibration[] =
    "0.030:0.035 0.083:0.170 0.189:0.384 0.353:0.536 0.527:0.690 0.647:0.785 0.726:0.801 0.776:0.814 "
    "0.815:0.903 0.845:0.938 0.869:0.947 0.901:0.995";

/// The default weights' confidence model (confidence_model.hpp), fitted by
/// scripts/fit_confidence_model.py --false-weight 3 on their replays of validation worlds
/// 301-316 with the knots above (docs/localizer.md, "Sixteen validation worlds").
constexpr char kDefaultConfidenceModel[] = "2.3702 0.6428 -10.1267 2.8006 7.6313";

struct FilterConfig {
  int particles = 400;
  double likelihood_sigma = 0.34;     ///< descriptor-distance scale of a match (the default weights')
  double outlier_distance = 1.03;     ///< matches worse than this all count the same
  double evidence_length_m = 1.0;     ///< travel that makes one independent observation
  double null_distance = 0.49;        ///< off-map hypothesis: likelihood of a match this far; 0 = none
  /// The off-map hypothesis' distance is (1 - w) null_distance + w d_alt, d_alt the best
  /// retrieval more than null_alternative_radius_m from the leading place (or the k-th
  /// retrieval's when all are near it): a place must match better than the ground
  /// elsewhere does, not only better than a fixed distance. 0: the fixed distance alone.
  double null_alternative_weight = 0.5;
  double null_alternative_radius_m = 10.0;
  double null_transition = 0.05;      ///< per observation: chance of driving onto / off the map
  double motion_noise = 0.05;         ///< 1-sigma odometry scale error (fraction of distance)
  double motion_noise_floor_m = 0.02; ///< 1-sigma diffusion per prediction
  double injection_fraction = 0.05;   ///< particles re-seeded at the retrievals per update
  double injection_weight = 0.1;      ///< their weight, relative to the mean weight
  double cluster_radius_m = 3.0;      ///< particles this close form one place
  double confidence_radius_m = 2.0;   ///< confidence = posterior mass this close to the estimate
  /// The raw confidence as a share of the particles' mass (the off-map hypothesis's share
  /// left out): the confidence given that the vehicle is on the map. For a sensor whose
  /// off-map weight absorbs much of the posterior on mapped ground (real grids).
  bool confidence_given_on_map = false;
  /// Raw confidence -> calibrated (piecewise linear through (0, 0) and these knots,
  /// flat after the last; scripts/calibrate_confidence.py fits them). Empty: raw.
  std::vector<std::pair<double, double>> calibration = parseCalibration(kDefaultConfidenceCalibration);
  /// The calibrated confidence with the match history and the held travel -> the published
  /// one (the Localizer applies it; empty: the calibrated confidence as it is).
  std::vector<double> confidence_model = parseConfidenceModel(kDefaultConfidenceModel);
  /// The model's match history starts from null_distance worth this much travel (Localizer):
  /// one good window is no evidence. 0: from the first window's match.
  double match_prior_m = 10.0;
  double tracking_confidence = 0.6;   ///< at or above: TRACKING
  double lost_confidence = 0.3;       ///< below: LOST (between: RELOCALIZING)
  /// TRACKING only once the winning place has held, moving as the odometry says, over this
  /// much travel (Localizer): one window's match cannot tell a place from its look-alikes.
  double verify_length_m = 3.0;
  /// A place holds while, over this much travel, the estimate moved as far as the odometry
  /// (within cluster_radius_m; Localizer, HeldTravel): a slow slip to a look-alike breaks
  /// it as a jump does. 0: only jumps break it.
  double hold_baseline_m = 10.0;
  /// The match gap's alternative (Localizer, ConfidenceFeatures::match_gap): 0 = the best
  /// retrieval more than null_alternative_radius_m from the estimate; N > 0 = the best of a
  /// fixed sample of N map entries spread over the map (every size/N-th, all of a smaller
  /// map) that far from it. The retrievals' best comes from the whole map, so it improves as
  /// the map grows and the same drive reads less confident on a bigger map; the best of N
  /// entries does not depend on the map's size (docs/localizer.md, "Map size").
  int gap_sample_entries = 0;
  unsigned seed = 1;

  /// Empty when valid, otherwise "name = value: what is allowed".
  std::string validate() const;
};

/// The calibrated confidence of `raw` under `knots`.
double calibrate(const std::vector<std::pair<double, double>>& knots, double raw);

enum class FilterStatus { kInitializing, kLost, kRelocalizing, kTracking };
const char* filterStatusName(FilterStatus status);
/// TRACKING at or above tracking_confidence, LOST below lost_confidence, RELOCALIZING between.
FilterStatus statusOfConfidence(const FilterConfig& config, double confidence);

/// The descriptor distance of the best of `retrieved` (best first, not empty) farther than
/// `radius_m` from (x, y): how well the ground matches away from that place. None so far
/// away: every retrieval is that place's, and the farthest of them is the best bound there
/// is. The off-map hypothesis (PlaceFilter) and the match gap (Localizer) both weigh it.
double alternativeDistance(const DescriptorMap& map, const std::vector<Neighbor>& retrieved, double x, double y,
                           double radius_m);

struct FilterEstimate {
  FilterStatus status = FilterStatus::kInitializing;
  double easting = 0.0, northing = 0.0;
  double heading = 0.0;           ///< ENU yaw of the map trajectory there (rad)
  bool heading_valid = false;
  double stddev_m = 0.0;          ///< spread of the winning cluster
  double confidence = 0.0;        ///< calibrated probability of being within confidence_radius_m
  double raw_confidence = 0.0;    ///< posterior mass within confidence_radius_m
  double off_map = 0.0;           ///< posterior probability of the off-map hypothesis
  uint32_t entry = 0;             ///< map entry nearest the estimate
};

class PlaceFilter {
 public:
  /// Borrows `track` (and its map). Throws std::invalid_argument on a bad config.
  PlaceFilter(const MapTrack& track, const FilterConfig& config);

  /// Forgets everything: the next update starts from the retrievals alone.
  void reset();
  /// Moves every hypothesis `distance_m` along its run (>= 0; odometry or a prior).
  void predict(double distance_m);
  /// Weighs the hypotheses by `query` (the window's descriptor) and re-seeds some at
  /// `retrieved` (k-NN results for the same query, best first). `evidence` in (0, 1]
  /// tempers the likelihood (L^evidence): consecutive windows overlap almost entirely, so
  /// each carries only a fraction of an independent observation (the localizer passes
  /// the distance moved over evidence_length_m).
  void update(const float* query, const std::vector<Neighbor>& retrieved, double evidence = 1.0) {
    update(query, 1, retrieved, evidence);
  }
  /// The same with `count` descriptors of one window (count x dim floats: the window at
  /// several depth shifts); a hypothesis' map entry is matched by the closest of them.
  void update(const float* queries, int count, const std::vector<Neighbor>& retrieved, double evidence);
  /// A weak absolute prior (e.g. a consumer GPS fix in the map's UTM zone): weighs each
  /// hypothesis by a Gaussian of `sigma_m` around (easting, northing), with a floor so a
  /// wrong fix cannot erase the true place, tempered by `evidence` like update(). Call
  /// before update() of the same window.
  void applyPrior(double easting, double northing, double sigma_m, double evidence);
  /// An outside guess of the place (an operator's initial pose): every hypothesis is
  /// replaced by map places within kSeedSigmas * sigma_m of (easting, northing), drawn
  /// with a Gaussian weight of their distance; the off-map hypothesis starts over as after
  /// reset(), so the evidence still decides. Empty when seeded; otherwise why not (a
  /// non-finite value, sigma <= 0, no map entry that close), and nothing changed. With a
  /// finite `yaw` (rad) the entries heading within 90 degrees of it (or without a heading)
  /// are seeded, if any is that close: on a map of both directions the pose says which way
  /// the vehicle drives.
  std::string seedAround(double easting, double northing, double sigma_m, double yaw = NAN);
  static constexpr double kSeedSigmas = 3.0;
  /// The current answer (computed on demand: O(particles^2)).
  FilterEstimate estimate() const;
  /// Map entries within `radius_m` along the runs of the particles' places (for a
  /// prior-bounded search), sorted, each once.
  void entriesNear(double radius_m, std::vector<uint32_t>* out) const;
  /// Posterior mass within `radius_m` of a position; uses the particle positions of the
  /// last estimate() call.
  double massNear(double easting, double northing, double radius_m) const;

  /// Where the hypotheses are, for display: position on their run, the heading of travel
  /// there and their weight (they sum to 1 - offMapProbability()). O(particles log entries).
  struct ParticlePose {
    double easting, northing, heading, weight;
  };
  void particlePoses(std::vector<ParticlePose>* out) const;

  bool initialized() const { return !particles_.empty(); }
  double offMapProbability() const { return null_weight_; }
  const FilterConfig& config() const { return config_; }

 private:
  struct Particle {
    int run;
    double arc;
    double weight;
  };
  double likelihood(const float* queries, int count, uint32_t entry, double evidence) const;
  double matchLikelihood(double squared_distance, double evidence) const;
  /// The off-map hypothesis' squared match distance for this update (FilterConfig).
  double nullSquaredDistance(const std::vector<Neighbor>& retrieved) const;
  void inject(const std::vector<Neighbor>& retrieved, double weight, size_t count);
  void normalize();
  void resampleIfDegenerate();

  const MapTrack& track_;
  FilterConfig config_;
  std::vector<Particle> particles_, resampled_;  // resampled_: scratch, no per-update allocation
  mutable std::vector<std::pair<int, double>> places_;  // scratch for entriesNear()
  mutable std::vector<double> x_, y_, weights_;  // scratch for estimate()
  mutable DiscMass disc_mass_;
  std::vector<uint32_t> particle_entries_, entries_;  // scratch for update(): each particle's, the distinct ones
  std::vector<double> entry_likelihoods_;            // per entries_
  std::mt19937 rng_;
  double null_weight_ = 0.5;  // off-map hypothesis; particles hold the rest of the mass
};

}  // namespace edenet
