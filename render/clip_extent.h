#pragma once
// Where a clip's body goes over the whole take: the floor it stands on and the box it
// moves in. The viewer frames the camera and places the ground from it.

#include <glm/vec3.hpp>
#include <vector>

#include "core/motion/motion.h"

namespace chaoreo {

struct ClipExtent {
  float floorHeight = 0.0f;    // lowest point (joint or end site) over the sampled frames
  glm::vec3 boxMin{0.0f};      // all joints over the sampled frames
  glm::vec3 boxMax{0.0f};
  float bodyHeight = 1.0f;     // the skeleton's rest height (never zero)
  std::vector<glm::vec3> rootPath;  // world position of the root joint at every frame
};

// Samples every `stride`-th frame (and the last); costs one forward kinematics per sample.
// The root path covers every frame (the root's world position is its local translation).
ClipExtent measureClipExtent(const Clip& clip, int stride = 4);

}  // namespace chaoreo
