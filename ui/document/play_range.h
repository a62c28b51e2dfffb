#pragma once
// The timeline's in/out range: the frames playback loops over and an export or video takes,
// inclusive (both `in` and `out` are played), as the dancer sets the two points on the ruler.
// Core names frames by the half-open FrameSpan [begin, end) (core/util/frame_span.h); the two
// meet only through playedSpan() and playRangeOf().

#include "core/util/frame_span.h"

namespace chaoreo {

// Inclusive frame range [in, out].
struct PlayRange {
  int in = 0;
  int out = 0;
  int length() const { return out - in + 1; }
  bool operator==(const PlayRange&) const = default;
};

// Frames [in, out + 1).
inline FrameSpan playedSpan(const PlayRange& range) {
  return {range.in, range.out + 1};
}

// The inclusive range of a non-empty span.
inline PlayRange playRangeOf(const FrameSpan& span) {
  return {span.begin, span.end - 1};
}

}  // namespace chaoreo
