#pragma once
// How far apart two postures of one skeleton are: the score of an abrupt transition.
//
//   positionTerm = RMS over joints of |p_a - R p_b| / restHeight, where p are world joint
//                  positions with the root's floor-plane position (x, z) subtracted and R is
//                  the rotation about the vertical (Y) axis that best aligns b onto a (closed
//                  form, as in Kovar et al.'s point-cloud metric). Facing and floor position
//                  do not count; body shape, height and tilt do. Unit: body heights.
//   rotationTerm = RMS over non-root joints of the geodesic angle between local rotations,
//                  2 acos |q_a . q_b|. Unit: radians.
//   score        = positionTerm + rotationWeight * rotationTerm.
//
// With the defaults, consecutive frames of the 60 fps corpus score a median 0.01 to 0.04 and
// random pairs of frames a median 0.3 to 0.46 (docs/chaos.md has the measured distribution).

#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"

namespace chaoreo {

struct PostureDistanceSettings {
  double rotationWeight = 0.1;  // body heights per radian of RMS joint rotation difference
};

struct PostureDifference {
  double positionTerm = 0.0;
  double rotationTerm = 0.0;
  double score = 0.0;
};

// Compares frames of one clip. Caches each frame's root-centred joint positions the first
// time it is asked for, so scoring many transitions computes forward kinematics once per frame.
class PostureDistance {
 public:
  PostureDistance(const Clip& clip, PostureDistanceSettings settings = {});

  // Requires 0 <= a, b < clip frame count.
  PostureDifference between(int frameA, int frameB);

 private:
  const std::vector<Eigen::Vector3d>& centredPositions(int frame);

  const Clip& clip_;
  PostureDistanceSettings settings_;
  double scale_;  // 1 / restHeight (1 when the skeleton has no extent)
  std::vector<std::vector<Eigen::Vector3d>> cache_;  // per frame; empty until computed
  std::vector<Eigen::Vector3d> positions_;           // forward kinematics scratch
  std::vector<Eigen::Quaterniond> rotations_;
};

}  // namespace chaoreo
