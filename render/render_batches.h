#pragma once
// What the renderer submits for one frame, built on the CPU from a RenderScene and nothing
// else: one instance per bone spindle and joint sphere, one capsule quad per shadow, trail
// segment and onion-skin bone, grouped into the ranges the GL passes draw (each range is one
// instanced draw call). Pure: no OpenGL, so it is tested on its own (tests/render/).

#include <vector>

#include "render/render_scene.h"

namespace chaoreo {

// One instanced solid: translation, rotation (quaternion x, y, z, w), scale, colour. The
// layout is the vertex attributes of resources/shaders/solid.vert.
struct SolidInstance {
  float translation[3];
  float rotation[4];
  float scale[3];
  float color[4];
};

// One capsule quad: a segment, its radius at each end, whether the ends are rounded. The
// layout is the vertex attributes of resources/shaders/capsule.vert.
struct CapsuleInstance {
  float from[3];
  float to[3];
  float shape[3];  // radius at `from`, radius at `to`, 1 = round ends (0: cut square)
  float color[4];
};

// Instances [first, first + count) of one list.
struct InstanceRange {
  int first = 0;
  int count = 0;
};

struct RenderBatches {
  std::vector<SolidInstance> solids;
  std::vector<CapsuleInstance> capsules;
  InstanceRange bones, joints;                               // in solids
  InstanceRange shadows, trailPast, trailAhead, ghostBones;  // in capsules
  InstanceRange shellBones;  // in capsules: see-through characters' bodies

  int instanceCount() const { return static_cast<int>(solids.size() + capsules.size()); }
};

// The frame's instances. Shadows only when scene.showShadows; ghosts are bones only, and
// bones shorter than 5% of the body height (fingers, toes, eyes) are left out of them. A
// see-through character is shell capsules only (plus its highlighted joint, solid).
RenderBatches buildBatches(const RenderScene& scene);

// Fills `batches` in place, reusing its lists' memory (the renderer calls this every frame).
void buildBatches(const RenderScene& scene, RenderBatches& batches);

}  // namespace chaoreo
