#pragma once
// World-space rotations and positions of every joint over a range of frames: what the
// in-betweening metrics compare.

#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"

namespace chaoreo {

// Frame-major: joint j of frame f is at index f * joints + j.
struct GlobalMotion {
  int frames = 0;
  int joints = 0;
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> positions;

  const Eigen::Quaterniond& rotation(int frame, int joint) const {
    return rotations[static_cast<std::size_t>(frame) * joints + joint];
  }
  const Eigen::Vector3d& position(int frame, int joint) const {
    return positions[static_cast<std::size_t>(frame) * joints + joint];
  }
};

// Forward kinematics of frames [begin, end) of `motion`. Quaternion signs are kept as the
// products of the local ones give them (the metrics do not canonicalise, like LaFAN1's code).
// Requires 0 <= begin <= end <= frameCount.
GlobalMotion globalMotion(const Skeleton& skeleton, const Motion& motion, int begin, int end);

}  // namespace chaoreo
