#include "render/render_scene.h"

#include <cmath>

namespace chaoreo {

float niceGridStep(float bodyHeight) {
  const float target = bodyHeight > 0.0f ? bodyHeight * 0.25f : 0.5f;
  const float power = std::pow(10.0f, std::floor(std::log10(target)));
  const float mantissa = target / power;
  const float nice = mantissa < 1.5f ? 1.0f : mantissa < 3.5f ? 2.0f : mantissa < 7.5f ? 5.0f : 10.0f;
  return nice * power;
}

}  // namespace chaoreo
