#pragma once
// Plain 2D geometry for plots: a box and a polygon as a list of points, so the GUI can draw
// them without knowing any geometry library.

#include <Eigen/Core>
#include <vector>

namespace chaoreo {

struct Box2 {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();

  double area() const { return (max - min).prod(); }
  bool contains(const Eigen::Vector2d& p) const;
};

// Vertices in counter-clockwise order, not closed (the last vertex is not repeated).
using Polygon2 = std::vector<Eigen::Vector2d>;

// Signed shoelace area: positive for counter-clockwise vertices.
double signedArea(const Polygon2& polygon);

// Whether `p` lies inside or on the boundary of a convex counter-clockwise polygon, within
// `tolerance` (a distance).
bool convexPolygonContains(const Polygon2& polygon, const Eigen::Vector2d& p,
                           double tolerance = 0.0);

// The part of convex `polygon` where (p - anchor) . normal <= 0 (Sutherland–Hodgman, one edge).
// Empty when less than a triangle remains.
Polygon2 clipByHalfPlane(const Polygon2& polygon, const Eigen::Vector2d& anchor,
                         const Eigen::Vector2d& normal);
// The same into `out` (cleared first; reuses its storage), for loops that clip many times.
void clipByHalfPlane(const Polygon2& polygon, const Eigen::Vector2d& anchor,
                     const Eigen::Vector2d& normal, Polygon2& out);

// The four corners of `box`, counter-clockwise from min.
Polygon2 boxPolygon(const Box2& box);

// The bounding box of `points` grown by `margin` times its larger side on every side (a
// unit box around a single point or an empty set's origin).
Box2 paddedBounds(const std::vector<Eigen::Vector2d>& points, double margin = 0.05);

}  // namespace chaoreo
