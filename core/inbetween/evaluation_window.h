#pragma once
// The windows of the LaFAN1 in-betweening protocol (Harvey et al. 2020, docs/search.md):
// fixed-length slices of a clip, each centred on the origin in x/z and turned about the
// vertical axis so that the root faces +x at the last context frame.

#include <string>
#include <vector>

#include "core/motion/motion.h"

namespace chaoreo {

struct WindowSettings {
  int length = 65;        // frames per window (test: 65, training statistics: 50)
  int stride = 40;        // first frames 0, stride, 2 stride, ... (test: 40, training: 20)
  int contextFrames = 10;  // frames 0..contextFrames-1 are context; facing is unified at the last
};

struct EvaluationWindow {
  std::string clipName;
  int firstFrame = 0;  // in the clip
  Motion motion;       // `length` frames, normalised
};

// Windows start at 0, stride, ... while start + length < frameCount (LaFAN1's own loop, which
// leaves the last frame out). Up is +y and, as in BVH rest poses, the character faces +z
// with an identity root rotation: "facing" is the root's rotated +z axis projected on x/z.
// Throws std::invalid_argument on non-positive length or stride, or contextFrames outside
// [1, length].
std::vector<EvaluationWindow> extractWindows(const Clip& clip, const WindowSettings& settings);

// The normalisation alone, in place: subtract the mean root x/z over all frames, then rotate
// the root about +y so that it faces +x at `facingFrame`. Needs a root with a translation track;
// without one only the rotation is applied.
void normaliseWindow(const Skeleton& skeleton, Motion& motion, int facingFrame);

}  // namespace chaoreo
