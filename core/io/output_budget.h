#pragma once
// Sizes of what a command is about to make, checked before anything is allocated for it
// (docs/limits.md, "Outputs"): `vary --length 100000000` ran for a minute and took 2.7 GB
// before failing, `smooth --frames 100000` took 13.9 GB.

#include <cstdint>
#include <string_view>

#include "core/motion/skeleton.h"

namespace chaoreo {

// The most memory an output clip may be estimated to need while it is built and written.
inline constexpr std::uint64_t kMaxOutputBytes = std::uint64_t{1} << 30;  // 1 GiB

// In-between frames per seam (`interpolate --frames`, `smooth --frames`, `eval-inbetween
// --lengths`): 16 s at 120 fps, far longer than any transition. The exact-length search's
// heuristic table grows with the steps (about 1.5 ms per step for a 400-state dance model on
// the shared machine: 4,000 frames took 7 s, 20,000 took 25 s, 65,534 over a minute).
inline constexpr int kMaxInbetweenFrames = 2'000;

// RK4 steps one variation may integrate: transient + length × stride. 2e8 steps took 65 s on
// the shared machine (load 15); 1e7 is a few seconds at worst and 1,000,000 frames at the
// default stride of 10.
inline constexpr std::int64_t kMaxIntegrationSteps = 10'000'000;

// What a variation's record costs per output frame at worst, when every frame is a transition
// (a 2-frame source): its JSON tree and text. Measured: `vary test_simple.bvh --length 200000`
// peaked at 389 MB, 1.9 kB per frame, of which the clip is 0.27 kB.
inline constexpr std::uint64_t kVariationRecordBytesPerFrame = 1'700;

// Bytes a clip of `frames` frames of `skeleton` needs while it is built and written as BVH:
// a quaternion per joint and frame, a translation per translated joint and frame, the BVH
// channel values as doubles, and their text (about 12 bytes per value), plus
// `extraBytesPerFrame` (kVariationRecordBytesPerFrame for `vary`).
std::uint64_t estimatedClipOutputBytes(const Skeleton& skeleton, std::int64_t frames,
                                       std::uint64_t extraBytesPerFrame = 0);

// Throws std::invalid_argument when a clip of `frames` frames would be over the BVH frame
// limits (a file that could not be read back) or kMaxOutputBytes; `what` says where the
// number came from ("--length 100000000", "the variation's 562 frames plus 21 fills of
// 100000").
void checkClipOutputSize(const Skeleton& skeleton, std::int64_t frames, std::string_view what,
                         std::uint64_t extraBytesPerFrame = 0);

}  // namespace chaoreo
