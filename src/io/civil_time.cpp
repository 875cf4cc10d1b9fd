#include "edenet_localization/io/civil_time.hpp"

namespace edenet::io {

bool civilToEpoch(int y, int m, int d, int hh, int mm, double ss, double* out) {
  if (y < 1970 || y > 2100 || m < 1 || m > 12 || d < 1 || d > 31 || hh < 0 || hh > 23 || mm < 0 ||
      mm > 59 || !(ss >= 0.0 && ss < 61.0))
    return false;
  // days_from_civil (H. Hinnant): exact for the proleptic Gregorian calendar.
  y -= m <= 2;
  const int era = y / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const long days = static_cast<long>(era) * 146097 + doe - 719468;
  *out = days * 86400.0 + hh * 3600.0 + mm * 60.0 + ss;
  return true;
}

}  // namespace edenet::io
