#pragma once
// A turntable camera around a target point, the usual navigation of animation tools:
// orbit (yaw about the vertical axis, pitch), pan in the view plane, zoom towards the target.
// Y is up, as in BVH.

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace chaoreo {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

class OrbitCamera {
 public:
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  glm::vec3 eye() const;

  glm::vec3 target() const { return target_; }
  float yawDegrees() const { return yaw_; }
  float pitchDegrees() const { return pitch_; }
  float distance() const { return distance_; }
  float fieldOfViewDegrees() const { return fovY_; }

  void setTarget(const glm::vec3& target) { target_ = target; }
  void setAngles(float yawDegrees, float pitchDegrees);
  void setDistance(float distance);

  // Pitch is kept within ±89° so the view never flips.
  void orbit(float yawDeltaDegrees, float pitchDeltaDegrees);
  // Moves target and eye together so that a point on the target plane follows the mouse.
  void pan(float dxPixels, float dyPixels, int viewportHeightPixels);
  // factor < 1 moves closer.
  void zoom(float factor);
  // Keeps the angles and places the target and distance so that the box fills the view.
  void frame(const glm::vec3& boxMin, const glm::vec3& boxMax, float aspect);

  // The world-space ray through a pixel (origin top-left, as Qt gives mouse positions).
  Ray rayThrough(const glm::vec2& pixel, const glm::ivec2& viewport) const;
  // Pixel position of a world point (origin top-left); z < 0 or > 1 when off the depth range.
  glm::vec3 project(const glm::vec3& world, const glm::ivec2& viewport) const;

 private:
  glm::vec3 target_{0.0f, 1.0f, 0.0f};
  float yaw_ = 35.0f;
  float pitch_ = 12.0f;
  float distance_ = 5.0f;
  float fovY_ = 35.0f;
};

}  // namespace chaoreo
