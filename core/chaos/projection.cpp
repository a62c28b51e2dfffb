#include "core/chaos/projection.h"

namespace chaoreo {

std::string_view projectionName(Projection p) {
  switch (p) {
    case Projection::XY:
      return "xy";
    case Projection::XZ:
      return "xz";
    case Projection::YZ:
      return "yz";
  }
  return "xy";
}

std::optional<Projection> projectionFromName(std::string_view name) {
  if (name == "xy") return Projection::XY;
  if (name == "xz") return Projection::XZ;
  if (name == "yz") return Projection::YZ;
  return std::nullopt;
}

Eigen::Vector2d project(const Eigen::Vector3d& point, Projection p) {
  switch (p) {
    case Projection::XY:
      return {point.x(), point.y()};
    case Projection::XZ:
      return {point.x(), point.z()};
    case Projection::YZ:
      return {point.y(), point.z()};
  }
  return {point.x(), point.y()};
}

std::vector<Eigen::Vector2d> project(const std::vector<Eigen::Vector3d>& points, Projection p) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(points.size());
  for (const auto& point : points) out.push_back(project(point, p));
  return out;
}

}  // namespace chaoreo
