#pragma once
// A simple figure for viewers: one capsule per bone (joint -> child joint, joint -> end
// site), in the rest pose, every vertex bound rigidly to the bone's parent joint.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/motion/skeleton.h"

namespace chaoreo {

struct CapsuleMesh {
  std::vector<Eigen::Vector3f> positions;  // rest-pose world space
  std::vector<Eigen::Vector3f> normals;    // unit length
  std::vector<std::uint16_t> joints;       // per vertex: the joint it follows
  std::vector<std::uint32_t> indices;      // triangles, counter-clockwise seen from outside
};

// Bones shorter than 1e-4 of the skeleton's rest height get no capsule (they would be
// degenerate). The radius is 3% of the rest height, at most 30% of the bone's length.
// Throws std::invalid_argument for more than 65535 joints (JOINTS_0 is 16-bit).
CapsuleMesh buildCapsuleMesh(const Skeleton& skeleton);

}  // namespace chaoreo
