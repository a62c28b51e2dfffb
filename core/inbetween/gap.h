#pragma once
// A gap in a motion: the frames strictly between `before` and `after` are to be filled.
// `before` is the last known frame (the last context frame), `after` the first known frame
// after the gap (the target). An empty gap (after == before + 1) is valid and fills nothing.

namespace chaoreo {

struct Gap {
  int before = 0;
  int after = 1;

  int length() const { return after - before - 1; }
  // Fraction of the way through the gap of `frame` (0 at `before`, 1 at `after`).
  double weight(int frame) const {
    return static_cast<double>(frame - before) / static_cast<double>(after - before);
  }
};

}  // namespace chaoreo
