#include "core/chaos/voronoi_cells.h"

#include <boost/polygon/voronoi.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace chaoreo {

namespace {

struct GridPoint {
  std::int32_t x;
  std::int32_t y;
};

}  // namespace

}  // namespace chaoreo

template <>
struct boost::polygon::geometry_concept<chaoreo::GridPoint> {
  using type = point_concept;
};

template <>
struct boost::polygon::point_traits<chaoreo::GridPoint> {
  using coordinate_type = std::int32_t;
  static coordinate_type get(const chaoreo::GridPoint& p, orientation_2d orient) {
    return orient == HORIZONTAL ? p.x : p.y;
  }
};

namespace chaoreo {

VoronoiCells buildVoronoiCells(const std::vector<Eigen::Vector2d>& points, const Box2& box) {
  if (!(box.max.x() > box.min.x() && box.max.y() > box.min.y())) {
    throw std::invalid_argument("the Voronoi box must have a positive width and height");
  }
  // One scale for both axes keeps bisectors perpendicular on the grid; the grid spans the
  // box and every point (points may lie outside the box).
  Eigen::Vector2d low = box.min;
  Eigen::Vector2d high = box.max;
  for (const auto& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("a Voronoi site is not finite");
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  constexpr double kGridHalfSpan = 1 << 28;
  const Eigen::Vector2d centre = 0.5 * (low + high);
  const double scale = kGridHalfSpan / (0.5 * (high - low).maxCoeff());
  std::vector<GridPoint> grid;
  grid.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector2d q = (p - centre) * scale;
    grid.push_back({static_cast<std::int32_t>(std::lround(q.x())),
                    static_cast<std::int32_t>(std::lround(q.y()))});
  }

  boost::polygon::voronoi_diagram<double> diagram;
  boost::polygon::construct_voronoi(grid.begin(), grid.end(), &diagram);

  VoronoiCells result;
  result.box = box;
  result.cells.resize(points.size());
  const Polygon2 boxCorners = boxPolygon(box);
  Polygon2 polygon;
  Polygon2 clipped;
  for (const auto& cell : diagram.cells()) {
    const std::size_t site = cell.source_index();
    polygon = boxCorners;
    const auto* edge = cell.incident_edge();
    if (edge == nullptr) {  // the only distinct site: its cell is the whole box
      result.cells[site] = boxCorners;
      continue;
    }
    do {
      const std::size_t neighbour = edge->twin()->cell()->source_index();
      const Eigen::Vector2d& a = points[site];
      const Eigen::Vector2d& b = points[neighbour];
      // Keep the side nearer a: (p - midpoint) . (b - a) <= 0.
      clipByHalfPlane(polygon, 0.5 * (a + b), b - a, clipped);
      std::swap(polygon, clipped);
      edge = edge->next();
    } while (edge != cell.incident_edge() && !polygon.empty());
    result.cells[site] = polygon;
  }
  return result;
}

}  // namespace chaoreo
