#include "core/grammar/corpus.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace chaoreo {

JointMask JointMask::all(const Skeleton& skeleton) {
  return JointMask{std::vector<bool>(skeleton.joints.size(), true)};
}

JointMask JointMask::excluding(const Skeleton& skeleton, const std::vector<std::string>& names) {
  JointMask mask = all(skeleton);
  for (const std::string& name : names) {
    const std::optional<int> joint = skeleton.findJoint(name);
    if (!joint) throw std::invalid_argument(fmt::format("no joint named '{}' to mask", name));
    mask.modelled[*joint] = false;
  }
  return mask;
}

int JointMask::modelledCount() const {
  return static_cast<int>(std::count(modelled.begin(), modelled.end(), true));
}

namespace {
std::string clipLabel(const Clip& clip) {
  return clip.sourcePath.empty() ? clip.name : clip.sourcePath;
}
}  // namespace

Corpus::Corpus(std::vector<Clip> clips) : clips_(std::move(clips)) {
  if (clips_.empty()) throw std::invalid_argument("a corpus needs at least one clip");
  const Clip& first = clips_.front();
  if (first.skeleton.jointCount() == 0) {
    throw std::invalid_argument(fmt::format("{} has no joints", clipLabel(first)));
  }
  for (const Clip& clip : clips_) {
    if (const auto difference = firstDifference(first.skeleton, clip.skeleton)) {
      throw std::invalid_argument(fmt::format("{} has a different skeleton from {}: {}",
                                              clipLabel(clip), clipLabel(first), *difference));
    }
    if (clip.motion.jointCount() != first.skeleton.jointCount()) {
      throw std::invalid_argument(fmt::format("{}: motion has {} joints, skeleton {}",
                                              clipLabel(clip), clip.motion.jointCount(),
                                              clip.skeleton.jointCount()));
    }
  }
}

long long Corpus::frameCount() const {
  long long frames = 0;
  for (const Clip& clip : clips_) frames += clip.motion.frameCount();
  return frames;
}

}  // namespace chaoreo
