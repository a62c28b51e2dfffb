#include "core/io/export_resample.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace chaoreo {

Clip resampleClip(const Clip& clip, double framesPerSecond) {
  if (!std::isfinite(framesPerSecond) || framesPerSecond <= 0.0 || framesPerSecond > 10000.0) {
    throw std::invalid_argument(
        fmt::format("frame rate must be in (0, 10000] frames per second, got {}", framesPerSecond));
  }
  const Motion& source = clip.motion;
  const int sourceFrames = source.frameCount();
  const double sourceStep = source.frameTime();
  const double newStep = 1.0 / framesPerSecond;
  const double span = sourceFrames > 1 ? (sourceFrames - 1) * sourceStep : 0.0;
  // The tolerance keeps a last frame that lands on the end up to rounding.
  const int frames =
      sourceFrames == 0 ? 0 : static_cast<int>(std::floor(span / newStep + 1e-6)) + 1;

  Clip out;
  out.name = clip.name;
  out.sourcePath = clip.sourcePath;
  out.skeleton = clip.skeleton;
  out.warnings = clip.warnings;
  out.motion = Motion(clip.skeleton, frames, newStep);

  // Where each new frame falls between two source frames.
  std::vector<int> lower(static_cast<std::size_t>(frames));
  std::vector<double> weight(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    const double u = sourceStep > 0.0 ? k * newStep / sourceStep : 0.0;
    const int i = std::clamp(static_cast<int>(std::floor(u)), 0, std::max(sourceFrames - 2, 0));
    lower[k] = i;
    weight[k] = sourceFrames > 1 ? std::clamp(u - i, 0.0, 1.0) : 0.0;
  }
  for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
    const auto from = source.rotations(j);
    const auto to = out.motion.rotations(j);
    for (int k = 0; k < frames; ++k) {
      const int i = lower[k];
      to[k] = weight[k] == 0.0 ? from[i] : from[i].slerp(weight[k], from[i + 1]).normalized();
    }
    if (!source.hasTranslation(j)) continue;
    const auto fromT = source.translations(j);
    const auto toT = out.motion.translations(j);
    for (int k = 0; k < frames; ++k) {
      const int i = lower[k];
      toT[k] =
          weight[k] == 0.0 ? fromT[i] : (1.0 - weight[k]) * fromT[i] + weight[k] * fromT[i + 1];
    }
  }
  return out;
}

}  // namespace chaoreo
