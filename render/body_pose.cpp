#include "render/body_pose.h"

#include <algorithm>

namespace chaoreo {
namespace {

glm::vec3 toGlm(const Eigen::Vector3d& v, const glm::vec3& offset) {
  return glm::vec3(static_cast<float>(v.x()), static_cast<float>(v.y()),
                   static_cast<float>(v.z())) +
         offset;
}

void addBone(BodyPose& pose, const glm::vec3& from, const glm::vec3& to) {
  // Zero-length bones (coincident joints, common in CMU files) would draw as a degenerate
  // solid with NaN orientation.
  const glm::vec3 d = to - from;
  if (d.x * d.x + d.y * d.y + d.z * d.z > 1e-12f) pose.bones.push_back({from, to});
}

}  // namespace

BodyPose bodyPoseFrom(const Skeleton& skeleton, const WorldPose& world, const glm::vec3& offset) {
  BodyPose pose;
  pose.joints.reserve(world.jointPositions.size());
  for (const auto& p : world.jointPositions) pose.joints.push_back(toGlm(p, offset));
  pose.bones.reserve(skeleton.joints.size() + skeleton.endSites.size());
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent >= 0) addBone(pose, pose.joints[parent], pose.joints[j]);
  }
  const float height = std::max(static_cast<float>(skeleton.restHeight()), 1e-6f);
  pose.jointScale.assign(pose.joints.size(), 1.0f);
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const float length = static_cast<float>(skeleton.joints[j].offset.norm());
    if (skeleton.joints[j].parent >= 0) {
      pose.jointScale[j] = std::clamp(length / (0.12f * height), 0.3f, 1.0f);
    }
  }
  for (std::size_t e = 0; e < skeleton.endSites.size() && e < world.endSitePositions.size(); ++e) {
    const int joint = skeleton.endSites[e].joint;
    addBone(pose, pose.joints[joint], toGlm(world.endSitePositions[e], offset));
  }
  return pose;
}

BodyPose bodyPoseAt(const Clip& clip, int frame, const glm::vec3& offset) {
  if (clip.motion.frameCount() == 0 || clip.motion.jointCount() != clip.skeleton.jointCount()) {
    return bodyPoseFrom(clip.skeleton, forwardKinematics(clip.skeleton, restPosture(clip.skeleton)),
                        offset);
  }
  const int f = std::clamp(frame, 0, clip.motion.frameCount() - 1);
  return bodyPoseFrom(clip.skeleton,
                      forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, f)),
                      offset);
}

}  // namespace chaoreo
