#pragma once
// Small triangle meshes the renderer instances: a joint sphere, a bone spindle, a tube.
// Built on the CPU so their shape can be tested without a GPU.

#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace chaoreo {

struct MeshVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
};

struct PrimitiveMesh {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint16_t> indices;  // triangles, counter-clockwise seen from outside
};

// Unit sphere at the origin.
PrimitiveMesh makeSphere(int slices, int stacks);

// A surface of revolution about +Y for y in [0, 1]; `radii[i]` is the radius at height
// `heights[i]` (heights increasing from 0 to 1). Ends are closed with flat caps.
PrimitiveMesh makeLathe(std::span<const float> heights, std::span<const float> radii, int slices);

// The bone shape: thick just below the parent joint, tapering towards the child.
PrimitiveMesh makeBoneSpindle(int slices);
// The same outline with fewer rings, for translucent onion skins where detail is not seen.
PrimitiveMesh makeGhostSpindle(int slices);

// Constant radius 1, for trails.
PrimitiveMesh makeTube(int slices);

}  // namespace chaoreo
