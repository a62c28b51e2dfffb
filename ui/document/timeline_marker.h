#pragma once
// A named point on a clip's timeline ("turn", "dip"). The in/out range playback loops over is
// PlayRange (play_range.h).

#include <QString>

namespace chaoreo {

struct TimelineMarker {
  int frame = 0;
  QString label;
  bool operator==(const TimelineMarker&) const = default;
};

}  // namespace chaoreo
