// NMEA GGA sentences and the GSSI .DZG file that pairs them with scan numbers.
#pragma once

#include <string>
#include <vector>

#include "edenet_localization/io/track.hpp"

namespace edenet::io {

struct GgaFix {
  double utc_seconds_of_day = 0.0;
  double latitude_deg = 0.0, longitude_deg = 0.0;
  double altitude_m = 0.0;  ///< NaN when the sentence leaves it empty
  int quality = 0;          ///< GGA fix quality (0 invalid, 1 GPS, 2 DGPS, 4/5 RTK)
};

/// Parses one "$..GGA,..." sentence, checking the checksum when one is given. Throws
/// ImportError(file, "line N ...", ...) on a malformed field.
GgaFix parseGga(const std::string& sentence, const std::string& file, int line);

/// GGA quality -> sensor_msgs/NavSatStatus status.
int fixStatusFromGgaQuality(int quality);

/// Fixes of a .DZG file keyed by the scan number of the "$GSSIS,<scan>,..." line before
/// each GGA; xyz = lat, lon, alt. Scan numbers must strictly increase.
std::vector<TrackPoint> readDzg(const std::string& path);

}  // namespace edenet::io
