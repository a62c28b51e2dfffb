#include "core/variation/transition_snapping.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace chaoreo {
namespace {

bool isTransition(const std::vector<int>& order, int i) {
  return i >= 1 && i < static_cast<int>(order.size()) && order[i] != order[i - 1] + 1;
}

// The nearest transition before frame i (0 when none: the run from the start) and after it
// (order.size() when none).
std::pair<int, int> neighbours(const std::vector<int>& order, int i) {
  int before = i - 1;
  while (before > 0 && !isTransition(order, before)) --before;
  int after = i + 1;
  const int n = static_cast<int>(order.size());
  while (after < n && !isTransition(order, after)) ++after;
  return {std::max(before, 0), after};
}

bool touchesLocked(std::span<const FrameSpan> locked, FrameSpan changed) {
  // The frame either side too: a fill's frames were made to meet the frames around it.
  const FrameSpan widened{changed.begin - 1, changed.end + 1};
  return std::any_of(locked.begin(), locked.end(),
                     [&](const FrameSpan& span) { return span.overlaps(widened); });
}

}  // namespace

SnappedOrder snapTransitionsToFrames(std::span<const int> order, int sourceFrames,
                                     std::span<const int> transitions,
                                     const TransitionSnapping& snapping) {
  if (sourceFrames < 1) throw std::invalid_argument("the source has no frames");
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (order[k] < 0 || order[k] >= sourceFrames) {
      throw std::invalid_argument(fmt::format("order[{}] = {} is not one of the source's {} frames",
                                              k, order[k], sourceFrames));
    }
  }
  SnappedOrder out{std::vector<int>(order.begin(), order.end()), {}};
  std::vector<int> asked(transitions.begin(), transitions.end());
  std::sort(asked.begin(), asked.end());
  asked.erase(std::unique(asked.begin(), asked.end()), asked.end());
  std::vector<int>& o = out.order;

  for (const int i : asked) {
    TransitionSnap snap{i, i, TransitionSnap::Outcome::NotATransition};
    if (!isTransition(o, i)) {
      out.snaps.push_back(snap);
      continue;
    }
    if (std::binary_search(snapping.targets.begin(), snapping.targets.end(), i)) {
      snap.outcome = TransitionSnap::Outcome::AlreadyOnTarget;
      out.snaps.push_back(snap);
      continue;
    }
    const auto [before, after] = neighbours(o, i);
    // Targets within reach, nearest first (the earlier of two equally near).
    std::vector<int> candidates;
    for (const int t : snapping.targets) {
      if (std::abs(t - i) <= snapping.maxShift) candidates.push_back(t);
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [i](int a, int b) { return std::abs(a - i) < std::abs(b - i); });
    snap.outcome = TransitionSnap::Outcome::NoTargetNear;
    for (const int b : candidates) {
      // Both runs keep a frame: the run before [before, b) and the run after [b, after).
      if (b <= before || b >= after || b < 1) continue;
      const int shift = b - i;
      // Later: the run before plays on to o[i-1] + shift. Earlier: the run after starts at
      // o[i] + shift (shift < 0).
      const bool fits = shift > 0 ? o[i - 1] + shift < sourceFrames : o[i] + shift >= 0;
      if (!fits) {
        if (snap.outcome == TransitionSnap::Outcome::NoTargetNear)
          snap.outcome = TransitionSnap::Outcome::SourceEnds;
        continue;
      }
      const FrameSpan changed = shift > 0 ? FrameSpan{i, b} : FrameSpan{b, i};
      if (touchesLocked(snapping.locked, changed)) {
        snap.outcome = TransitionSnap::Outcome::Locked;
        continue;
      }
      if (shift > 0) {
        for (int k = i; k < b; ++k) o[k] = o[i - 1] + (k - i + 1);
      } else {
        for (int k = i - 1; k >= b; --k) o[k] = o[k + 1] - 1;
      }
      snap.to = b;
      snap.outcome = TransitionSnap::Outcome::Moved;
      break;
    }
    out.snaps.push_back(snap);
  }
  return out;
}

}  // namespace chaoreo
