#include "core/chaos/point_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace chaoreo {

namespace {

// Grid cells per point over the bounding box. A trajectory fills a thin part of its box, so
// the occupied cells hold a few points each.
constexpr double kCellsPerPoint = 8.0;
// A query whose guess is far off would scan a large part of the grid: the tree is cheaper.
constexpr long kMaxScannedCells = 64;

// nanoflann's L2_Simple_Adaptor::evalMetric, term by term in the same order, so that the
// distances compare exactly as the tree's do (its sum starts from 0.0, and 0.0 + x == x).
template <int Dim>
double squaredDistance(const Eigen::Matrix<double, Dim, 1>& a,
                       const Eigen::Matrix<double, Dim, 1>& b) {
  static_assert(Dim == 2 || Dim == 3);
  const double d0 = a[0] - b[0], d1 = a[1] - b[1];
  double result = d0 * d0 + d1 * d1;
  if constexpr (Dim == 3) {
    const double d2 = a[2] - b[2];
    result += d2 * d2;
  }
  return result;
}

}  // namespace

template <int Dim>
PointGrid<Dim>::PointGrid(std::span<const Point> points) : points_(points) {
  assert(!points.empty());
  low_ = points.front();
  Point high = points.front();
  for (const Point& p : points) {
    low_ = low_.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  // The cell edge that gives about kCellsPerPoint cells per point over the box's extent in
  // the dimensions where it has one.
  double volume = 1.0;
  int extended = 0;
  for (int d = 0; d < Dim; ++d) {
    const double extent = high[d] - low_[d];
    if (extent > 0.0) {
      volume *= extent;
      ++extended;
    }
  }
  double cellSize = 1.0;
  if (extended > 0 && std::isfinite(volume) && volume > 0.0) {
    cellSize =
        std::pow(volume / (kCellsPerPoint * static_cast<double>(points.size())), 1.0 / extended);
  }
  if (!(cellSize > 0.0) || !std::isfinite(cellSize)) cellSize = 1.0;
  // Coarser cells until the count is bounded, whatever the box's shape (a thin box makes the
  // edge from the volume far too fine along its long side).
  const double maxCells = 2.0 * kCellsPerPoint * static_cast<double>(points.size()) + 64.0;
  std::size_t total = 1;
  while (true) {
    inverseCellSize_ = 1.0 / cellSize;
    double cells = 1.0;
    for (int d = 0; d < Dim; ++d) {
      const double count = std::floor((high[d] - low_[d]) * inverseCellSize_) + 1.0;
      cells_[d] = count >= 1.0 ? static_cast<int>(std::min(count, maxCells)) : 1;  // NaN: 1
      cells *= cells_[d];
    }
    if (cells <= maxCells) {
      total = static_cast<std::size_t>(cells);
      break;
    }
    cellSize *= 2.0;
  }

  // Counting sort of the point indices by cell.
  std::vector<std::uint32_t> cellOfPoint(points.size());
  cellStart_.assign(total + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t cell = 0;
    for (int d = 0; d < Dim; ++d) {
      cell = cell * static_cast<std::size_t>(cells_[d]) +
             static_cast<std::size_t>(cellCoordinate(d, points[i][d]));
    }
    cellOfPoint[i] = static_cast<std::uint32_t>(cell);
    ++cellStart_[cell + 1];
  }
  for (std::size_t c = 0; c < total; ++c) cellStart_[c + 1] += cellStart_[c];
  pointsByCell_.resize(points.size());
  std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    pointsByCell_[fill[cellOfPoint[i]]++] = static_cast<std::uint32_t>(i);
  }
}

// Monotonic in x (rounding, truncation of non-negatives and clamping are), so a point between two
// coordinates lies in a cell between theirs.
template <int Dim>
int PointGrid<Dim>::cellCoordinate(int dim, double x) const {
  const double c = (x - low_[dim]) * inverseCellSize_;
  if (!(c >= 0.0)) return 0;  // below the box (or NaN)
  // Truncation is floor for c >= 0; clamped first so that the conversion cannot overflow.
  return static_cast<int>(std::min(c, static_cast<double>(cells_[dim] - 1)));
}

template <int Dim>
std::optional<int> PointGrid<Dim>::uniqueNearest(const Point& q, int hint) const {
  double best = squaredDistance<Dim>(q, points_[static_cast<std::size_t>(hint)]);
  int bestIndex = hint;
  bool tie = false;
  // Every point at most as far as the hint lies within `reach` of q in each coordinate; the
  // margin covers the rounding of the squared terms.
  const double reach = std::sqrt(best) * (1.0 + 1e-9) + 1e-300;
  if (!std::isfinite(reach)) return std::nullopt;
  int first[Dim], last[Dim];
  long scanned = 1;
  for (int d = 0; d < Dim; ++d) {
    first[d] = cellCoordinate(d, q[d] - reach);
    last[d] = cellCoordinate(d, q[d] + reach);
    scanned *= last[d] - first[d] + 1;
  }
  if (scanned > kMaxScannedCells) return std::nullopt;

  // The cells of the box [first, last], the last dimension fastest.
  int at[Dim];
  for (int d = 0; d < Dim; ++d) at[d] = first[d];
  while (true) {
    std::size_t cell = 0;
    for (int d = 0; d < Dim; ++d) {
      cell = cell * static_cast<std::size_t>(cells_[d]) + static_cast<std::size_t>(at[d]);
    }
    for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
      const int i = static_cast<int>(pointsByCell_[k]);
      if (i == hint) continue;  // its distance is where `best` started
      const double distance = squaredDistance<Dim>(q, points_[static_cast<std::size_t>(i)]);
      if (distance < best) {
        best = distance;
        bestIndex = i;
        tie = false;
      } else if (distance == best) {
        tie = true;
      }
    }
    int d = Dim - 1;
    while (d >= 0 && at[d] == last[d]) {
      at[d] = first[d];
      --d;
    }
    if (d < 0) break;
    ++at[d];
  }
  if (tie) return std::nullopt;
  return bestIndex;
}

template class PointGrid<2>;
template class PointGrid<3>;

}  // namespace chaoreo
