#include "render/primitive_mesh.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace chaoreo {
namespace {

std::uint16_t index(std::size_t i) { return static_cast<std::uint16_t>(i); }

void addCap(PrimitiveMesh& mesh, float y, float radius, int slices, bool top) {
  const std::size_t centre = mesh.vertices.size();
  const glm::vec3 normal(0.0f, top ? 1.0f : -1.0f, 0.0f);
  mesh.vertices.push_back({{0.0f, y, 0.0f}, normal});
  for (int s = 0; s <= slices; ++s) {
    const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(slices);
    mesh.vertices.push_back({{radius * std::sin(a), y, radius * std::cos(a)}, normal});
  }
  for (int s = 0; s < slices; ++s) {
    const std::size_t a = centre + 1 + static_cast<std::size_t>(s);
    if (top) {
      mesh.indices.insert(mesh.indices.end(), {index(centre), index(a), index(a + 1)});
    } else {
      mesh.indices.insert(mesh.indices.end(), {index(centre), index(a + 1), index(a)});
    }
  }
}

}  // namespace

PrimitiveMesh makeSphere(int slices, int stacks) {
  PrimitiveMesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const float phi = glm::pi<float>() * static_cast<float>(i) / static_cast<float>(stacks);
    for (int s = 0; s <= slices; ++s) {
      const float theta = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(slices);
      const glm::vec3 p(std::sin(phi) * std::sin(theta), std::cos(phi),
                        std::sin(phi) * std::cos(theta));
      mesh.vertices.push_back({p, p});
    }
  }
  const std::size_t row = static_cast<std::size_t>(slices) + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int s = 0; s < slices; ++s) {
      const std::size_t a = static_cast<std::size_t>(i) * row + static_cast<std::size_t>(s);
      const std::size_t b = a + row;
      mesh.indices.insert(mesh.indices.end(),
                          {index(a), index(b), index(a + 1), index(a + 1), index(b), index(b + 1)});
    }
  }
  return mesh;
}

PrimitiveMesh makeLathe(std::span<const float> heights, std::span<const float> radii, int slices) {
  PrimitiveMesh mesh;
  const std::size_t rings = std::min(heights.size(), radii.size());
  const std::size_t row = static_cast<std::size_t>(slices) + 1;
  for (std::size_t i = 0; i < rings; ++i) {
    // The profile's slope tilts the normal; average the slopes of the two neighbouring spans.
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = i + 1 == rings ? i : i + 1;
    const float slope = (radii[hi] - radii[lo]) / std::max(heights[hi] - heights[lo], 1e-6f);
    for (int s = 0; s <= slices; ++s) {
      const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(slices);
      const glm::vec3 radial(std::sin(a), 0.0f, std::cos(a));
      mesh.vertices.push_back({radial * radii[i] + glm::vec3(0.0f, heights[i], 0.0f),
                               glm::normalize(radial + glm::vec3(0.0f, -slope, 0.0f))});
    }
  }
  for (std::size_t i = 0; i + 1 < rings; ++i) {
    for (int s = 0; s < slices; ++s) {
      const std::size_t a = i * row + static_cast<std::size_t>(s);
      const std::size_t b = a + row;
      mesh.indices.insert(mesh.indices.end(),
                          {index(a), index(a + 1), index(b), index(a + 1), index(b + 1), index(b)});
    }
  }
  if (rings > 0) {
    addCap(mesh, heights[0], radii[0], slices, false);
    addCap(mesh, heights[rings - 1], radii[rings - 1], slices, true);
  }
  return mesh;
}

PrimitiveMesh makeBoneSpindle(int slices) {
  const float heights[] = {0.0f, 0.2f, 0.6f, 1.0f};
  const float radii[] = {0.6f, 1.0f, 0.78f, 0.5f};
  return makeLathe(heights, radii, slices);
}

PrimitiveMesh makeGhostSpindle(int slices) {
  const float heights[] = {0.0f, 0.2f, 1.0f};
  const float radii[] = {0.6f, 1.0f, 0.5f};
  return makeLathe(heights, radii, slices);
}

PrimitiveMesh makeTube(int slices) {
  const float heights[] = {0.0f, 1.0f};
  const float radii[] = {1.0f, 1.0f};
  return makeLathe(heights, radii, slices);
}

}  // namespace chaoreo
