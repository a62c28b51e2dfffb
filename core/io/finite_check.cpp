#include "core/io/finite_check.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace chaoreo {

bool frameTimeInRange(double seconds) {
  return std::isfinite(seconds) && seconds > kMinFrameTimeSeconds && seconds < kMaxFrameTimeSeconds;
}

std::string firstValueOutOfRange(const Clip& clip) {
  const auto ok = [](const Eigen::Vector3d& v) {
    return v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxLengthValue;
  };
  const Skeleton& skeleton = clip.skeleton;
  for (const Joint& joint : skeleton.joints) {
    if (!ok(joint.offset)) return fmt::format("the OFFSET of joint '{}'", joint.name);
  }
  for (const EndSite& site : skeleton.endSites) {
    if (!ok(site.offset)) return "the OFFSET of an end site";
  }
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const auto rotations = clip.motion.rotations(j);
    for (std::size_t f = 0; f < rotations.size(); ++f) {
      if (!rotations[f].coeffs().allFinite())
        return fmt::format("the rotation of joint '{}' at frame {}", skeleton.joints[j].name, f);
    }
    if (!clip.motion.hasTranslation(j)) continue;
    const auto translations = clip.motion.translations(j);
    for (std::size_t f = 0; f < translations.size(); ++f) {
      if (!ok(translations[f]))
        return fmt::format("the position of joint '{}' at frame {}", skeleton.joints[j].name, f);
    }
  }
  return {};
}

void requireFiniteClip(const Clip& clip) {
  if (!frameTimeInRange(clip.motion.frameTime())) {
    throw std::invalid_argument(fmt::format("frame time {} s is outside ({} s, {} s): not written",
                                            clip.motion.frameTime(), kMinFrameTimeSeconds,
                                            kMaxFrameTimeSeconds));
  }
  if (const std::string what = firstValueOutOfRange(clip); !what.empty()) {
    throw std::invalid_argument(
        fmt::format("{} is not a finite number within ±{:g}: not written (check --scale)", what,
                    kMaxLengthValue));
  }
}

}  // namespace chaoreo
