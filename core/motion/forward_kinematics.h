#pragma once
// Global (world) positions and rotations of every joint and end site of one posture.

#include <Eigen/Geometry>
#include <vector>

#include "core/motion/posture.h"
#include "core/motion/skeleton.h"

namespace chaoreo {

struct WorldPose {
  std::vector<Eigen::Vector3d> jointPositions;
  std::vector<Eigen::Quaterniond> jointRotations;
  std::vector<Eigen::Vector3d> endSitePositions;
};

// Requires joints ordered parents-first (as every reader produces them) and a posture with
// one entry per joint. World = parent world * translate(local translation) * rotate(local rotation).
WorldPose forwardKinematics(const Skeleton& skeleton, const Posture& posture);

}  // namespace chaoreo
