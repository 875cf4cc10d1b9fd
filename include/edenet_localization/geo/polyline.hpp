// A 2-D polyline parameterised by arc length: the route's centre line in UTM metres.
// Route coordinates (s, l): s = arc length along the line, l = lateral offset to the
// left of the direction of travel (REP-103: y left).
#pragma once

#include <cstddef>
#include <vector>

namespace edenet::geo {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// A point on the line: position, unit tangent (direction of travel) and heading
/// (rad, counter-clockwise from +x = east).
struct LinePose {
  Point2 p;
  double tx = 1.0, ty = 0.0;
  double heading = 0.0;
};

class Polyline {
 public:
  Polyline() = default;
  /// Needs at least two vertices; consecutive duplicates are dropped.
  explicit Polyline(const std::vector<Point2>& vertices);

  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  const std::vector<Point2>& vertices() const { return v_; }

  /// Pose at arc length s (clamped to [0, length]).
  LinePose at(double s) const;
  /// World point of route coordinates (s, l).
  Point2 toWorld(double s, double l) const;
  /// Closest point on the line: arc length and signed lateral offset (left positive).
  /// Brute force over segments; use for set-up work, not per sample.
  void project(const Point2& q, double* s, double* l) const;

 private:
  std::size_t segmentAt(double s) const;
  std::vector<Point2> v_;
  std::vector<double> s_;  // cumulative arc length at each vertex
};

}  // namespace edenet::geo
