#include "core/chaos/cell_lookup.h"

#include <algorithm>
#include <nanoflann.hpp>
#include <stdexcept>
#include <utility>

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

template <int Dim>
class NearestTree {
 public:
  explicit NearestTree(std::vector<Eigen::Matrix<double, Dim, 1>> points)
      : cloud_{std::move(points)},
        tree_(Dim, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree_.buildIndex();
  }
  int nearest(const Eigen::Matrix<double, Dim, 1>& q) const {
    std::size_t index = 0;
    double squaredDistance = 0.0;
    nanoflann::KNNResultSet<double> result(1);
    result.init(&index, &squaredDistance);
    tree_.findNeighbors(result, q.data(), nanoflann::SearchParams(32, 0.0f, false));
    return static_cast<int>(index);
  }

 private:
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud<Dim>>,
                                          PointCloud<Dim>, Dim, std::size_t>;
  PointCloud<Dim> cloud_;
  Tree tree_;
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
  for (const auto& s : samples) cells.push_back(cellOf(s));
  return cells;
}

CellMapping CellLocator::mapping() const {
  return impl_->mapping;
}
const std::vector<Eigen::Vector3d>& CellLocator::reference() const {
  return impl_->reference;
}

}  // namespace chaoreo
