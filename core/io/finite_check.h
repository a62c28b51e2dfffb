#pragma once
// The last check before a clip's numbers reach a file: every offset, translation and
// rotation finite and the frame time a real rate. A --scale of 1e39 or a Frame Time of 1e300
// would otherwise be written as inf/nan/null that no reader (Chaoreo included) reads back.

#include <string>

#include "core/motion/motion.h"

namespace chaoreo {

// Frame times a file may declare and a clip may be written with: (1 µs, 10 s), both open.
inline constexpr double kMinFrameTimeSeconds = 1e-6;
inline constexpr double kMaxFrameTimeSeconds = 10.0;

// Largest length (offset, translation) written: glTF stores 32-bit floats (up to 3.4e38),
// and world positions and bind matrices are sums and products of lengths, so 1e30 keeps every
// derived number finite too. No capture comes near it; `--scale 1e39` does.
inline constexpr double kMaxLengthValue = 1e30;

bool frameTimeInRange(double seconds);

// The first offset, rotation or translation of `clip` that is not finite or over
// kMaxLengthValue, said as "the OFFSET of joint 'End'" or "the position of joint 'Hips' at
// frame 3"; empty when there is none. (Loaders name their file with it.)
std::string firstValueOutOfRange(const Clip& clip);

// Throws std::invalid_argument naming the first value that is not finite or over
// kMaxLengthValue (joint, frame), or the frame time out of range.
void requireFiniteClip(const Clip& clip);

}  // namespace chaoreo
