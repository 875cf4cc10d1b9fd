#include "edenet_localization/localize/disc_mass.hpp"

#include <algorithm>
#include <numeric>

namespace edenet {
namespace {
constexpr uint32_t kLeafSize = 8;

// Squared distance from (qx, qy) to the nearest resp. farthest point of a box.
double nearest2(double qx, double qy, double x0, double x1, double y0, double y1) {
  const double dx = qx < x0 ? x0 - qx : (qx > x1 ? qx - x1 : 0.0);
  const double dy = qy < y0 ? y0 - qy : (qy > y1 ? qy - y1 : 0.0);
  return dx * dx + dy * dy;
}
double farthest2(double qx, double qy, double x0, double x1, double y0, double y1) {
  const double dx = std::max(qx - x0, x1 - qx), dy = std::max(qy - y0, y1 - qy);
  return dx * dx + dy * dy;
}
}  // namespace

const std::vector<double>& DiscMass::compute(const std::vector<double>& x, const std::vector<double>& y,
                                             const std::vector<double>& w, double radius) {
  x_ = &x;
  y_ = &y;
  w_ = &w;
  const uint32_t n = static_cast<uint32_t>(x.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  nodes_.clear();
  mass_.assign(n, 0.0);
  if (n == 0) return mass_;
  build(0, n);
  const double r2 = radius * radius;
  for (uint32_t i = 0; i < n; ++i) mass_[i] = massAround(x[i], y[i], r2);
  return mass_;
}

int DiscMass::build(uint32_t begin, uint32_t end) {
  const std::vector<double>& x = *x_;
  const std::vector<double>& y = *y_;
  Node node{x[order_[begin]], x[order_[begin]], y[order_[begin]], y[order_[begin]], 0.0, begin, end, -1, -1};
  for (uint32_t k = begin; k < end; ++k) {
    const uint32_t i = order_[k];
    node.x0 = std::min(node.x0, x[i]);
    node.x1 = std::max(node.x1, x[i]);
    node.y0 = std::min(node.y0, y[i]);
    node.y1 = std::max(node.y1, y[i]);
    node.sum += (*w_)[i];
  }
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= kLeafSize) return id;
  // Split at the median of the longer side.
  const std::vector<double>& key = node.x1 - node.x0 >= node.y1 - node.y0 ? x : y;
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&key](uint32_t a, uint32_t b) { return key[a] < key[b] || (key[a] == key[b] && a < b); });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

double DiscMass::massAround(double qx, double qy, double r2) const {
  const std::vector<double>& x = *x_;
  const std::vector<double>& y = *y_;
  double mass = 0.0;
  stack_.clear();
  stack_.push_back(0);
  while (!stack_.empty()) {
    const Node& node = nodes_[stack_.back()];
    stack_.pop_back();
    if (nearest2(qx, qy, node.x0, node.x1, node.y0, node.y1) > r2) continue;
    if (farthest2(qx, qy, node.x0, node.x1, node.y0, node.y1) <= r2) {
      mass += node.sum;
      continue;
    }
    if (node.left < 0) {
      for (uint32_t k = node.begin; k < node.end; ++k) {
        const uint32_t j = order_[k];
        const double dx = qx - x[j], dy = qy - y[j];
        if (dx * dx + dy * dy <= r2) mass += (*w_)[j];
      }
      continue;
    }
    stack_.push_back(node.right);
    stack_.push_back(node.left);
  }
  return mass;
}

}  // namespace edenet
