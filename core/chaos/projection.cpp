#include "core/chaos/projection.h"

#include "core/util/enum_names.h"

namespace chaoreo {

namespace {
constexpr EnumName<Projection> kProjectionNames[] = {
    {Projection::XY, "xy"}, {Projection::XZ, "xz"}, {Projection::YZ, "yz"}};
}  // namespace

// Falls back to "xy", the default plane, so a name written is always one that reads back.
std::string_view projectionName(Projection p) {
  return enumName(kProjectionNames, p, "xy");
}

std::optional<Projection> projectionFromName(std::string_view name) {
  return enumFromName(kProjectionNames, name);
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
