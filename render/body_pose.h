#pragma once
// One posture as the renderer sees it: joint points and bone segments in world space,
// already converted to the float vectors OpenGL wants.

#include <glm/vec3.hpp>
#include <vector>

#include "core/motion/forward_kinematics.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct BoneSegment {
  glm::vec3 from{0.0f};  // parent end
  glm::vec3 to{0.0f};    // child end
};

struct BodyPose {
  std::vector<glm::vec3> joints;    // one per skeleton joint, same order, world space
  std::vector<BoneSegment> bones;   // parent→child and joint→end site; zero-length ones left out
  // Per joint, in (0, 1]: joints at the end of short bones (fingers, toes) are drawn smaller,
  // so hands do not turn into clusters of balls.
  std::vector<float> jointScale;
};

// Converts forward-kinematics output; `offset` shifts the whole body (side-by-side layout).
BodyPose bodyPoseFrom(const Skeleton& skeleton, const WorldPose& world,
                      const glm::vec3& offset = glm::vec3(0.0f));

// Forward kinematics of frame `frame` of `clip` (clamped into [0, frameCount)), converted.
// A clip without frames gives the rest pose.
BodyPose bodyPoseAt(const Clip& clip, int frame, const glm::vec3& offset = glm::vec3(0.0f));

}  // namespace chaoreo
