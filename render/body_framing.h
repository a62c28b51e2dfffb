#pragma once
// Where the camera looks: the viewer's "frame the dancers" (F) and the video export's camera,
// which starts from the same framing and then follows the dancer across the floor.

#include <glm/vec3.hpp>
#include <vector>

#include "render/orbit_camera.h"
#include "render/render_scene.h"

namespace chaoreo {

// Keeps the camera's angles and places its target and distance so the scene's bodies stand
// whole in the view, floor contact and some air above the head included. False (camera
// unchanged) when the scene has no bones.
bool frameBodies(OrbitCamera& camera, const RenderScene& scene, float aspect);

// A camera that keeps the framing it was given at `startFrame` and slides with the dancer:
// the target moves over the floor with the root's path, smoothed over about a second so
// the hips' sway does not shake the picture. Height, angles and distance stay.
class FollowCamera {
 public:
  // `rootPath`: the root's world position at each frame of the followed clip.
  // `smoothingFrames`: half-width of the moving average (0: follow the root exactly).
  FollowCamera(const OrbitCamera& framed, std::vector<glm::vec3> rootPath, int startFrame,
               int smoothingFrames);
  OrbitCamera at(int frame) const;

 private:
  glm::vec3 smoothedRoot(int frame) const;

  OrbitCamera framed_;
  std::vector<glm::vec3> rootPath_;
  int smoothing_;
  glm::vec3 startRoot_{0.0f};
};

}  // namespace chaoreo
