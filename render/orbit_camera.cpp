#include "render/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace chaoreo {

glm::vec3 OrbitCamera::eye() const {
  const float yaw = glm::radians(yaw_);
  const float pitch = glm::radians(pitch_);
  const glm::vec3 offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                         std::cos(pitch) * std::cos(yaw));
  return target_ + offset * distance_;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target_, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  // Near and far follow the distance so depth precision stays good at any zoom.
  return glm::perspective(glm::radians(fovY_), std::max(aspect, 1e-3f), distance_ * 0.01f,
                          distance_ * 100.0f);
}

void OrbitCamera::setAngles(float yawDegrees, float pitchDegrees) {
  yaw_ = std::fmod(yawDegrees, 360.0f);
  pitch_ = std::clamp(pitchDegrees, -89.0f, 89.0f);
}

void OrbitCamera::setDistance(float distance) { distance_ = std::clamp(distance, 1e-3f, 1e6f); }

void OrbitCamera::orbit(float yawDeltaDegrees, float pitchDeltaDegrees) {
  setAngles(yaw_ + yawDeltaDegrees, pitch_ + pitchDeltaDegrees);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, int viewportHeightPixels) {
  const float worldPerPixel = 2.0f * distance_ * std::tan(glm::radians(fovY_) * 0.5f) /
                              static_cast<float>(std::max(viewportHeightPixels, 1));
  const glm::vec3 forward = glm::normalize(target_ - eye());
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, forward);
  target_ += (-dxPixels * right + dyPixels * up) * worldPerPixel;
}

void OrbitCamera::zoom(float factor) { setDistance(distance_ * factor); }

void OrbitCamera::frame(const glm::vec3& boxMin, const glm::vec3& boxMax, float aspect) {
  target_ = (boxMin + boxMax) * 0.5f;
  const float radius = std::max(glm::length(boxMax - boxMin) * 0.5f, 1e-3f);
  // Fit the bounding sphere into the narrower of the two fields of view, with a margin.
  const float halfY = glm::radians(fovY_) * 0.5f;
  const float halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-3f));
  const float half = std::min(halfX, halfY);
  setDistance(radius * 1.08f / std::sin(half));
}

Ray OrbitCamera::rayThrough(const glm::vec2& pixel, const glm::ivec2& viewport) const {
  const float aspect = static_cast<float>(viewport.x) / static_cast<float>(std::max(viewport.y, 1));
  const glm::mat4 inverse = glm::inverse(projection(aspect) * view());
  const float x = 2.0f * pixel.x / static_cast<float>(std::max(viewport.x, 1)) - 1.0f;
  const float y = 1.0f - 2.0f * pixel.y / static_cast<float>(std::max(viewport.y, 1));
  glm::vec4 nearPoint = inverse * glm::vec4(x, y, -1.0f, 1.0f);
  glm::vec4 farPoint = inverse * glm::vec4(x, y, 1.0f, 1.0f);
  nearPoint /= nearPoint.w;
  farPoint /= farPoint.w;
  return {glm::vec3(nearPoint), glm::normalize(glm::vec3(farPoint - nearPoint))};
}

glm::vec3 OrbitCamera::project(const glm::vec3& world, const glm::ivec2& viewport) const {
  const float aspect = static_cast<float>(viewport.x) / static_cast<float>(std::max(viewport.y, 1));
  glm::vec4 clip = projection(aspect) * view() * glm::vec4(world, 1.0f);
  clip /= clip.w;
  return {(clip.x * 0.5f + 0.5f) * static_cast<float>(viewport.x),
          (0.5f - clip.y * 0.5f) * static_cast<float>(viewport.y), clip.z * 0.5f + 0.5f};
}

}  // namespace chaoreo
