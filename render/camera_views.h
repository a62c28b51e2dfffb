#pragma once
// The standard views of an animation tool (Blender's numpad 1/3/7, Cascadeur's view cube)
// plus the one a choreographer needs most: the audience's. The stage's front is +Z, where
// the editor's first camera stands; Y is up.

#include "render/orbit_camera.h"
#include "render/render_scene.h"

namespace chaoreo {

enum class CameraView {
  Front,    // from the front of the stage, level: looks along -Z
  Side,     // from the stage's right (+X), level: looks along -X
  Top,      // from above: looks down -Y (89°, the orbit camera's limit)
  Audience  // from the front, farther off, the eye at a standing person's eye height
};

// A standing person's eyes sit at about 93% of their height (anthropometric tables).
inline constexpr float kEyeHeightOfStature = 0.93f;

// Turns `camera` to `view` and frames the scene's bodies whole in it (as frameBodies does).
// False (camera unchanged) when the scene has no bones.
bool placeCameraView(OrbitCamera& camera, CameraView view, const RenderScene& scene, float aspect);

}  // namespace chaoreo
