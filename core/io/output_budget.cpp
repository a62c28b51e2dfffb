#include "core/io/output_budget.h"

#include <fmt/format.h>

#include <stdexcept>

#include "core/io/bvh_document.h"

namespace chaoreo {

std::uint64_t estimatedClipOutputBytes(const Skeleton& skeleton, std::int64_t frames,
                                       std::uint64_t extraBytesPerFrame) {
  if (frames <= 0) return 0;
  std::uint64_t translated = 0;
  for (const Joint& joint : skeleton.joints) {
    for (Channel c : joint.channels) {
      if (isPosition(c)) {
        ++translated;
        break;
      }
    }
  }
  const std::uint64_t perFrame = static_cast<std::uint64_t>(skeleton.jointCount()) * 32 +
                                 translated * 24 +
                                 static_cast<std::uint64_t>(skeleton.channelCount()) * (8 + 12) +
                                 extraBytesPerFrame;
  return perFrame * static_cast<std::uint64_t>(frames);
}

void checkClipOutputSize(const Skeleton& skeleton, std::int64_t frames, std::string_view what,
                         std::uint64_t extraBytesPerFrame) {
  if (frames > kMaxBvhFrames) {
    throw std::invalid_argument(
        fmt::format("{}: {} frames is over the limit of {} frames per clip (docs/limits.md)", what,
                    frames, kMaxBvhFrames));
  }
  const std::int64_t jointFrames = frames * skeleton.jointCount();
  if (jointFrames > kMaxBvhJointFrames) {
    throw std::invalid_argument(
        fmt::format("{}: {} frames of {} joints is over the limit of {} joint-frames per clip "
                    "(docs/limits.md)",
                    what, frames, skeleton.jointCount(), kMaxBvhJointFrames));
  }
  const std::uint64_t bytes = estimatedClipOutputBytes(skeleton, frames, extraBytesPerFrame);
  if (bytes > kMaxOutputBytes) {
    throw std::invalid_argument(fmt::format(
        "{}: {} frames of {} joints would need about {} MiB, over the output limit of {} MiB "
        "(docs/limits.md)",
        what, frames, skeleton.jointCount(), bytes >> 20, kMaxOutputBytes >> 20));
  }
}

}  // namespace chaoreo
