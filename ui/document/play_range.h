#pragma once
// The timeline's in/out range (FrameRange, inclusive: both `in` and `out` are played) and
// core's half-open FrameSpan [begin, end) meet only through these two conversions.
// FrameRange is to move into this file under the name PlayRange when document.h is next
// changed (a rename that rebuilds the whole editor).

#include "core/util/frame_span.h"
#include "ui/document/timeline_marker.h"

namespace chaoreo {

// Frames [in, out + 1).
inline FrameSpan playedSpan(const FrameRange& range) {
  return {range.in, range.out + 1};
}

// The inclusive range of a non-empty span.
inline FrameRange playRangeOf(const FrameSpan& span) {
  return {span.begin, span.end - 1};
}

}  // namespace chaoreo
