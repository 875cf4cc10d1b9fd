#include "edenet_localization/geo/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace edenet::geo {

Polyline::Polyline(const std::vector<Point2>& vertices) {
  for (const Point2& p : vertices) {
    if (!v_.empty() && std::hypot(p.x - v_.back().x, p.y - v_.back().y) < 1e-9) continue;
    s_.push_back(v_.empty() ? 0.0 : s_.back() + std::hypot(p.x - v_.back().x, p.y - v_.back().y));
    v_.push_back(p);
  }
  if (v_.size() < 2) throw std::invalid_argument("Polyline needs at least two distinct vertices");
}

size_t Polyline::segmentAt(double s) const {
  // Index i of the segment [v_i, v_i+1] holding s.
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  size_t i = it == s_.begin() ? 0 : static_cast<size_t>(it - s_.begin()) - 1;
  return std::min(i, v_.size() - 2);
}

LinePose Polyline::at(double s) const {
  s = std::clamp(s, 0.0, length());
  const size_t i = segmentAt(s);
  const double seg = s_[i + 1] - s_[i];
  const double tx = (v_[i + 1].x - v_[i].x) / seg, ty = (v_[i + 1].y - v_[i].y) / seg;
  const double u = s - s_[i];
  LinePose out;
  out.p = {v_[i].x + tx * u, v_[i].y + ty * u};
  out.tx = tx;
  out.ty = ty;
  out.heading = std::atan2(ty, tx);
  return out;
}

Point2 Polyline::toWorld(double s, double l) const {
  const LinePose lp = at(s);
  return {lp.p.x - lp.ty * l, lp.p.y + lp.tx * l};  // left normal = (-ty, tx)
}

void Polyline::project(const Point2& q, double* s_out, double* l_out) const {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < v_.size(); ++i) {
    const double seg = s_[i + 1] - s_[i];
    const double tx = (v_[i + 1].x - v_[i].x) / seg, ty = (v_[i + 1].y - v_[i].y) / seg;
    const double dx = q.x - v_[i].x, dy = q.y - v_[i].y;
    const double u = std::clamp(dx * tx + dy * ty, 0.0, seg);
    const double ex = dx - tx * u, ey = dy - ty * u;
    const double d2 = ex * ex + ey * ey;
    if (d2 < best) {
      best = d2;
      *s_out = s_[i] + u;
      *l_out = -ty * dx + tx * dy;  // signed distance to the segment's line, left positive
    }
  }
}

}  // namespace edenet::geo
