#include "core/grammar/clip_reading.h"

namespace chaoreo {

Clip WholeClipReading::frames(std::span<const int> which) const {
  Clip out;
  out.name = clip_.name;
  out.sourcePath = clip_.sourcePath;
  out.skeleton = clip_.skeleton;
  out.warnings = clip_.warnings;
  out.motion = Motion(clip_.skeleton, static_cast<int>(which.size()), clip_.motion.frameTime());
  for (int j = 0; j < clip_.skeleton.jointCount(); ++j) {
    const std::span<const Eigen::Quaterniond> from = clip_.motion.rotations(j);
    const std::span<Eigen::Quaterniond> to = out.motion.rotations(j);
    for (std::size_t k = 0; k < which.size(); ++k) to[k] = from[static_cast<std::size_t>(which[k])];
    if (clip_.motion.hasTranslation(j)) {
      const std::span<const Eigen::Vector3d> fromT = clip_.motion.translations(j);
      const std::span<Eigen::Vector3d> toT = out.motion.translations(j);
      for (std::size_t k = 0; k < which.size(); ++k)
        toT[k] = fromT[static_cast<std::size_t>(which[k])];
    }
  }
  return out;
}

}  // namespace chaoreo
