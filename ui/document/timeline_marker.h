#pragma once
// A named point on a clip's timeline ("turn", "dip"), and the in/out range playback loops over.

#include <QString>

namespace chaoreo {

struct TimelineMarker {
  int frame = 0;
  QString label;
  bool operator==(const TimelineMarker&) const = default;
};

// Inclusive frame range [in, out].
struct FrameRange {
  int in = 0;
  int out = 0;
  int length() const { return out - in + 1; }
  bool operator==(const FrameRange&) const = default;
};

}  // namespace chaoreo
