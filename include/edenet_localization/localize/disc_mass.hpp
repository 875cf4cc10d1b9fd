// The weight within a radius of each of a set of weighted points in the plane: the place
// filter's densest place (its particles' posterior mass within cluster_radius_m). A tree of
// bounding boxes over the points: a box wholly inside a point's disc adds its sum, a box
// wholly outside adds nothing, only the boxes the circle cuts are opened. A tracking
// filter's particles crowd within a few metres, where comparing every pair is O(n^2) and
// the tree is nearly O(n log n).
//
// The points counted for a point i are exactly those with (x_i - x_j)^2 + (y_i - y_j)^2 <=
// r^2 evaluated so (a box's corners are points' coordinates and floating-point
// subtraction, squaring and addition are monotone); only the order of the sums differs
// from a pairwise loop.
#pragma once

#include <cstdint>
#include <vector>

namespace edenet {

class DiscMass {
 public:
  /// mass[i] = sum of w[j] over every j within `radius` of point i (i itself included).
  /// x, y, w: n values each; the result is valid until the next call.
  const std::vector<double>& compute(const std::vector<double>& x, const std::vector<double>& y,
                                     const std::vector<double>& w, double radius);

 private:
  struct Node {
    double x0, x1, y0, y1, sum;
    uint32_t begin, end;  // the node's points in order_
    int32_t left, right;  // children; -1 for a leaf
  };
  int build(uint32_t begin, uint32_t end);
  double massAround(double qx, double qy, double r2) const;

  const std::vector<double>* x_ = nullptr;
  const std::vector<double>* y_ = nullptr;
  const std::vector<double>* w_ = nullptr;
  std::vector<uint32_t> order_;
  std::vector<Node> nodes_;
  std::vector<double> mass_;
  mutable std::vector<int32_t> stack_;
};

}  // namespace edenet
