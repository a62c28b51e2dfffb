#include "render/joint_picking.h"

#include <glm/geometric.hpp>
#include <limits>

namespace chaoreo {

JointPick pickJoint(const RenderScene& scene, const Ray& ray) {
  // Generous: three times the drawn radius, since joint spheres are only a few pixels wide.
  const float radius = scene.bodyHeight * BodyProportions::jointRadius * 3.0f;
  JointPick best;
  float bestMiss = std::numeric_limits<float>::max();
  for (std::size_t c = 0; c < scene.characters.size(); ++c) {
    const auto& joints = scene.characters[c].pose.joints;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const glm::vec3 toJoint = joints[j] - ray.origin;
      const float depth = glm::dot(toJoint, ray.direction);
      if (depth <= 0.0f) continue;
      const float miss = glm::length(toJoint - depth * ray.direction);
      // The joint nearest the mouse ray wins (the eyes are in front of the head, yet a click
      // on the head means the head).
      if (miss <= radius && miss < bestMiss) {
        bestMiss = miss;
        best = {static_cast<int>(c), static_cast<int>(j)};
      }
    }
  }
  return best;
}

}  // namespace chaoreo
