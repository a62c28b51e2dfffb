#pragma once
// What one frame of the viewer shows, as plain data: the renderer draws it, the picker
// hit-tests it, tests compare it with the model. Built by the editor from its document.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "render/body_pose.h"

namespace chaoreo {

struct GhostPose {
  BodyPose pose;
  glm::vec4 color{1.0f};  // alpha is the ghost's opacity
};

struct CharacterView {
  BodyPose pose;                   // the posture at the current frame
  glm::vec3 color{0.9f, 0.55f, 0.25f};
  std::vector<GhostPose> ghosts;   // onion skins, drawn translucent in the order given
  std::vector<glm::vec3> trail;    // root positions along the play range
  int trailCurrent = 0;            // index into trail of the current frame; the past is brighter
  int highlightedJoint = -1;       // the picked joint, drawn larger and in the highlight colour
  // Drawn as a see-through shell a little wider than a body, not as a solid: a partner who
  // shares the first dancer's space stays visible where their bodies coincide (a variation
  // compared with its own take matches it for whole runs) and shows the first through her.
  bool seeThrough = false;
};

struct RenderScene {
  std::vector<CharacterView> characters;
  float floorHeight = 0.0f;
  float bodyHeight = 1.7f;  // scales bone thickness, joint size and grid spacing
  glm::vec3 focus{0.0f};    // the ground grid fades out around this point
  bool showGrid = true;
  bool showShadows = true;
};

// Proportions shared by the renderer and the picker, relative to RenderScene::bodyHeight.
struct BodyProportions {
  static constexpr float jointRadius = 0.018f;
  static constexpr float boneRadius = 0.026f;
  static constexpr float boneRadiusPerLength = 0.2f;  // short bones (fingers) stay slim
  static constexpr float trailRadius = 0.006f;
};

// A grid spacing of 1, 2 or 5 times a power of ten, about a quarter of the body height.
float niceGridStep(float bodyHeight);

}  // namespace chaoreo
