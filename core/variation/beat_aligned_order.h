#pragma once
// A chaotic variation that cuts only where the music allows (docs/music.md): the attractor
// still chooses where the dance goes, but each jump it makes is held back to the next allowed
// cut frame (a beat, a count 1, every N counts), and between cuts the source plays on
// consecutively. So every abrupt transition of the result lands on an allowed frame.

#include <span>
#include <vector>

namespace chaoreo {

struct CutPoint {
  int frame = 0;  // output frame, > 0
  int beat = 0;   // its beat number (for the minimum run length in counts)
};

struct BeatAlignment {
  // Cut points sorted by frame, strictly increasing.
  std::vector<CutPoint> cuts;
  // A run lasts at least this many beats (counts) between cuts; 0 or 1 = no minimum.
  int minRunBeats = 0;
  // Beat number of output frame 0, for the opening run's length.
  int openingBeat = 0;
};

// From the chaotic `order` (source frame per output frame, sources in [0, sourceFrames)):
// - the opening plays order[0], order[0] + 1, ...;
// - at each cut point allowed by the minimum run, when the attractor's order[c] differs from the
//   running source frame, the run jumps to order[c];
// - a run is never allowed to run past the source's last frame: at the last cut point before it
//   would, it jumps (to order[c], or earlier so the run fits until the next allowed cut).
// Only when the source is shorter than one run between allowed cuts does a run hold its last
// frame (then off the cut points; the result's transitions tell).
// Throws std::invalid_argument for sourceFrames < 1 or cut frames out of order or range.
std::vector<int> alignCutsToBeats(std::span<const int> order, int sourceFrames,
                                  const BeatAlignment& alignment);

}  // namespace chaoreo
