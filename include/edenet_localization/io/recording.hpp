// What every importer returns: the sweeps of one recording plus, where the source has
// them, one position per sweep, and the header facts worth keeping.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "edenet_localization/core/sweep.hpp"

namespace edenet::io {

/// How TracePosition::x/y/z are to be read.
enum class PositionKind {
  kNone,       ///< the source has no positions
  kGeodetic,   ///< x = latitude deg, y = longitude deg, z = altitude m (WGS84)
  kProjected,  ///< x = easting m, y = northing m, z = elevation m in the CRS `crs` names
  kLocal,      ///< metric local frame (x forward along the line, or a total-station frame)
};

const char* positionKindName(PositionKind kind);

/// NavSatFix-style fix status (sensor_msgs/NavSatStatus values) for geodetic positions.
constexpr int kFixNone = -1, kFixPlain = 0, kFixSbas = 1, kFixGbas = 2;

struct TracePosition {
  bool valid = false;  ///< false where the source gives nothing for this trace (no extrapolation)
  double x = 0.0, y = 0.0, z = 0.0;
  double yaw = std::nan("");  ///< rad, ENU, where known (NaN otherwise)
  int fix_status = kFixPlain;
};

/// Travelled distance from a wheel odometer, at its own stamps (same clock as the sweeps).
struct OdometrySample {
  double stamp = 0.0;
  double distance_m = 0.0;
};

struct GprRecording {
  std::vector<edenet::Sweep> sweeps;
  PositionKind position_kind = PositionKind::kNone;
  std::vector<TracePosition> positions;  ///< empty, or one per sweep
  std::string crs;                       ///< "WGS84", "UTM", "EPSG:2056", "local", ...
  std::map<std::string, std::string> metadata;  ///< format, antenna, header facts (text)
  std::vector<OdometrySample> odometry;          ///< CMU-GPR we_odom.csv, ImpulseRadar wheel; empty elsewhere
  /// Distance of each trace along its line (m) as the file states it (DT1 trace header,
  /// DZT scans/m, ImpulseRadar / MALA distance interval); empty when the file has none.
  /// Positions tables keyed by distance and the line geometry place traces by it.
  std::vector<double> along_m;

  size_t validPositions() const;
};

/// Throws ImportError(source, ...) unless the recording is self-consistent: every sweep
/// passes validateSweep, stamps strictly increase, positions are empty or one per sweep
/// and finite where valid, along_m empty or one finite value per sweep. Importers call it last, so no reader returns a half-good result.
void checkRecording(const GprRecording& rec, const std::string& source);

/// Odometry made from the positions: the travelled distance along the valid metric
/// positions (projected or local, in x/y), one sample per positioned trace. For survey lines
/// without an odometer (a survey wheel triggered the traces, or a total station tracked
/// them), so that the localizer's distance resampling can run. Throws ImportError naming
/// `source` when the recording has odometry already, or fewer than two metric positions.
void odometryFromPositions(GprRecording* rec, const std::string& source);

}  // namespace edenet::io
