#pragma once
// Resamples a clip in time to another frame rate: SLERP of local rotations and LERP of
// translations between the two source frames around each output instant.

#include "core/motion/motion.h"

namespace chaoreo {

// Output frame k samples time k / fps. The output has floor((n - 1) * frameTime * fps) + 1
// frames, so it never extrapolates past the last source frame. `sourceFrameTime` overrides
// the clip's own frame time when > 0 (some files state a wrong one). Throws
// std::invalid_argument when fps is not positive or the clip has no frames.
Clip resampleClip(const Clip& clip, double fps, double sourceFrameTime = 0.0);

}  // namespace chaoreo
