#pragma once
// The 2D Voronoi diagram of projected reference points, clipped to a box: one polygon per
// point, the region of the plot that maps to that point's posture under nearest2d.
//
// The diagram (which cells are neighbours) comes from Boost.Polygon's voronoi builder, run
// on the points quantised to a 2^28 integer grid over the box (its robust predicates need
// integer input). Each cell's polygon is then the box clipped by the perpendicular bisectors
// between the point and its Voronoi neighbours, in the original double coordinates: this
// handles unbounded cells without guessing ray lengths, and neighbouring cells share the
// exact same bisector, so the cells tile the box.

#include <Eigen/Core>
#include <vector>

#include "core/chaos/polygon.h"

namespace chaoreo {

struct VoronoiCells {
  Box2 box;
  // cells[i] is point i's cell. Empty for a point that is a duplicate of an earlier one (on
  // the quantisation grid): the earlier point owns the shared cell.
  std::vector<Polygon2> cells;
};

// Throws std::invalid_argument if `box` has no area or a point is not finite.
VoronoiCells buildVoronoiCells(const std::vector<Eigen::Vector2d>& points, const Box2& box);

}  // namespace chaoreo
