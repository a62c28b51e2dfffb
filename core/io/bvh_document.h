#pragma once
// A BVH file as written: hierarchy and the raw channel values of every frame, before any
// conversion to quaternions. Reading and writing this type is lossless (to the printed
// precision); converting it to a Clip is a separate step (bvh_import.h).

#include <string>
#include <vector>

#include "core/motion/skeleton.h"

namespace chaoreo {

struct BvhDocument {
  Skeleton skeleton;  // positionConvention is unset here: see detectPositionConvention
  int frameCount = 0;
  double frameTime = 0.0;
  std::vector<double> values;  // frame-major: frameCount rows of skeleton.channelCount() values
  std::vector<std::string> warnings;

  double value(int frame, int channel) const {
    return values[static_cast<std::size_t>(frame) * skeleton.channelCount() + channel];
  }
};

// Limits checked before anything is allocated from a count read in a file.
inline constexpr int kMaxBvhJoints = 10'000;
inline constexpr int kMaxBvhFrames = 10'000'000;
inline constexpr int kMaxBvhDepth = 256;
// Frames x joints: the clip holds one quaternion (32 bytes) per joint per frame, so this caps
// a loaded clip near 1.6 GB even when a few channels make each row short (docs/limits.md).
inline constexpr long long kMaxBvhJointFrames = 50'000'000;

}  // namespace chaoreo
