#include "ui/viewer/camera_placement.h"

#include <cmath>

namespace chaoreo {
namespace {

constexpr double kMaxCoordinate = 1e6;

std::optional<float> number(const nlohmann::json& value, const char* key) {
  const auto it = value.find(key);
  if (it == value.end() || !it->is_number()) return std::nullopt;
  const double x = it->get<double>();
  if (!std::isfinite(x) || std::abs(x) > kMaxCoordinate) return std::nullopt;
  return static_cast<float>(x);
}

}  // namespace

nlohmann::json cameraPlacementToJson(const CameraPlacement& p) {
  return {{"targetX", p.target.x},
          {"targetY", p.target.y},
          {"targetZ", p.target.z},
          {"yaw", p.yawDegrees},
          {"pitch", p.pitchDegrees},
          {"distance", p.distance},
          {"followOffsetX", p.followOffset.x},
          {"followOffsetZ", p.followOffset.y}};
}

std::optional<CameraPlacement> cameraPlacementFromJson(const nlohmann::json& value) {
  if (!value.is_object()) return std::nullopt;
  const auto tx = number(value, "targetX"), ty = number(value, "targetY"),
             tz = number(value, "targetZ"), yaw = number(value, "yaw"),
             pitch = number(value, "pitch"), distance = number(value, "distance"),
             fx = number(value, "followOffsetX"), fz = number(value, "followOffsetZ");
  if (!tx || !ty || !tz || !yaw || !pitch || !distance || !fx || !fz) return std::nullopt;
  if (!(*distance > 0.0f)) return std::nullopt;
  CameraPlacement p;
  p.target = {*tx, *ty, *tz};
  p.yawDegrees = *yaw;  // OrbitCamera wraps yaw and keeps pitch within ±89°
  p.pitchDegrees = *pitch;
  p.distance = *distance;
  p.followOffset = {*fx, *fz};
  return p;
}

}  // namespace chaoreo
