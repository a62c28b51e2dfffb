#pragma once
// Which coordinate plane a 3D trajectory is seen on (2D cell lookup, Voronoi plot).

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

namespace chaoreo {

enum class Projection { XY, XZ, YZ };

std::string_view projectionName(Projection p);  // "xy" | "xz" | "yz"
std::optional<Projection> projectionFromName(std::string_view name);

Eigen::Vector2d project(const Eigen::Vector3d& point, Projection p);
std::vector<Eigen::Vector2d> project(const std::vector<Eigen::Vector3d>& points, Projection p);

}  // namespace chaoreo
