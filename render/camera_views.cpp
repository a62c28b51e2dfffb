#include "render/camera_views.h"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

#include "render/body_framing.h"

namespace chaoreo {

bool placeCameraView(OrbitCamera& camera, CameraView view, const RenderScene& scene, float aspect) {
  OrbitCamera placed = camera;
  switch (view) {
    case CameraView::Front:
    case CameraView::Audience:
      placed.setAngles(0.0f, 0.0f);
      break;
    case CameraView::Side:
      placed.setAngles(90.0f, 0.0f);
      break;
    case CameraView::Top:
      placed.setAngles(0.0f, 89.0f);
      break;
  }
  if (!frameBodies(placed, scene, aspect)) return false;
  if (view == CameraView::Audience) {
    // A spectator stands back from the stage, farther than a close framing, with the eye at
    // eye height looking at the dancer: the floor recedes and the feet sit low in the view,
    // as seen from the first row standing.
    const float distance = placed.distance() * 1.6f;
    const float eyeHeight = scene.floorHeight + kEyeHeightOfStature * scene.bodyHeight;
    const float rise = std::clamp((eyeHeight - placed.target().y) / distance, -0.99f, 0.99f);
    placed.setDistance(distance);
    placed.setAngles(0.0f, glm::degrees(std::asin(rise)));
  }
  camera = placed;
  return true;
}

}  // namespace chaoreo
