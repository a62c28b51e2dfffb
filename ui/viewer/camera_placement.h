#pragma once
// Where the 3D view's camera is, as a project keeps it (ViewState.editor["camera"]), so a
// reopened project shows the dance from where the user left it (issue 18: "The camera is not
// restored on reopen"). Read back with the care of any file input: the project file is the
// user's, and an edited or damaged value must not turn the view into NaNs.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <optional>

namespace chaoreo {

struct CameraPlacement {
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  float yawDegrees = 35.0f;
  float pitchDegrees = 12.0f;
  float distance = 5.0f;
  // While following the dancer, the target's offset from her (x, z): where she stands in view.
  glm::vec2 followOffset{0.0f};

  bool operator==(const CameraPlacement&) const = default;
};

nlohmann::json cameraPlacementToJson(const CameraPlacement& placement);
// None when `value` is not a placement this editor wrote: a missing or non-numeric field, a
// non-finite number, a value past ±1e6, a distance not above 0.
std::optional<CameraPlacement> cameraPlacementFromJson(const nlohmann::json& value);

}  // namespace chaoreo
