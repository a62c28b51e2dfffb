#pragma once
// Changes a clip's frame rate for export: rotations by slerp, translations linearly.

#include "core/motion/motion.h"

namespace chaoreo {

// Frames at t = k / framesPerSecond for every k with t within the source's span
// [0, (frames - 1) * frameTime]; the first frame is kept exactly. A one-frame clip stays one
// frame. Throws std::invalid_argument unless framesPerSecond is finite and in (0, 10000].
Clip resampleClip(const Clip& clip, double framesPerSecond);

}  // namespace chaoreo
