#include "edenet_localization/io/nmea.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/text_table.hpp"

namespace edenet::io {

namespace {
std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out(1);
  for (char ch : s) {
    if (ch == ',') out.emplace_back();
    else out.back() += ch;
  }
  return out;
}

// ddmm.mmmm (or dddmm.mmmm) -> degrees, signed by the hemisphere letter.
double nmeaDegrees(const std::string& value, const std::string& hemi, const std::string& file, const std::string& field,
                   char positive, char negative) {
  const double v = parseNumber(value, file, field);
  const double deg = std::floor(v / 100.0);
  const double minutes = v - deg * 100.0;
  if (v < 0.0 || minutes >= 60.0) throw ImportError(file, field, "'" + value + "' is not ddmm.mmmm");
  if (hemi.size() != 1 || (hemi[0] != positive && hemi[0] != negative))
    throw ImportError(file, field + " hemisphere", "'" + hemi + "' is not " + positive + " or " + negative);
  return (hemi[0] == negative ? -1.0 : 1.0) * (deg + minutes / 60.0);
}
}  // namespace

GgaFix parseGga(const std::string& raw, const std::string& file, int line) {
  const std::string where = "line " + std::to_string(line) + " GGA";
  std::string s = raw;
  while (!s.empty() && (s.back() == '\r' || s.back() == '\n' || s.back() == ' ')) s.pop_back();
  const size_t star = s.find('*');
  if (star != std::string::npos) {
    unsigned sum = 0;
    for (size_t k = 1; k < star; ++k) sum ^= static_cast<unsigned char>(s[k]);
    unsigned given = 0;
    if (s.size() != star + 3 || std::sscanf(s.c_str() + star + 1, "%2x", &given) != 1 || given != sum)
      throw ImportError(file, where + " checksum", "does not match the sentence");
    s.resize(star);
  }
  const std::vector<std::string> f = splitCommas(s);
  if (f.size() < 10) throw ImportError(file, where, "has " + std::to_string(f.size()) + " fields, needs at least 10");
  GgaFix fix;
  const double hms = parseNumber(f[1], file, where + " time");
  const double hh = std::floor(hms / 10000.0), mm = std::floor((hms - hh * 10000.0) / 100.0);
  const double ss = hms - hh * 10000.0 - mm * 100.0;
  if (hh > 23 || mm > 59 || ss >= 61.0 || hms < 0) throw ImportError(file, where + " time", "'" + f[1] + "' is not hhmmss");
  fix.utc_seconds_of_day = hh * 3600.0 + mm * 60.0 + ss;
  fix.latitude_deg = nmeaDegrees(f[2], f[3], file, where + " latitude", 'N', 'S');
  fix.longitude_deg = nmeaDegrees(f[4], f[5], file, where + " longitude", 'E', 'W');
  if (std::fabs(fix.latitude_deg) > 90.0 || std::fabs(fix.longitude_deg) > 180.0)
    throw ImportError(file, where, "latitude/longitude out of range");
  const double quality = f[6].empty() ? 0.0 : parseNumber(f[6], file, where + " quality");
  if (!(quality >= 0.0 && quality <= 9.0) || quality != std::floor(quality))
    throw ImportError(file, where + " quality", "'" + f[6] + "' is not a digit 0-9");
  fix.quality = static_cast<int>(quality);
  fix.altitude_m = f[9].empty() ? std::nan("") : parseNumber(f[9], file, where + " altitude");
  return fix;
}

int fixStatusFromGgaQuality(int quality) {
  switch (quality) {
    case 0: return kFixNone;
    case 2: return kFixSbas;   // differential
    case 4: case 5: return kFixGbas;  // RTK fixed / float
    default: return kFixPlain;
  }
}

std::vector<TrackPoint> readDzg(const std::string& path) {
  std::istringstream in(loadText(path));
  std::vector<TrackPoint> track;
  std::string line;
  int number = 0;
  double scan = std::nan("");
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("$GSSIS", 0) == 0) {
      const std::vector<std::string> f = splitCommas(line);
      if (f.size() < 2) throw ImportError(path, "line " + std::to_string(number) + " GSSIS", "has no scan number");
      scan = parseNumber(f[1], path, "line " + std::to_string(number) + " GSSIS scan");
    } else if (line.size() > 6 && line[0] == '$' && line.compare(3, 3, "GGA") == 0) {
      if (std::isnan(scan)) throw ImportError(path, "line " + std::to_string(number), "GGA without a $GSSIS scan line before it");
      const GgaFix fix = parseGga(line, path, number);
      if (!track.empty() && !(scan > track.back().key))
        throw ImportError(path, "line " + std::to_string(number), "scan numbers do not increase");
      TrackPoint p;
      p.key = scan;
      p.xyz = {fix.latitude_deg, fix.longitude_deg, fix.altitude_m};
      p.fix_status = fixStatusFromGgaQuality(fix.quality);
      track.push_back(p);
      scan = std::nan("");  // each GGA needs its own scan line
    }
  }
  return track;
}

}  // namespace edenet::io
