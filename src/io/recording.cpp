#include "edenet_localization/io/recording.hpp"

#include <cmath>

#include "edenet_localization/io/import_error.hpp"

namespace edenet::io {

const char* positionKindName(PositionKind kind) {
  switch (kind) {
    case PositionKind::kNone: return "none";
    case PositionKind::kGeodetic: return "geodetic";
    case PositionKind::kProjected: return "projected";
    case PositionKind::kLocal: return "local";
  }
  return "unknown";
}

size_t GprRecording::validPositions() const {
  size_t n = 0;
  for (const TracePosition& p : positions) n += p.valid ? 1 : 0;
  return n;
}

void checkRecording(const GprRecording& rec, const std::string& source) {
  if (rec.sweeps.empty()) throw ImportError(source, "traces", "the file holds no complete trace");
  for (size_t i = 0; i < rec.sweeps.size(); ++i) {
    const SweepCheck check = validateSweep(rec.sweeps[i]);
    if (!check.ok()) throw ImportError(source, "trace " + std::to_string(i), check.message);
    if (i > 0 && !(rec.sweeps[i].stamp > rec.sweeps[i - 1].stamp))
      throw ImportError(source, "trace " + std::to_string(i) + " stamp",
                        "not after the previous trace's (" + std::to_string(rec.sweeps[i].stamp) + " <= " +
                            std::to_string(rec.sweeps[i - 1].stamp) + ")");
  }
  // ros::Time holds uint32 seconds: a recording that cannot become a bag is refused here.
  if (!(rec.sweeps.front().stamp >= 1e-3))
    throw ImportError(source, "trace 0 stamp", "must be positive (rosbag refuses time 0)");
  if (!(rec.sweeps.back().stamp < 4294967295.0))
    throw ImportError(source, "last stamp", "past 2106 (out of ros::Time range): check the trace rate");
  if (!rec.positions.empty() && rec.positions.size() != rec.sweeps.size())
    throw ImportError(source, "positions", std::to_string(rec.positions.size()) + " positions for " +
                                               std::to_string(rec.sweeps.size()) + " traces");
  if (!rec.along_m.empty() && rec.along_m.size() != rec.sweeps.size())
    throw ImportError(source, "along-line distances", std::to_string(rec.along_m.size()) + " for " +
                                                          std::to_string(rec.sweeps.size()) + " traces");
  for (size_t i = 0; i < rec.along_m.size(); ++i)
    if (!std::isfinite(rec.along_m[i])) throw ImportError(source, "trace " + std::to_string(i) + " distance", "not finite");
  if (!rec.positions.empty() && rec.position_kind == PositionKind::kNone)
    throw ImportError(source, "positions", "present but of kind none");
  for (size_t i = 0; i < rec.positions.size(); ++i) {
    const TracePosition& p = rec.positions[i];
    // A geodetic fix may lack altitude (NaN, as sensor_msgs/NavSatFix allows); nothing else may.
    const bool z_ok = std::isfinite(p.z) || (std::isnan(p.z) && rec.position_kind == PositionKind::kGeodetic);
    if (p.valid && !(std::isfinite(p.x) && std::isfinite(p.y) && z_ok))
      throw ImportError(source, "position " + std::to_string(i), "not finite");
    if (p.valid && rec.position_kind == PositionKind::kGeodetic && (std::fabs(p.x) > 90.0 || std::fabs(p.y) > 180.0))
      throw ImportError(source, "position " + std::to_string(i), "latitude/longitude out of range");
  }
}

void odometryFromPositions(GprRecording* rec, const std::string& source) {
  if (!rec->odometry.empty()) throw ImportError(source, "odometry", "the recording has its own already");
  if (rec->position_kind != PositionKind::kProjected && rec->position_kind != PositionKind::kLocal)
    throw ImportError(source, "positions",
                      std::string("odometry needs metric (projected or local) positions, these are ") +
                          positionKindName(rec->position_kind));
  std::vector<OdometrySample> odometry;
  double distance = 0.0;
  const TracePosition* last = nullptr;
  for (size_t i = 0; i < rec->positions.size(); ++i) {
    const TracePosition& p = rec->positions[i];
    if (!p.valid) continue;
    if (last) distance += std::hypot(p.x - last->x, p.y - last->y);
    odometry.push_back({rec->sweeps[i].stamp, distance});
    last = &p;
  }
  if (odometry.size() < 2)
    throw ImportError(source, "positions", "odometry needs at least two valid positions, found " +
                                               std::to_string(odometry.size()));
  rec->odometry = std::move(odometry);
  rec->metadata["odometry_source"] = "distance along the positions";
}

}  // namespace edenet::io
