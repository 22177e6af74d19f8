#include "net/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

namespace psim {

namespace {

Point lerp(Point a, Point b, double f) { return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)}; }

// The crossing of the lines a + s (a2 - a) and b + t (b2 - b); `fallback` when they are parallel.
Point crossing(Point a, Point a2, Point b, Point b2, Point fallback) {
  const double dx1 = a2.x - a.x, dy1 = a2.y - a.y, dx2 = b2.x - b.x, dy2 = b2.y - b.y;
  const double den = dx1 * dy2 - dy1 * dx2;
  const double l1 = std::hypot(dx1, dy1), l2 = std::hypot(dx2, dy2);
  if (std::abs(den) < 1e-3 * l1 * l2) return fallback;
  const double s = ((b.x - a.x) * dy2 - (b.y - a.y) * dx2) / den;
  return {a.x + s * dx1, a.y + s * dy1};
}

}  // namespace

void lay_out_lane_shapes(Network& net, const std::vector<double>& node_radius) {
  auto radius = [&](NodeId n) { return n.index() < node_radius.size() ? node_radius[n.index()] : 0.0; };
  std::set<std::pair<std::int32_t, std::int32_t>> directed;  // (from, to) of the links between nodes
  for (const Link& l : net.links)
    if (l.from.valid() && l.to.valid()) directed.insert({l.from.value, l.to.value});

  // Lanes of links between nodes.
  for (const Link& l : net.links) {
    if (l.internal || !l.from.valid() || !l.to.valid()) continue;
    const Node& a = net.nodes[l.from.index()];
    const Node& b = net.nodes[l.to.index()];
    const double dx = b.x - a.x, dy = b.y - a.y, dist = std::hypot(dx, dy);
    if (!(dist > 0.0)) continue;
    const double ux = dx / dist, uy = dy / dist;
    const double ra = std::min(radius(l.from), 0.45 * dist), rb = std::min(radius(l.to), 0.45 * dist);
    const bool two_way = directed.count({l.to.value, l.from.value}) > 0;
    const int n = static_cast<int>(l.lanes.size());
    for (const LaneId id : l.lanes) {
      Lane& lane = net.lanes[id.index()];
      if (!lane.shape.empty()) continue;
      // right of the direction of travel is (uy, -ux); lane 0 is the rightmost
      const double right = two_way ? (n - 1 - lane.index + 0.5) * kLaneWidth : ((n - 1) / 2.0 - lane.index) * kLaneWidth;
      const double ox = right * uy, oy = -right * ux;
      lane.shape = {{a.x + ux * ra + ox, a.y + uy * ra + oy}, {b.x - ux * rb + ox, b.y - uy * rb + oy}};
    }
  }

  // Junction lanes: from the end of the lane they leave to the start of the lane they lead to.
  for (const Connection& c : net.connections) {
    if (!c.via.valid()) continue;
    Lane& via = net.lanes[c.via.index()];
    const auto& from = net.lanes[c.from.index()].shape;
    const auto& to = net.lanes[c.to.index()].shape;
    if (!via.shape.empty() || from.size() < 2 || to.size() < 2) continue;
    const Point p0 = from.back(), p2 = to.front();
    const Point mid = lerp(p0, p2, 0.5);
    Point ctrl = crossing(from[from.size() - 2], p0, to[1], p2, mid);
    // a control point far off (nearly parallel lanes, a U-turn) would throw the curve wide
    if (std::hypot(ctrl.x - mid.x, ctrl.y - mid.y) > 2.0 * std::hypot(p2.x - p0.x, p2.y - p0.y) + 1.0) ctrl = mid;
    constexpr int kPieces = 8;
    for (int k = 0; k <= kPieces; ++k) {
      const double t = static_cast<double>(k) / kPieces;
      via.shape.push_back(lerp(lerp(p0, ctrl, t), lerp(ctrl, p2, t), t));
    }
  }
}

double shape_length(const Lane& lane) {
  const auto& s = lane.shape;
  double total = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) total += std::hypot(s[k].x - s[k - 1].x, s[k].y - s[k - 1].y);
  return total;
}

MapPose pose_on(const Lane& lane, double pos, double shape_len) {
  const auto& s = lane.shape;
  if (s.size() < 2) return {};
  double d = std::clamp(pos, 0.0, lane.length) * (lane.length > 0.0 ? shape_len / lane.length : 0.0);
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double dx = s[k].x - s[k - 1].x, dy = s[k].y - s[k - 1].y;
    const double seg = std::hypot(dx, dy);
    if (d <= seg || k + 1 == s.size()) {
      const double f = seg > 0.0 ? std::min(d / seg, 1.0) : 0.0;
      double angle = std::atan2(dx, dy) * 180.0 / std::numbers::pi;
      if (angle < 0.0) angle += 360.0;
      return {s[k - 1].x + f * dx, s[k - 1].y + f * dy, angle};
    }
    d -= seg;
  }
  return {};
}

double shared_start(const Lane& a, const Lane& b, double apart) {
  if (a.shape.size() < 2 || b.shape.size() < 2) return 0.0;
  constexpr double kStep = 0.25;  // m along a's shape
  const double apart2 = apart * apart;
  // whether p is within `apart` of b's centre line: the segment that was last time first
  // (the two run alongside), then all
  std::size_t hint = 1;
  auto near_b = [&](double px, double py) {
    auto within = [&](std::size_t k) {
      const Point& u = b.shape[k - 1];
      const Point& w = b.shape[k];
      const double dx = w.x - u.x, dy = w.y - u.y, len2 = dx * dx + dy * dy;
      const double f = len2 > 0.0 ? std::clamp(((px - u.x) * dx + (py - u.y) * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = px - (u.x + f * dx), ey = py - (u.y + f * dy);
      return ex * ex + ey * ey < apart2;
    };
    if (within(hint)) return true;
    for (std::size_t k = 1; k < b.shape.size(); ++k)
      if (k != hint && within(k)) return hint = k, true;
    return false;
  };
  // walk a's shape, sampling every kStep of it; positions are lane-local (scaled as pose_on)
  const double len_a = shape_length(a);
  const double to_lane = len_a > 0.0 ? a.length / len_a : 0.0;
  double along = 0.0;  // m of a's shape before this segment
  for (std::size_t k = 1; k < a.shape.size(); ++k) {
    const Point& u = a.shape[k - 1];
    const Point& w = a.shape[k];
    const double seg = std::hypot(w.x - u.x, w.y - u.y);
    for (double d = std::ceil(along / kStep) * kStep - along; d <= seg; d += kStep) {
      const double f = seg > 0.0 ? d / seg : 0.0;
      if (!near_b(u.x + f * (w.x - u.x), u.y + f * (w.y - u.y))) return (along + d) * to_lane;
    }
    along += seg;
  }
  return a.length;
}

}  // namespace psim
