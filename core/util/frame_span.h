#pragma once
// Frames [begin, end) of a clip, 0-based and half-open: the one way core names a run of
// frames (an export's range, a variation's consecutive run, a fill). `end - begin` frames;
// empty when end <= begin. The editor's timeline shows an inclusive in/out range instead
// (PlayRange), converted only through playedSpan() and playRangeOf() (ui/document/play_range.h).
// A gap to fill (core/inbetween/gap.h) is named by its known frames around it, not a span.

namespace chaoreo {

struct FrameSpan {
  int begin = 0;
  int end = 0;

  int length() const { return end > begin ? end - begin : 0; }
  bool empty() const { return end <= begin; }
  bool contains(int frame) const { return frame >= begin && frame < end; }
  // Whether some frame is in both (an empty span overlaps nothing).
  bool overlaps(const FrameSpan& other) const {
    return !empty() && !other.empty() && begin < other.end && other.begin < end;
  }
  bool operator==(const FrameSpan&) const = default;
};

}  // namespace chaoreo
