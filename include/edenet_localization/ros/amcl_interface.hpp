// What a team used to amcl expects of a localizer, as pure conversions (no publishers, no
// state): the initial pose rviz's "2D Pose Estimate" publishes, checked and reduced to
// what the place filter takes, and the particle cloud and map entries as PoseArrays.
#pragma once

#include <string>
#include <vector>

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>

#include "edenet_localization/localize/map_track.hpp"
#include "edenet_localization/localize/place_filter.hpp"

namespace edenet::node {

struct InitialPose {
  double stamp = 0.0;
  double easting = 0.0, northing = 0.0;
  double yaw = 0.0;      ///< ENU heading of the vehicle; NaN when the orientation is not a rotation
  double sigma_m = 0.0;  ///< the larger of the x/y standard deviations
};

/// Empty when `msg` is usable and *out filled; otherwise why not: a frame other than
/// `map_frame` (the filter's places are UTM positions, and there is no tf lookup here), or
/// a non-finite position or a non-finite or negative x/y variance.
std::string fromMsg(const geometry_msgs::PoseWithCovarianceStamped& msg, const std::string& map_frame,
                    InitialPose* out);

/// The filter's hypotheses, one pose each (heading of travel along its run), in `frame`.
geometry_msgs::PoseArrayPtr toParticleCloud(const std::vector<edenet::PlaceFilter::ParticlePose>& particles,
                                            const std::string& frame, double stamp);

/// Every k-th map entry, k the smallest that keeps at most `max_poses` (rviz draws a
/// PoseArray of a few 10k arrows smoothly, not millions), headed along its run.
geometry_msgs::PoseArrayPtr toMapEntries(const edenet::MapTrack& track, const std::string& frame,
                                         size_t max_poses);

}  // namespace edenet::node
