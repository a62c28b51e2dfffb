#include "core/chaos/polygon.h"

#include <algorithm>

namespace chaoreo {

bool Box2::contains(const Eigen::Vector2d& p) const {
  return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

double signedArea(const Polygon2& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

bool convexPolygonContains(const Polygon2& polygon, const Eigen::Vector2d& p, double tolerance) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d edge = polygon[(i + 1) % n] - polygon[i];
    const Eigen::Vector2d toPoint = p - polygon[i];
    const double cross = edge.x() * toPoint.y() - edge.y() * toPoint.x();
    // cross / |edge| is the signed distance to the edge's line, positive on the inside.
    if (cross < -tolerance * edge.norm()) return false;
  }
  return true;
}

void clipByHalfPlane(const Polygon2& polygon, const Eigen::Vector2d& anchor,
                     const Eigen::Vector2d& normal, Polygon2& out) {
  out.clear();
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const double da = (a - anchor).dot(normal);
    const double db = (b - anchor).dot(normal);
    if (da <= 0.0) out.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      out.push_back(a + (b - a) * (da / (da - db)));
    }
  }
  if (out.size() < 3) out.clear();
}

Polygon2 clipByHalfPlane(const Polygon2& polygon, const Eigen::Vector2d& anchor,
                         const Eigen::Vector2d& normal) {
  Polygon2 out;
  clipByHalfPlane(polygon, anchor, normal, out);
  return out;
}

Polygon2 boxPolygon(const Box2& box) {
  return {box.min, {box.max.x(), box.min.y()}, box.max, {box.min.x(), box.max.y()}};
}

Box2 paddedBounds(const std::vector<Eigen::Vector2d>& points, double margin) {
  if (points.empty()) return {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(0.5, 0.5)};
  Box2 box{points.front(), points.front()};
  for (const auto& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  double side = (box.max - box.min).maxCoeff();
  if (side <= 0.0) side = 1.0;
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(std::max(margin, 0.0) * side);
  box.min -= pad;
  box.max += pad;
  if (box.max.x() - box.min.x() <= 0.0 || box.max.y() - box.min.y() <= 0.0) {
    box.min -= Eigen::Vector2d::Constant(0.5 * side);
    box.max += Eigen::Vector2d::Constant(0.5 * side);
  }
  return box;
}

}  // namespace chaoreo
