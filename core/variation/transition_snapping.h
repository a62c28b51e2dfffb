#pragma once
// Moving a variation's chosen transitions onto beats (docs/music.md), after it was made: the
// dancer selects the seams that fall off the music and snaps them. A transition at output
// frame i (the dance jumps from order[i-1] to order[i]) moved later to frame b plays the run
// before it on for b - i more source frames; moved earlier, the run after it starts b - i
// frames sooner in the source. Either way both runs keep their source frames where they meet
// other seams, the jump itself (its from/to pair) shifts along the source by b - i, and the
// variation keeps its length, so every other transition and fill stays where it was.

#include <span>
#include <vector>

#include "core/util/frame_span.h"

namespace chaoreo {

struct TransitionSnapping {
  std::span<const int> targets = {};  // frames a transition may move to (beats), increasing
  int maxShift = 0;                   // a transition moves at most this many frames
  // Output frames that must not change, nor the frames either side of them (accepted fills:
  // their frames were made to join the frames around them).
  std::span<const FrameSpan> locked = {};
};

struct TransitionSnap {
  // Why a transition stayed where it was.
  enum class Outcome {
    Moved,
    AlreadyOnTarget,
    NoTargetNear,  // no target within maxShift, or only ones past a neighbouring transition
    SourceEnds,    // the run would have to play past the source's first or last frame
    Locked,        // the frames it would change are (next to) a locked span
    NotATransition,
  };
  int from = 0;  // output frame of the transition as asked
  int to = 0;    // where it is now (== from unless moved)
  Outcome outcome = Outcome::NotATransition;
};

struct SnappedOrder {
  std::vector<int> order;
  std::vector<TransitionSnap> snaps;  // one per asked transition, by increasing frame
};

// Moves each transition of `order` in `transitions` (output frames; duplicates ignored) to the
// nearest target that keeps at least one frame in the runs either side (never onto or past a
// neighbouring transition), keeps the source frames in [0, sourceFrames) and changes no locked
// frame; a farther target within maxShift is tried when a nearer one cannot be used. Throws
// std::invalid_argument for sourceFrames < 1 or an order entry outside the source.
SnappedOrder snapTransitionsToFrames(std::span<const int> order, int sourceFrames,
                                     std::span<const int> transitions,
                                     const TransitionSnapping& snapping);

}  // namespace chaoreo
