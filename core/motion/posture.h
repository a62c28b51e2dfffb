#pragma once
// One frame of a body: local rotation and local translation of every joint.

#include <Eigen/Geometry>
#include <vector>

namespace chaoreo {

struct Skeleton;

struct Posture {
  std::vector<Eigen::Quaterniond> rotations;   // local, per joint
  std::vector<Eigen::Vector3d> translations;  // local, per joint (offset or animated)
};

// Every joint at identity rotation and its rest offset.
Posture restPosture(const Skeleton& skeleton);

}  // namespace chaoreo
