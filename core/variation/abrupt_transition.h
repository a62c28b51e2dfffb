#pragma once
// The seams of a variation: every output frame whose posture is not the source successor of
// the previous one. Each is scored by posture distance and called jarring above a threshold.

#include <span>
#include <vector>

#include "core/motion/motion.h"
#include "core/variation/posture_distance.h"

namespace chaoreo {

struct AbruptTransition {
  int index = 0;  // output frame that starts the new run: order[index - 1] -> order[index]
  int from = 0;   // source frame played at index - 1
  int to = 0;     // source frame played at index (to != from + 1)
  PostureDifference difference;
  bool jarring = false;  // difference.score > threshold
};

struct TransitionScoring {
  PostureDistanceSettings distance;
  // Score above which a transition is jarring. Consecutive frames of the 60 fps corpus score
  // a median 0.01 to 0.04; unrelated postures a median 0.3 to 0.46 (docs/chaos.md).
  double jarringThreshold = 0.1;
};

// Every i in [1, order.size()) with order[i] != order[i-1] + 1, in output order.
// Requires each order entry to be a frame of `clip`; throws std::out_of_range otherwise.
std::vector<AbruptTransition> findAbruptTransitions(const Clip& clip, std::span<const int> order,
                                                    const TransitionScoring& scoring = {});

}  // namespace chaoreo
