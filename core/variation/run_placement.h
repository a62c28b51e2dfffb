#pragma once
// Where on the floor each run of a variation is played (docs/chaos.md, "Placement").
//
// A variation plays runs of consecutive source frames in a new order. Copying each posture's
// absolute root position (Absolute) makes the dancer teleport at every cut to wherever that
// posture was captured. Travel places each run so that it continues from where the previous
// one ended, as motion graphs align the next clip (Kovar, Gleicher & Pighin 2002): a 2D rigid
// transform of the floor (translation in x/z and a rotation about the vertical +y axis) maps the
// run's first frame onto the frame that would have followed the previous run's last frame in
// the source. Height above the floor and tilt are kept as captured; only floor position and
// facing (yaw) are carried on. The first run keeps its captured placement.

#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/motion/motion.h"

namespace chaoreo {

enum class Placement {
  Travel,    // each run continues from where the previous one ended (default)
  Absolute,  // every posture at its captured root position (choreography bound to stage marks)
};

std::string_view placementName(Placement placement);  // "travel" | "absolute"
std::optional<Placement> placementFromName(std::string_view name);

// A rigid motion of the floor: world point p goes to rotation * p + translation, where
// rotation turns about +y by `yaw` radians and translation has y = 0.
struct FloorTransform {
  double yaw = 0.0;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Quaterniond rotation() const;
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation() * p + translation; }
  FloorTransform then(const FloorTransform& next) const;  // next after this
  FloorTransform inverse() const;
};

// The floor frame of a root pose: its (x, 0, z) position and its heading (the root's rotated
// +z axis, the BVH rest facing, projected on the floor; its +x axis when +z points straight up).
FloorTransform floorFrameOf(const Eigen::Quaterniond& rootRotation,
                            const Eigen::Vector3d& rootPosition);

// One transform per output frame of `order` (frames of a clip with `rootRotations` and
// `rootPositions` per source frame): identity through the first run; at each cut the transform
// that puts the new run's first frame where the source frame after the previous run's last
// frame would stand (that frame's successor extrapolated by one step when it is the clip's last
// frame; the same spot when the cut repeats the frame, a hold). Absolute gives identities.
std::vector<FloorTransform> runPlacements(std::span<const Eigen::Quaterniond> rootRotations,
                                          std::span<const Eigen::Vector3d> rootPositions,
                                          const std::vector<int>& order, Placement placement);

// Applies `transform` to the root of `posture` (its rotation and translation, joint 0).
void placeRoot(const FloorTransform& transform, Eigen::Quaterniond& rootRotation,
               Eigen::Vector3d& rootPosition);

}  // namespace chaoreo
