// A survey bag checked once, before anything is built from it (as cartographer's
// rosbag_validate does): every topic the builder reads is scanned in one pass and each
// kind of problem is counted with the stamp of its first occurrence. Fatal problems are
// the ones that would make the map wrong or empty (no scans, no usable pose source, a
// change of channel count mid-run, a wrong message type, sweeps of another array than
// the weights expect); the rest are summarised, because the builder copes with them
// (the scan core resets its window, sweeps without a pose are left out).
#pragma once

#include <string>
#include <vector>

#include "edenet_localization/offline/survey_bag.hpp"

namespace edenet::offline {

struct ValidationOptions {
  double max_scan_gap_s = 0.5;  ///< a longer silence between sweeps is a time gap
  double max_fix_gap_s = 1.0;   ///< a longer gap between usable fixes is a GPS outage
  double max_pose_gap_s = 1.0;  ///< a longer gap between poses leaves sweeps unposed (SurveyBag::poseAt)
  int expected_channels = 0;    ///< > 0: sweeps of another channel count are fatal
  bool need_odometry = false;   ///< distance resampling: a bag without odometry is fatal
};

struct Finding {
  std::string kind;      ///< e.g. "scan time gap"
  bool fatal = false;
  size_t count = 0;
  double first_stamp = 0.0;  ///< stamp of the first occurrence (s); 0 when not tied to a time
  std::string detail;        ///< e.g. "11 -> 8 channels", "longest 2.00 s"
};

struct BagReport {
  std::string path;
  size_t scans = 0, odometry = 0, poses = 0, fixes = 0, usable_fixes = 0;
  double first_scan = 0.0, last_scan = 0.0;  ///< stamps (s)
  std::string pose_source;                   ///< what SurveyBag will take poses from
  std::vector<Finding> findings;

  bool fatal() const;
  /// The finding of `kind`, or null.
  const Finding* find(const std::string& kind) const;
  /// "bag X: <kind> at t = ... (<detail>)" for the first fatal finding; empty if none.
  std::string firstFatal() const;
  /// Multi-line summary: counts per topic, then one line per finding.
  std::string text() const;
};

/// Scans `path` once over the scan, odometry, pose and fix topics of `topics`. Throws
/// SurveyBagError only when the bag cannot be opened or read at all.
BagReport validateBag(const std::string& path, const SurveyTopics& topics, const ValidationOptions& options);

}  // namespace edenet::offline
