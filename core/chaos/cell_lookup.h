#pragma once
// Which reference point's cell a trajectory sample falls in: the rule that turns a chaotic
// trajectory into an order of postures. Built once over the reference trajectory, then queried.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/chaos/projection.h"

namespace chaoreo {

enum class CellMapping {
  Nearest3d,  // nearest reference point in 3D (k-d tree): the 3D Voronoi cell
  Nearest2d,  // nearest reference point on a projection plane (k-d tree): the plotted 2D cell
  Dabby,      // Dabby (1996): the reference point with the smallest x_i >= x (x only)
};

std::string_view cellMappingName(CellMapping m);  // "nearest3d" | "nearest2d" | "dabby"
std::optional<CellMapping> cellMappingFromName(std::string_view name);

class CellLocator {
 public:
  // Copies `reference` (needs at least one point). `projection` matters only for Nearest2d.
  // Throws std::invalid_argument for an empty reference.
  CellLocator(std::vector<Eigen::Vector3d> reference, CellMapping mapping,
              Projection projection = Projection::XY);
  ~CellLocator();
  CellLocator(CellLocator&&) noexcept;
  CellLocator& operator=(CellLocator&&) noexcept;

  // Index of the reference point whose cell holds `sample`. Ties go to the lower index for
  // Dabby's rule; Dabby's rule maps an x above every reference x to the largest one.
  int cellOf(const Eigen::Vector3d& sample) const;
  // cellOf for every sample, in order.
  std::vector<int> cellsOf(std::span<const Eigen::Vector3d> samples) const;

  CellMapping mapping() const;
  const std::vector<Eigen::Vector3d>& reference() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chaoreo
