#include "render/clip_extent.h"

#include <algorithm>
#include <glm/common.hpp>

#include "render/body_pose.h"

namespace chaoreo {

ClipExtent measureClipExtent(const Clip& clip, int stride) {
  ClipExtent extent;
  const double rest = clip.skeleton.restHeight();
  extent.bodyHeight = rest > 1e-9 ? static_cast<float>(rest) : 1.0f;
  const int frames = std::max(clip.motion.frameCount(), 1);
  bool first = true;
  auto include = [&](const glm::vec3& p) {
    extent.boxMin = first ? p : glm::min(extent.boxMin, p);
    extent.boxMax = first ? p : glm::max(extent.boxMax, p);
    first = false;
  };
  for (int f = 0; f < frames; f += std::max(stride, 1)) {
    const BodyPose pose = bodyPoseAt(clip, f);
    for (const auto& p : pose.joints) include(p);
    for (const auto& bone : pose.bones) include(bone.to);
    if (f + stride >= frames && f != frames - 1) f = frames - 1 - stride;  // sample the last too
  }
  extent.floorHeight = extent.boxMin.y;
  if (clip.skeleton.jointCount() > 0 && clip.motion.jointCount() == clip.skeleton.jointCount()) {
    extent.rootPath.reserve(static_cast<std::size_t>(clip.motion.frameCount()));
    for (int f = 0; f < clip.motion.frameCount(); ++f) {
      const Eigen::Vector3d p = clip.motion.localTranslation(clip.skeleton, 0, f);
      extent.rootPath.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z()));
    }
  }
  return extent;
}

}  // namespace chaoreo
