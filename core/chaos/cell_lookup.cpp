#include "core/chaos/cell_lookup.h"

#include <algorithm>
#include <limits>
#include <mutex>
#include <nanoflann.hpp>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/chaos/point_grid.h"
#include "core/util/enum_names.h"

namespace chaoreo {

namespace {
constexpr EnumName<CellMapping> kCellMappingNames[] = {{CellMapping::Nearest3d, "nearest3d"},
                                                       {CellMapping::Nearest2d, "nearest2d"},
                                                       {CellMapping::Dabby, "dabby"}};
}  // namespace

// Falls back to "nearest3d", the default mapping, so a name written is one that reads back.
std::string_view cellMappingName(CellMapping m) {
  return enumName(kCellMappingNames, m, "nearest3d");
}

std::optional<CellMapping> cellMappingFromName(std::string_view name) {
  return enumFromName(kCellMappingNames, name);
}

namespace {

// nanoflann's dataset interface over a vector of fixed-size Eigen points.
template <int Dim>
struct PointCloud {
  std::vector<Eigen::Matrix<double, Dim, 1>> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    return points[i][static_cast<int>(d)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

// Nearest reference point. The k-d tree (nanoflann) defines the answer, ties included (the
// first point of its traversal); queries with a hint go through a grid first, which answers
// only when one point alone is nearest (point_grid.h), then (a few times per lookup, as each
// costs a pass over every point) a linear scan with the same rule, so the tree is built only
// for a query without a hint, a tie, or a sequence of poor hints.
template <int Dim>
class NearestTree {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  explicit NearestTree(std::vector<Point> points)
      : cloud_{std::move(points)}, grid_(std::span<const Point>(cloud_.points)) {}
  NearestTree(const NearestTree&) = delete;  // grid_ and the tree point into cloud_
  NearestTree& operator=(const NearestTree&) = delete;

  int nearest(const Point& q) const {
    std::size_t index = 0;
    double squaredDistance = 0.0;
    nanoflann::KNNResultSet<double> result(1);
    result.init(&index, &squaredDistance);
    tree().findNeighbors(result, q.data(), nanoflann::SearchParams(32, 0.0f, false));
    return static_cast<int>(index);
  }

  // nearest(q), given a point `hint` likely to be near q; `scansLeft` linear scans may be
  // spent before the tree is asked instead.
  int nearest(const Point& q, int hint, int& scansLeft) const {
    if (const auto found = grid_.uniqueNearest(q, hint)) return *found;
    if (scansLeft > 0) {
      --scansLeft;
      if (const auto found = uniqueNearestByScan(q)) return *found;
    }
    return nearest(q);
  }

 private:
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud<Dim>>,
                                          PointCloud<Dim>, Dim, std::size_t>;

  // Built on first use; call_once keeps a locator usable from several threads, as before.
  const Tree& tree() const {
    std::call_once(treeBuilt_, [this] {
      tree_ = std::make_unique<Tree>(Dim, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
      tree_->buildIndex();
    });
    return *tree_;
  }

  // The point nearest to q by nanoflann's distance (L2_Simple_Adaptor's terms in its order),
  // if no other is as near.
  std::optional<int> uniqueNearestByScan(const Point& q) const {
    double best = std::numeric_limits<double>::infinity();
    int bestIndex = -1;
    bool tie = false;
    for (std::size_t i = 0; i < cloud_.points.size(); ++i) {
      double distance = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double diff = q[d] - cloud_.points[i][d];
        distance += diff * diff;
      }
      if (distance < best) {
        best = distance;
        bestIndex = static_cast<int>(i);
        tie = false;
      } else if (distance == best) {
        tie = true;
      }
    }
    if (tie || bestIndex < 0) return std::nullopt;
    return bestIndex;
  }

  PointCloud<Dim> cloud_;
  PointGrid<Dim> grid_;
  mutable std::once_flag treeBuilt_;
  mutable std::unique_ptr<Tree> tree_;
};

}  // namespace

struct CellLocator::Impl {
  std::vector<Eigen::Vector3d> reference;
  CellMapping mapping;
  Projection projection;
  std::unique_ptr<NearestTree<3>> tree3;
  std::unique_ptr<NearestTree<2>> tree2;
  std::vector<std::pair<double, int>> sortedX;  // Dabby: (x, index) ascending
};

CellLocator::CellLocator(std::vector<Eigen::Vector3d> reference, CellMapping mapping,
                         Projection projection)
    : impl_(std::make_unique<Impl>()) {
  if (reference.empty())
    throw std::invalid_argument("cell lookup needs at least one reference point");
  impl_->mapping = mapping;
  impl_->projection = projection;
  switch (mapping) {
    case CellMapping::Nearest3d:
      impl_->tree3 = std::make_unique<NearestTree<3>>(reference);
      break;
    case CellMapping::Nearest2d:
      impl_->tree2 = std::make_unique<NearestTree<2>>(project(reference, projection));
      break;
    case CellMapping::Dabby:
      impl_->sortedX.reserve(reference.size());
      for (std::size_t i = 0; i < reference.size(); ++i) {
        impl_->sortedX.emplace_back(reference[i].x(), static_cast<int>(i));
      }
      std::sort(impl_->sortedX.begin(), impl_->sortedX.end());
      break;
  }
  impl_->reference = std::move(reference);
}

CellLocator::~CellLocator() = default;
CellLocator::CellLocator(CellLocator&&) noexcept = default;
CellLocator& CellLocator::operator=(CellLocator&&) noexcept = default;

int CellLocator::cellOf(const Eigen::Vector3d& sample) const {
  switch (impl_->mapping) {
    case CellMapping::Nearest3d:
      return impl_->tree3->nearest(sample);
    case CellMapping::Nearest2d:
      return impl_->tree2->nearest(project(sample, impl_->projection));
    case CellMapping::Dabby: {
      const auto& sorted = impl_->sortedX;
      // First (x, index) not less than (sample.x, -inf): the smallest x_i >= x, lowest index.
      const auto it =
          std::lower_bound(sorted.begin(), sorted.end(), sample.x(),
                           [](const std::pair<double, int>& e, double x) { return e.first < x; });
      return it == sorted.end() ? sorted.back().second : it->second;
    }
  }
  return 0;
}

std::vector<int> CellLocator::cellsOf(std::span<const Eigen::Vector3d> samples) const {
  std::vector<int> cells;
  cells.reserve(samples.size());
  // A variation's samples follow a trajectory close to the reference one, so the cell after
  // the previous sample's is usually this sample's or near it: the hint that lets the grid
  // answer (the same answers as cellOf).
  const int last = static_cast<int>(impl_->reference.size()) - 1;
  int hint = 0;
  // A scan is ~8 instructions per reference point, the tree's build ~1,300: 64 scans cost
  // less than half a build, and bound the scans' quadratic cost when hints keep failing.
  int scansLeft = 64;
  for (const auto& s : samples) {
    int cell = 0;
    switch (impl_->mapping) {
      case CellMapping::Nearest3d:
        cell = impl_->tree3->nearest(s, hint, scansLeft);
        break;
      case CellMapping::Nearest2d:
        cell = impl_->tree2->nearest(project(s, impl_->projection), hint, scansLeft);
        break;
      case CellMapping::Dabby:
        cell = cellOf(s);
        break;
    }
    cells.push_back(cell);
    hint = std::min(cell + 1, last);
  }
  return cells;
}

CellMapping CellLocator::mapping() const {
  return impl_->mapping;
}
const std::vector<Eigen::Vector3d>& CellLocator::reference() const {
  return impl_->reference;
}

}  // namespace chaoreo
