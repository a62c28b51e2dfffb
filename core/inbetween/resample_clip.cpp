#include "core/inbetween/resample_clip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace chaoreo {

Clip resampleClip(const Clip& clip, double fps, double sourceFrameTime) {
  const Motion& source = clip.motion;
  if (!(fps > 0.0)) throw std::invalid_argument("resampleClip: the frame rate must be positive");
  if (source.frameCount() == 0) throw std::invalid_argument("resampleClip: the clip has no frames");
  const double sourceDt = sourceFrameTime > 0.0 ? sourceFrameTime : source.frameTime();
  const int sourceFrames = source.frameCount();
  // A tiny epsilon keeps an exact multiple (e.g. 120 fps -> 30 fps) from losing its last frame
  // to rounding.
  const int frames =
      static_cast<int>(std::floor((sourceFrames - 1) * sourceDt * fps + 1e-9)) + 1;

  Clip out;
  out.name = clip.name;
  out.sourcePath = clip.sourcePath;
  out.skeleton = clip.skeleton;
  out.warnings = clip.warnings;
  out.motion = Motion(clip.skeleton, frames, 1.0 / fps);
  for (int k = 0; k < frames; ++k) {
    const double at = std::min(k / fps / sourceDt, static_cast<double>(sourceFrames - 1));
    const int f0 = static_cast<int>(std::floor(at));
    const int f1 = std::min(f0 + 1, sourceFrames - 1);
    const double w = at - f0;
    for (int j = 0; j < source.jointCount(); ++j) {
      out.motion.rotation(j, k) = source.rotation(j, f0).slerp(w, source.rotation(j, f1));
      if (source.hasTranslation(j)) {
        const auto t = source.translations(j);
        out.motion.translations(j)[k] = (1.0 - w) * t[f0] + w * t[f1];
      }
    }
  }
  out.motion.makeSignContinuous();
  return out;
}

}  // namespace chaoreo
