#include "core/variation/abrupt_transition.h"

#include <fmt/format.h>

#include <stdexcept>

namespace chaoreo {

std::vector<AbruptTransition> findAbruptTransitions(const Clip& clip, std::span<const int> order,
                                                    const TransitionScoring& scoring) {
  const int frames = clip.motion.frameCount();
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order[i] < 0 || order[i] >= frames) {
      throw std::out_of_range(fmt::format("order[{}] = {} is not a frame of the clip (0..{})", i,
                                          order[i], frames - 1));
    }
  }
  PostureDistance distance(clip, scoring.distance);
  std::vector<AbruptTransition> transitions;
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int from = order[i - 1];
    const int to = order[i];
    if (to == from + 1) continue;
    AbruptTransition t;
    t.index = static_cast<int>(i);
    t.from = from;
    t.to = to;
    t.difference = distance.between(from, to);
    t.jarring = t.difference.score > scoring.jarringThreshold;
    transitions.push_back(t);
  }
  return transitions;
}

}  // namespace chaoreo
