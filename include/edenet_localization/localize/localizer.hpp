// The online localizer, ROS-free: sweep -> scan core (validation, preprocessing, rolling
// window) -> EDENet incremental descriptors (one per depth shift) -> map search
// (prior-bounded while tracking, whole map when lost and every search_global_interval-th
// update) -> place filter -> estimate. The nodelet/node (ros/localizer_ros) and the
// offline replay (localize_bag) both drive this class, so a bag replayed offline and live
// give the same answers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "edenet_localization/core/mounting.hpp"
#include "edenet_localization/core/scan_pipeline.hpp"
#include "edenet_localization/localize/localizer_config.hpp"
#include "edenet_localization/localize/map_track.hpp"
#include "edenet_localization/localize/place_filter.hpp"
#include "edenet_localization/map/descriptor_index.hpp"
#include "edenet_localization/map/descriptor_map.hpp"
#include "edenet_localization/model/place_describer.hpp"
#include "edenet_localization/model/weights_file.hpp"

namespace edenet {

/// The weights and the map, read and checked against each other and the configuration.
struct LocalizerModel {
  WeightsFile weights;
  DescriptorMap map;
};
/// Throws std::runtime_error naming the file and the mismatch (other weights, other
/// preprocessing, window length or spacing, descriptor size).
LocalizerModel loadLocalizerModel(const LocalizerConfig& config);

struct LocalizerCandidate {
  uint32_t entry = 0;
  float distance = 0.0f;  ///< descriptor distance to the query
  float score = 0.0f;     ///< filter's posterior mass near the entry
};

struct LocalizerOutput {
  double stamp = 0.0;                      ///< newest sweep of the window
  FilterEstimate estimate;                 ///< of the vehicle (base frame), see setMounting()
  float descriptor_distance = 0.0f;        ///< query to the estimate's map entry
  ConfidenceFeatures confidence_features;  ///< what estimate.confidence was computed from
  bool global_search = false;              ///< this update searched the whole map
  std::vector<LocalizerCandidate> candidates;  ///< top-k retrievals, best first
};

class Localizer {
 public:
  /// Takes the map; throws std::invalid_argument / WeightsFileError on a bad combination.
  Localizer(const LocalizerConfig& config, const WeightsFile& weights, DescriptorMap map);

  /// Pushes one sweep (`distance_m`: travelled distance at its stamp, needed in distance
  /// mode). When the window produced a new estimate, fills *out and sets *produced.
  PushResult push(const Sweep& sweep, double distance_m, LocalizerOutput* out, bool* produced);
  /// A GPS fix (already in the map's UTM zone) used as a weak prior by the following
  /// updates while it is younger than gps_prior.max_age_s; ignored unless enabled.
  void setGpsFix(double stamp, double easting, double northing, double sigma_m);
  /// Empties the window and forgets every hypothesis (the vehicle was moved).
  void reset();
  /// Forgets the hypotheses but keeps the window (amcl's global localization): the next
  /// update searches the whole map and the filter starts again from its retrievals.
  void globalLocalization();
  /// An operator's initial pose of the vehicle in the map's UTM zone (amcl's /initialpose),
  /// `yaw` its heading (NaN: not given; the array's place is then known to the mounting's
  /// offset only, which widens sigma_m): the filter is seeded on the map's runs around the
  /// array's place (PlaceFilter::seedAround) with sigma_m, at least kMinInitialPoseSigmaM. `distance_m` is the travelled distance when the vehicle was
  /// there (NaN: unknown), so the next update moves the seed by what was driven since.
  /// The window is kept, and the search stays near the seed until the next global one.
  /// A seed within cluster_radius_m (after the mounting's widening) vouches for its place
  /// as a long drive would: the confidence model counts it as held over kHeldCapM, until
  /// the estimate leaves it; a looser one is only where the search starts.
  /// Empty when applied; otherwise why not, and nothing changed.
  std::string setInitialPose(double easting, double northing, double yaw, double sigma_m, double distance_m);
  /// A click is no better than a metre, and a tighter seed would leave the evidence no
  /// room to correct it (the filter's clusters are 3 m).
  static constexpr double kMinInitialPoseSigmaM = 1.0;
  /// Where the filter's hypotheses put the vehicle (for display).
  void particlePoses(std::vector<PlaceFilter::ParticlePose>* out) const;
  /// The array's mounting on the vehicle (identity until set). The map's entries and the
  /// filter's places are the array's; outputs, particles and the initial pose are the
  /// vehicle's: converted here, the one place that knows both.
  void setMounting(const Mounting& mounting) { mounting_ = mounting; }
  const Mounting& mounting() const { return mounting_; }

  const DescriptorMap& map() const { return map_; }
  const MapTrack& track() const { return track_; }
  const ScanPipeline& pipeline() const { return pipeline_; }
  const LocalizerConfig& config() const { return config_; }
  uint64_t globalSearches() const { return global_searches_; }
  /// The last update's query descriptor of view `shift`: search.depth_shifts_ns in order,
  /// then search.channel_shifts.
  const float* descriptor(size_t shift) const { return &descriptors_[shift * static_cast<size_t>(map_.dim)]; }

 private:
  /// k-NN of the window's descriptors (one per depth shift): each entry at the closest.
  void search(LocalizerOutput* out);
  void toBaseFrame(FilterEstimate* estimate) const;
  /// The published confidence (confidence model over the filter's, the match history and
  /// the held travel) and status: TRACKING only once the winner has held over
  /// verify_length_m. `moved`: the travel since the last update (distance mode: odometry;
  /// time mode: the window's new fraction).
  void judge(double moved, LocalizerOutput* out);
  void forgetWinner() {
    held_.reset();
    // A match no better than the off-map hypothesis's until the drive shows otherwise.
    matches_.reset(config_.filter.null_distance, config_.filter.null_distance > 0 ? config_.filter.match_prior_m : 0.0);
    gaps_.reset();  // from the first update's (a prior of 0, no better than elsewhere, measured no better)
  }
  void resetEngines();

  LocalizerConfig config_;
  DescriptorMap map_;
  std::shared_ptr<const DescriptorIndex> index_;
  MapTrack track_;
  PlaceFilter filter_;
  // One view per depth shift (search.depth_shifts_ns), then per channel shift
  // (search.channel_shifts); descriptors_ holds their descriptors, views x dim.
  PlaceDescriber describer_;
  ScanPipeline pipeline_;

  std::vector<float> descriptors_;
  std::vector<Neighbor> neighbors_, shift_neighbors_;
  std::vector<uint32_t> near_;
  std::vector<uint32_t> gap_sample_;  // filter.gap_sample_entries entries spread over the map
  double distance_at_update_ = 0.0;  // travelled distance of the last filter update
  bool have_update_distance_ = false;
  bool have_fix_ = false;
  double fix_stamp_ = 0.0, fix_easting_ = 0.0, fix_northing_ = 0.0, fix_sigma_ = 0.0;
  FilterStatus last_status_ = FilterStatus::kInitializing;  // of the previous update
  Mounting mounting_;
  HeldTravel held_;  // the travel over which the filter's winning place has held
  MatchMemory matches_;  // the estimates' match distances since the winner was last forgotten
  MatchMemory gaps_;     // the alternatives' distances less the estimates' (ConfidenceFeatures::match_gap)
  /// The match gap's alternative for an estimate at (x, y): the best retrieval, or the best
  /// of gap_sample_, more than null_alternative_radius_m away (NaN: none that far).
  double gapAlternative(double x, double y) const;
  uint64_t global_searches_ = 0, since_global_ = 0;
};

}  // namespace edenet
