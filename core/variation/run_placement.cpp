#include "core/variation/run_placement.h"

#include <cmath>

#include "core/util/enum_names.h"

namespace chaoreo {

namespace {
constexpr EnumName<Placement> kPlacementNames[] = {{Placement::Travel, "travel"},
                                                   {Placement::Absolute, "absolute"}};
}  // namespace

// Falls back to "absolute", as the two-way choice it replaced did for anything not Travel.
std::string_view placementName(Placement placement) {
  return enumName(kPlacementNames, placement, "absolute");
}

std::optional<Placement> placementFromName(std::string_view name) {
  return enumFromName(kPlacementNames, name);
}

Eigen::Quaterniond FloorTransform::rotation() const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
}

FloorTransform FloorTransform::then(const FloorTransform& next) const {
  // next(this(p)) = Rn (R p + t) + tn.
  return {yaw + next.yaw, next.rotation() * translation + next.translation};
}

FloorTransform FloorTransform::inverse() const {
  // p = R^-1 (q - t).
  const FloorTransform inverted{-yaw, Eigen::Vector3d::Zero()};
  return {-yaw, -(inverted.rotation() * translation)};
}

FloorTransform floorFrameOf(const Eigen::Quaterniond& rootRotation,
                            const Eigen::Vector3d& rootPosition) {
  // The yaw of R_y(a) applied to +z is atan2(x, z); to +x it is atan2(-z, x).
  const Eigen::Vector3d forward = rootRotation * Eigen::Vector3d::UnitZ();
  double yaw = 0.0;
  if (std::hypot(forward.x(), forward.z()) > 1e-6) {
    yaw = std::atan2(forward.x(), forward.z());
  } else {
    const Eigen::Vector3d side = rootRotation * Eigen::Vector3d::UnitX();
    yaw = std::atan2(-side.z(), side.x());
  }
  return {yaw, Eigen::Vector3d(rootPosition.x(), 0.0, rootPosition.z())};
}

std::vector<FloorTransform> runPlacements(std::span<const Eigen::Quaterniond> rootRotations,
                                          std::span<const Eigen::Vector3d> rootPositions,
                                          const std::vector<int>& order, Placement placement) {
  std::vector<FloorTransform> out(order.size());
  if (placement == Placement::Absolute || order.empty()) return out;
  const int frames = static_cast<int>(rootRotations.size());
  const auto frameOf = [&](int f) { return floorFrameOf(rootRotations[f], rootPositions[f]); };
  FloorTransform current;  // identity: the first run is played where it was captured
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int previous = order[i - 1];
    const int next = order[i];
    // A hold (the same frame again) stands on the spot: the placement stays as it is.
    if (next != previous + 1 && next != previous) {
      // Where the source would have stood one frame after `previous`, in its own coordinates.
      FloorTransform target;
      if (previous + 1 < frames) {
        target = frameOf(previous + 1);
      } else if (previous >= 1) {
        // The clip's last frame: repeat its last step, F_p F_{p-1}^-1 F_p.
        const FloorTransform last = frameOf(previous);
        const FloorTransform step = frameOf(previous - 1).inverse().then(last);
        target = last.then(step);
      } else {
        target = frameOf(previous);
      }
      // Align the new run's first frame onto that target, then carry the previous placement.
      const FloorTransform align = frameOf(next).inverse().then(target);
      current = align.then(current);
    }
    out[i] = current;
  }
  return out;
}

void placeRoot(const FloorTransform& transform, Eigen::Quaterniond& rootRotation,
               Eigen::Vector3d& rootPosition) {
  rootRotation = transform.rotation() * rootRotation;
  rootPosition = transform.apply(rootPosition);
}

}  // namespace chaoreo
