#pragma once
// A uniform grid over a fixed set of points, for nearest-point queries that come with a good
// guess: the variation's samples, whose cell is almost always the one after the previous
// sample's. A query scans only the grid cells within the guess's distance, so it costs a
// few dozen distance computations where a k-d tree descent costs ~1,500 instructions.
//
// The answer is given only when one point alone has the least distance (computed as
// nanoflann's L2_Simple_Adaptor does, dimension by dimension from 0), so that any exact
// search, the k-d tree's included, returns the same point; on a tie, or when the guess is so
// poor that the scan would cover much of the grid, it answers nullopt and the caller asks
// its k-d tree, whose tie-breaking (the first point of its traversal) is the reference.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace chaoreo {

template <int Dim>
class PointGrid {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  // Keeps a view of `points` (which must outlive the grid); needs at least one point.
  explicit PointGrid(std::span<const Point> points);

  // The index of the point nearest to q if no other point is as near; `hint` is a point
  // index whose distance bounds the search.
  std::optional<int> uniqueNearest(const Point& q, int hint) const;

 private:
  int cellCoordinate(int dim, double x) const;

  std::span<const Point> points_;
  Point low_;
  double inverseCellSize_ = 1.0;
  int cells_[Dim];
  std::vector<std::uint32_t> cellStart_;  // per cell (row-major), into pointsByCell_; +1 end
  std::vector<std::uint32_t> pointsByCell_;
};

extern template class PointGrid<2>;
extern template class PointGrid<3>;

}  // namespace chaoreo
