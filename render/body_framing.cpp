#include "render/body_framing.h"

#include <algorithm>
#include <glm/common.hpp>

namespace chaoreo {

bool frameBodies(OrbitCamera& camera, const RenderScene& scene, float aspect) {
  bool first = true;
  glm::vec3 low(0.0f), high(0.0f);
  for (const auto& character : scene.characters) {
    for (const auto& bone : character.pose.bones) {
      for (const glm::vec3& p : {bone.from, bone.to}) {
        low = first ? p : glm::min(low, p);
        high = first ? p : glm::max(high, p);
        first = false;
      }
    }
  }
  if (first) return false;
  // Stand the box on the floor and keep some air above the head, so the dancer is framed
  // whole with the contact shadow in view.
  low.y = std::min(low.y, scene.floorHeight);
  high.y = std::max(high.y, low.y + scene.bodyHeight);
  camera.frame(low, high, aspect);
  return true;
}

FollowCamera::FollowCamera(const OrbitCamera& framed, std::vector<glm::vec3> rootPath,
                           int startFrame, int smoothingFrames)
    : framed_(framed), rootPath_(std::move(rootPath)), smoothing_(std::max(smoothingFrames, 0)) {
  startRoot_ = smoothedRoot(startFrame);
}

glm::vec3 FollowCamera::smoothedRoot(int frame) const {
  if (rootPath_.empty()) return glm::vec3(0.0f);
  const int last = static_cast<int>(rootPath_.size()) - 1;
  const int centre = std::clamp(frame, 0, last);
  glm::vec3 sum(0.0f);
  int count = 0;
  for (int f = std::max(centre - smoothing_, 0); f <= std::min(centre + smoothing_, last); ++f) {
    sum += rootPath_[static_cast<std::size_t>(f)];
    ++count;
  }
  return sum / static_cast<float>(count);
}

OrbitCamera FollowCamera::at(int frame) const {
  OrbitCamera camera = framed_;
  const glm::vec3 moved = smoothedRoot(frame) - startRoot_;
  // Over the floor only: a jump or a drop to the floor should be seen, not followed.
  camera.setTarget(framed_.target() + glm::vec3(moved.x, 0.0f, moved.z));
  return camera;
}

}  // namespace chaoreo
