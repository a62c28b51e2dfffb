#include "core/motion/forward_kinematics.h"

#include <cassert>

namespace chaoreo {

Posture restPosture(const Skeleton& skeleton) {
  Posture p;
  p.rotations.assign(skeleton.joints.size(), Eigen::Quaterniond::Identity());
  p.translations.reserve(skeleton.joints.size());
  for (const Joint& j : skeleton.joints) p.translations.push_back(j.offset);
  return p;
}

WorldPose forwardKinematics(const Skeleton& skeleton, const Posture& posture) {
  const std::size_t n = skeleton.joints.size();
  assert(posture.rotations.size() == n && posture.translations.size() == n);
  WorldPose pose;
  pose.jointPositions.resize(n);
  pose.jointRotations.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent < 0) {
      pose.jointPositions[j] = posture.translations[j];
      pose.jointRotations[j] = posture.rotations[j];
    } else {
      assert(static_cast<std::size_t>(parent) < j);
      const Eigen::Quaterniond& parentRotation = pose.jointRotations[parent];
      pose.jointPositions[j] = pose.jointPositions[parent] + parentRotation * posture.translations[j];
      pose.jointRotations[j] = parentRotation * posture.rotations[j];
    }
  }
  pose.endSitePositions.reserve(skeleton.endSites.size());
  for (const EndSite& site : skeleton.endSites) {
    pose.endSitePositions.push_back(pose.jointPositions[site.joint] +
                                    pose.jointRotations[site.joint] * site.offset);
  }
  return pose;
}

}  // namespace chaoreo
