#include "edenet_localization/io/track.hpp"

#include <algorithm>
#include <cmath>

namespace edenet::io {

TracePosition interpolateTrack(const std::vector<TrackPoint>& track, double key) {
  TracePosition out;
  if (track.empty() || !(key >= track.front().key) || !(key <= track.back().key)) return out;
  const auto hi = std::lower_bound(track.begin(), track.end(), key,
                                   [](const TrackPoint& p, double k) { return p.key < k; });
  const TrackPoint& b = *hi;
  const TrackPoint& a = hi == track.begin() ? b : *(hi - 1);
  const double span = b.key - a.key;
  const double w = span > 0.0 ? (key - a.key) / span : 0.0;
  out.valid = true;
  out.x = a.xyz[0] + w * (b.xyz[0] - a.xyz[0]);
  out.y = a.xyz[1] + w * (b.xyz[1] - a.xyz[1]);
  out.z = a.xyz[2] + w * (b.xyz[2] - a.xyz[2]);
  out.fix_status = std::min(a.fix_status, b.fix_status);  // the weaker of the two fixes
  return out;
}

std::vector<double> pathLength(const std::vector<std::array<double, 3>>& points) {
  std::vector<double> s(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i)
    s[i] = s[i - 1] + std::hypot(points[i][0] - points[i - 1][0], points[i][1] - points[i - 1][1]);
  return s;
}

void fillHeadings(PositionKind kind, std::vector<TracePosition>* positions) {
  std::vector<TracePosition>& p = *positions;
  constexpr double kDegToM = 111319.49;  // metres per degree of latitude (WGS84 mean)
  for (size_t i = 0; i < p.size(); ++i) {
    if (!p[i].valid || std::isfinite(p[i].yaw)) continue;  // keep a heading the source gave
    size_t a = i, b = i;
    if (i > 0 && p[i - 1].valid) a = i - 1;
    if (i + 1 < p.size() && p[i + 1].valid) b = i + 1;
    double east = p[b].x - p[a].x, north = p[b].y - p[a].y;
    if (kind == PositionKind::kGeodetic) {
      north = (p[b].x - p[a].x) * kDegToM;
      east = (p[b].y - p[a].y) * kDegToM * std::cos(p[i].x * M_PI / 180.0);
    }
    if (std::hypot(east, north) > 1e-9) p[i].yaw = std::atan2(north, east);
  }
}

}  // namespace edenet::io
