#pragma once
// The scene of one or more clips at a frame, from the clips alone: postures, onion skins and
// floor trails. The editor's viewer (ui/viewer/scene_builder.h, which gathers the clips from
// its document) and the video export (render/playblast.h) both build their frames with it,
// so a video frame is the picture the viewer shows.

#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "core/motion/motion.h"
#include "render/clip_extent.h"
#include "render/render_scene.h"

namespace chaoreo {

// Colours of the characters, in order: the active clip, then the compared one.
glm::vec3 characterColor(int character);
// Onion skins: where the dancer was (cool blue) and where she goes (green).
inline constexpr glm::vec3 kPastGhost(0.45f, 0.62f, 1.0f);
inline constexpr glm::vec3 kFutureGhost(0.55f, 0.92f, 0.6f);

// Frame of `clip` at the same time as `frame` of a clip with `frameTime` seconds per frame.
int frameAtSameTime(const Clip& clip, int frame, double frameTime);

// One clip to show; a view of data the caller keeps alive while the scene is built.
struct SceneClip {
  const Clip* clip = nullptr;
  const ClipExtent* extent = nullptr;
  int trailBegin = 0;  // the floor trail covers these frames (clamped to the clip)
  int trailEnd = -1;   // -1: to the last frame
  // The dancer's own colour (Inspector); none: characterColor of her place on screen.
  std::optional<glm::vec3> color = std::nullopt;
};

struct SceneLook {
  bool onionSkins = false;
  int onionCount = 5;  // ghosts on each side of the current frame
  int onionStep = 10;  // frames between ghosts
  bool showTrail = true;
  bool sideBySide = true;  // later clips stand beside the first, not in its space
  bool showGrid = true;
  bool showShadows = true;
};

// Where each clip is shifted to (side-by-side layout), in order.
std::vector<glm::vec3> clipOffsets(const std::vector<SceneClip>& clips, bool sideBySide);

// `frame` is a frame of the first clip, `frameTime` its seconds per frame; the others show
// the same time. `highlightCharacter`/`highlightJoint` mark the picked joint (-1: none).
// An empty scene when there are no clips.
RenderScene buildClipScene(const std::vector<SceneClip>& clips, int frame, double frameTime,
                           const SceneLook& look, int highlightCharacter = -1,
                           int highlightJoint = -1);

}  // namespace chaoreo
