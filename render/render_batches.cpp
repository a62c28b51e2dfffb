#include "render/render_batches.h"

#include <algorithm>
#include <cstddef>
#include <glm/gtx/quaternion.hpp>

namespace chaoreo {
namespace {

constexpr glm::vec3 kHighlight(1.0f, 0.86f, 0.3f);

// The onion-skin bone outline: thick below the parent joint, thinner at the child, as the
// solid spindle (makeBoneSpindle) looks from the side.
constexpr float kGhostRadiusAtParent = 0.8f;
constexpr float kGhostRadiusAtChild = 0.55f;
constexpr float kGhostMinimumBone = 0.05f;  // of the body height
// A see-through partner's shell: wide enough to show around a coinciding solid body, opaque
// enough to read as a dancer, not a ghost, where she stands apart.
constexpr float kShellRadius = 1.5f;
constexpr float kShellOpacity = 0.5f;

SolidInstance makeInstance(const glm::vec3& at, const glm::quat& rotation, const glm::vec3& scale,
                           const glm::vec4& color) {
  return {{at.x, at.y, at.z},
          {rotation.x, rotation.y, rotation.z, rotation.w},
          {scale.x, scale.y, scale.z},
          {color.r, color.g, color.b, color.a}};
}

// A solid along the segment: mesh +Y maps to from→to, radius `radius`.
SolidInstance segmentInstance(const glm::vec3& from, const glm::vec3& to, float radius,
                              const glm::vec4& color) {
  const glm::vec3 d = to - from;
  const float length = glm::length(d);
  const glm::quat rotation = glm::rotation(glm::vec3(0.0f, 1.0f, 0.0f), d / length);
  return makeInstance(from, rotation, glm::vec3(radius, length, radius), color);
}

SolidInstance sphereInstance(const glm::vec3& at, float radius, const glm::vec4& color) {
  return makeInstance(at, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), glm::vec3(radius), color);
}

CapsuleInstance capsuleInstance(const glm::vec3& from, const glm::vec3& to, float radiusFrom,
                                float radiusTo, bool roundEnds, const glm::vec4& color) {
  return {{from.x, from.y, from.z},
          {to.x, to.y, to.z},
          {radiusFrom, radiusTo, roundEnds ? 1.0f : 0.0f},
          {color.r, color.g, color.b, color.a}};
}

float boneRadius(const BoneSegment& bone, float bodyHeight) {
  return std::min(BodyProportions::boneRadius * bodyHeight,
                  BodyProportions::boneRadiusPerLength * glm::length(bone.to - bone.from));
}

// Marks where a range starts in `list`, then (close) how many were added since.
template <class List>
void openRange(InstanceRange& range, const List& list) {
  range.first = static_cast<int>(list.size());
}
template <class List>
void closeRange(InstanceRange& range, const List& list) {
  range.count = static_cast<int>(list.size()) - range.first;
}

}  // namespace

void buildBatches(const RenderScene& scene, RenderBatches& batches) {
  const float h = scene.bodyHeight;
  std::vector<SolidInstance>& solids = batches.solids;
  std::vector<CapsuleInstance>& capsules = batches.capsules;
  solids.clear();
  capsules.clear();

  openRange(batches.bones, solids);
  for (const auto& character : scene.characters) {
    if (character.seeThrough) continue;
    const glm::vec4 color(character.color, 1.0f);
    for (const auto& bone : character.pose.bones) {
      solids.push_back(segmentInstance(bone.from, bone.to, boneRadius(bone, h), color));
    }
  }
  closeRange(batches.bones, solids);
  openRange(batches.joints, solids);
  for (const auto& character : scene.characters) {
    const glm::vec4 jointColor(glm::mix(character.color, glm::vec3(0.95f), 0.55f), 1.0f);
    for (std::size_t j = 0; j < character.pose.joints.size(); ++j) {
      const bool highlighted = static_cast<int>(j) == character.highlightedJoint;
      if (character.seeThrough && !highlighted) continue;
      const float scale =
          j < character.pose.jointScale.size() ? character.pose.jointScale[j] : 1.0f;
      solids.push_back(sphereInstance(
          character.pose.joints[j], h * BodyProportions::jointRadius * (highlighted ? 1.9f : scale),
          highlighted ? glm::vec4(kHighlight, 1.0f) : jointColor));
    }
  }
  closeRange(batches.joints, solids);

  // Shadows of the live bodies: one flattened capsule per bone; its round ends cover the
  // joints, so the spheres need no shadow of their own.
  openRange(batches.shadows, capsules);
  if (scene.showShadows) {
    for (const auto& character : scene.characters) {
      for (const auto& bone : character.pose.bones) {
        const float radius = boneRadius(bone, h);
        capsules.push_back(capsuleInstance(bone.from, bone.to, radius, radius, true, {}));
      }
    }
  }
  closeRange(batches.shadows, capsules);
  // The path already danced is solid and drawn first; the path ahead fades out over it.
  for (const bool past : {true, false}) {
    InstanceRange& range = past ? batches.trailPast : batches.trailAhead;
    openRange(range, capsules);
    for (const auto& character : scene.characters) {
      const auto& trail = character.trail;
      const glm::vec4 color(glm::mix(character.color, glm::vec3(1.0f), past ? 0.25f : 0.6f),
                            past ? 0.95f : 0.35f);
      const float radius = h * BodyProportions::trailRadius;
      for (std::size_t i = 1; i < trail.size(); ++i) {
        if (glm::length(trail[i] - trail[i - 1]) < 1e-6f) continue;
        if ((static_cast<int>(i) <= character.trailCurrent) != past) continue;
        // Square ends: translucent segments must not overlap where they meet.
        capsules.push_back(capsuleInstance(trail[i - 1], trail[i], radius, radius, false, color));
      }
    }
    closeRange(range, capsules);
  }
  openRange(batches.ghostBones, capsules);
  for (const auto& character : scene.characters) {
    for (const auto& ghost : character.ghosts) {
      for (const auto& bone : ghost.pose.bones) {
        // Fingers, toes and eyes are left out of onion skins: at ghost opacity they are
        // clutter, and they are half of a hand-tracked skeleton's bones.
        if (glm::length(bone.to - bone.from) < kGhostMinimumBone * h) continue;
        const float radius = boneRadius(bone, h);
        capsules.push_back(capsuleInstance(bone.from, bone.to, radius * kGhostRadiusAtParent,
                                           radius * kGhostRadiusAtChild, true, ghost.color));
      }
    }
  }
  closeRange(batches.ghostBones, capsules);
  // Ghosts are bones only: their joint spheres would double the work and add nothing a
  // translucent silhouette needs.
  openRange(batches.shellBones, capsules);
  for (const auto& character : scene.characters) {
    if (!character.seeThrough) continue;
    const glm::vec4 color(character.color, kShellOpacity);
    for (const auto& bone : character.pose.bones) {
      const float radius = boneRadius(bone, h) * kShellRadius;
      capsules.push_back(capsuleInstance(bone.from, bone.to, radius, radius, true, color));
    }
  }
  closeRange(batches.shellBones, capsules);
}

RenderBatches buildBatches(const RenderScene& scene) {
  RenderBatches batches;
  buildBatches(scene, batches);
  return batches;
}

}  // namespace chaoreo
