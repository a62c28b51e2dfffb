#include "core/grammar/posture_sample.h"

#include <stdexcept>

namespace chaoreo {

PostureSample::PostureSample(std::vector<int> joints, long long capacity, std::uint64_t seed)
    : joints_(std::move(joints)), capacity_(capacity), rng_(seed), samples_(joints_.size()) {
  if (capacity_ < 1) throw std::invalid_argument("the posture sample needs room for a frame");
}

void PostureSample::add(const Clip& clip) {
  const int frames = clip.motion.frameCount();
  clipFrames_.push_back(frames);
  // Frames while there is room are appended; each later frame t (counted from 0 over the
  // stream) replaces a uniformly chosen held frame with probability capacity / (t + 1).
  const long long room = std::max(0LL, capacity_ - seen_);
  const int appended = static_cast<int>(std::min<long long>(room, frames));
  replacements_.clear();
  for (int f = appended; f < frames; ++f) {
    const auto t = static_cast<std::uint64_t>(seen_ + f);
    const auto slot = static_cast<long long>(rng_() % (t + 1));
    if (slot < capacity_) replacements_.emplace_back(slot, f);
  }
  for (std::size_t s = 0; s < joints_.size(); ++s) {
    const std::span<const Eigen::Quaterniond> rotations = clip.motion.rotations(joints_[s]);
    std::vector<Eigen::Quaterniond>& held = samples_[s];
    for (int f = 0; f < appended; ++f) held.push_back(rotations[f].normalized());
    // In stream order, so a slot chosen twice keeps the later frame, as the algorithm says.
    for (const auto& [slot, f] : replacements_) held[slot] = rotations[f].normalized();
  }
  seen_ += frames;
}

}  // namespace chaoreo
