#include "core/variation/beat_aligned_order.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace chaoreo {

std::vector<int> alignCutsToBeats(std::span<const int> order, int sourceFrames,
                                  const BeatAlignment& alignment) {
  if (sourceFrames < 1) throw std::invalid_argument("alignCutsToBeats: no source frames");
  const int length = static_cast<int>(order.size());
  std::vector<int> out(order.size());
  if (length == 0) return out;
  const std::vector<CutPoint>& cuts = alignment.cuts;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    if (cuts[i].frame <= 0 || cuts[i].frame >= length ||
        (i > 0 && cuts[i].frame <= cuts[i - 1].frame))
      throw std::invalid_argument("alignCutsToBeats: cut frame " + std::to_string(cuts[i].frame) +
                                  " out of order or outside (0, length)");
  }
  const int minRun = std::max(1, alignment.minRunBeats);

  // The first cut point at or after index `from` that is at least minRun beats after `beat`;
  // its frame, or `length` when there is none.
  const auto nextAllowedFrame = [&](std::size_t from, int beat) {
    for (std::size_t i = from; i < cuts.size(); ++i)
      if (cuts[i].beat - beat >= minRun) return cuts[i].frame;
    return length;
  };
  const auto clampSource = [&](int s) { return std::clamp(s, 0, sourceFrames - 1); };
  // Start a run at output frame `frame` lasting `need` frames: the attractor's choice, moved
  // earlier in the source when the run would otherwise pass its end.
  const auto runStart = [&](int wanted, int need) {
    return clampSource(std::min(clampSource(wanted), sourceFrames - need));
  };

  int runFrame = 0;  // output frame where the current run began
  int runSource = runStart(order[0], nextAllowedFrame(0, alignment.openingBeat));
  int runBeat = alignment.openingBeat;
  std::size_t next = 0;  // next cut point to consider
  for (int f = 0; f < length; ++f) {
    if (next < cuts.size() && cuts[next].frame == f) {
      const CutPoint cut = cuts[next++];
      if (cut.beat - runBeat >= minRun) {
        const int running = runSource + (f - runFrame);
        const int need = nextAllowedFrame(next, cut.beat) - f;
        const bool attractorMoved = order[static_cast<std::size_t>(f)] != running;
        const bool runsOut = running + need > sourceFrames;
        if (attractorMoved || runsOut) {
          const int start = runStart(order[static_cast<std::size_t>(f)], need);
          if (start != running) {
            runFrame = f;
            runSource = start;
            runBeat = cut.beat;
          }
        }
      }
    }
    out[static_cast<std::size_t>(f)] = clampSource(runSource + (f - runFrame));
  }
  return out;
}

}  // namespace chaoreo
