#include "render/clip_scene.h"

#include <algorithm>
#include <cmath>

namespace chaoreo {
namespace {

void addGhosts(CharacterView& view, const Clip& clip, int frame, const SceneLook& look,
               const glm::vec3& offset) {
  const int count = std::max(look.onionCount, 0);
  const int step = std::max(look.onionStep, 1);
  // Farthest first, so nearer ghosts blend over farther ones.
  for (int k = count; k >= 1; --k) {
    const float opacity =
        0.06f + 0.3f * (1.0f - static_cast<float>(k - 1) / static_cast<float>(count));
    for (int direction : {-1, 1}) {
      const int ghostFrame = frame + direction * k * step;
      if (ghostFrame < 0 || ghostFrame >= clip.motion.frameCount()) continue;
      view.ghosts.push_back({bodyPoseAt(clip, ghostFrame, offset),
                             glm::vec4(direction < 0 ? kPastGhost : kFutureGhost, opacity)});
    }
  }
}

void addTrail(CharacterView& view, const SceneClip& shown, int frame, float floorHeight, float lift,
              const glm::vec3& offset) {
  const auto& path = shown.extent->rootPath;
  if (path.empty()) return;
  const int last = static_cast<int>(path.size()) - 1;
  const int begin = std::clamp(shown.trailBegin, 0, last);
  const int end = std::clamp(shown.trailEnd < 0 ? last : shown.trailEnd, begin, last);
  // About 400 segments whatever the clip's length and rate: smooth, and cheap to draw.
  const int stride = std::max(1, (end - begin) / 400);
  view.trailCurrent = 0;
  for (int f = begin; f <= end; f += stride) {
    // The floor pattern: the root's path projected onto the floor, as choreographers draw it.
    view.trail.emplace_back(path[f].x + offset.x, floorHeight + lift, path[f].z + offset.z);
    if (f <= frame) view.trailCurrent = static_cast<int>(view.trail.size()) - 1;
  }
}

}  // namespace

glm::vec3 characterColor(int character) {
  // Orange, magenta and violet: hues apart from each other and from the onion skins' blue and
  // green (the partner used to be cyan, read as one more blue ghost).
  static const glm::vec3 colors[] = {
      {0.93f, 0.56f, 0.26f}, {0.90f, 0.36f, 0.66f}, {0.66f, 0.44f, 0.92f}};
  return colors[static_cast<std::size_t>(character) % 3];
}

int frameAtSameTime(const Clip& clip, int frame, double frameTime) {
  const double t = clip.motion.frameTime() > 0.0 ? clip.motion.frameTime() : frameTime;
  const int f = static_cast<int>(std::lround(frame * frameTime / t));
  return std::clamp(f, 0, std::max(clip.motion.frameCount() - 1, 0));
}

std::vector<glm::vec3> clipOffsets(const std::vector<SceneClip>& clips, bool sideBySide) {
  std::vector<glm::vec3> offsets;
  float nextLeft = 0.0f;
  for (const SceneClip& shown : clips) {
    const ClipExtent& extent = *shown.extent;
    if (offsets.empty() || !sideBySide) {
      offsets.emplace_back(0.0f);
    } else {
      // Place this clip's box just right of the previous one, with a body's width between.
      offsets.emplace_back(nextLeft - extent.boxMin.x + extent.bodyHeight * 0.4f, 0.0f, 0.0f);
    }
    nextLeft = extent.boxMax.x + offsets.back().x;
  }
  return offsets;
}

RenderScene buildClipScene(const std::vector<SceneClip>& clips, int frame, double frameTime,
                           const SceneLook& look, int highlightCharacter, int highlightJoint) {
  RenderScene scene;
  scene.showGrid = look.showGrid;
  scene.showShadows = look.showShadows;
  if (clips.empty()) return scene;
  scene.bodyHeight = clips.front().extent->bodyHeight;
  scene.floorHeight = clips.front().extent->floorHeight;
  for (const SceneClip& shown : clips) {
    scene.floorHeight = std::min(scene.floorHeight, shown.extent->floorHeight);
  }
  const std::vector<glm::vec3> offsets = clipOffsets(clips, look.sideBySide);
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const Clip& clip = *clips[c].clip;
    const int shownFrame = c == 0 ? frame : frameAtSameTime(clip, frame, frameTime);
    CharacterView view;
    view.color = clips[c].color.value_or(characterColor(static_cast<int>(c)));
    view.pose = bodyPoseAt(clip, shownFrame, offsets[c]);
    // Sharing the first dancer's space, a partner is a shell around her, never hidden in her.
    view.seeThrough = c > 0 && !look.sideBySide;
    if (highlightCharacter == static_cast<int>(c)) view.highlightedJoint = highlightJoint;
    if (look.onionSkins) addGhosts(view, clip, shownFrame, look, offsets[c]);
    if (look.showTrail) {
      addTrail(view, clips[c], shownFrame, scene.floorHeight,
               scene.bodyHeight * BodyProportions::trailRadius, offsets[c]);
    }
    scene.characters.push_back(std::move(view));
  }
  const auto& root = scene.characters.front().pose.joints;
  if (!root.empty()) scene.focus = glm::vec3(root.front().x, scene.floorHeight, root.front().z);
  return scene;
}

}  // namespace chaoreo
