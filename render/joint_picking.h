#pragma once
// Which joint a click means: of the joints the mouse ray passes within a tolerance of (so
// small joints stay clickable), the one nearest the ray.

#include "render/orbit_camera.h"
#include "render/render_scene.h"

namespace chaoreo {

struct JointPick {
  int character = -1;  // index into RenderScene::characters; -1 when nothing was hit
  int joint = -1;      // skeleton joint index
};

JointPick pickJoint(const RenderScene& scene, const Ray& ray);

}  // namespace chaoreo
