#include "core/grammar/posture_sample.h"

#include <algorithm>
#include <stdexcept>

namespace chaoreo {

PostureSample::PostureSample(std::vector<int> joints, long long capacity, std::uint64_t seed)
    : joints_(std::move(joints)), capacity_(capacity), rng_(seed), samples_(joints_.size()) {
  if (capacity_ < 1) throw std::invalid_argument("the posture sample needs room for a frame");
}

void PostureSample::add(const Clip& clip) {
  add(WholeClipReading(clip));
}

void PostureSample::add(const ClipReading& reading) {
  const int frames = reading.frameCount();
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
  seen_ += frames;
  if (appended == 0 && replacements_.empty()) return;
  // The rotations of the frames taken: the clip's own, or a clip of just those frames.
  const Clip* whole = reading.whole();
  Clip converted;
  rowOf_.clear();
  if (!whole) {
    taken_.clear();
    for (int f = 0; f < appended; ++f) taken_.push_back(f);
    for (const auto& [slot, f] : replacements_) taken_.push_back(f);  // ascending already
    taken_.erase(std::unique(taken_.begin(), taken_.end()), taken_.end());
    converted = reading.frames(taken_);
    rowOf_.assign(static_cast<std::size_t>(frames), -1);
    for (std::size_t k = 0; k < taken_.size(); ++k)
      rowOf_[static_cast<std::size_t>(taken_[k])] = static_cast<int>(k);
  }
  const Clip& source = whole ? *whole : converted;
  const auto row = [&](int f) { return whole ? f : rowOf_[static_cast<std::size_t>(f)]; };
  for (std::size_t s = 0; s < joints_.size(); ++s) {
    const std::span<const Eigen::Quaterniond> rotations = source.motion.rotations(joints_[s]);
    std::vector<Eigen::Quaterniond>& held = samples_[s];
    for (int f = 0; f < appended; ++f) held.push_back(rotations[row(f)].normalized());
    // In stream order, so a slot chosen twice keeps the later frame, as the algorithm says.
    for (const auto& [slot, f] : replacements_) held[slot] = rotations[row(f)].normalized();
  }
}

}  // namespace chaoreo
