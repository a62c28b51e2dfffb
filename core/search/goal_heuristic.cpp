#include "core/search/goal_heuristic.h"

namespace chaoreo {

GoalHeuristic::GoalHeuristic(const SearchSpace& space) {
  distances_.reserve(space.activeCount());
  for (int a = 0; a < space.activeCount(); ++a) {
    distances_.push_back(space.graph(a).distancesTo(space.goal()[a]));
  }
}

double GoalHeuristic::operator()(std::span<const CompactState> state) const {
  double h = 0.0;
  for (std::size_t a = 0; a < distances_.size(); ++a) h += distances_[a][state[a]];
  return h;
}

int GoalHeuristic::firstUnreachableJoint(std::span<const CompactState> state) const {
  for (std::size_t a = 0; a < distances_.size(); ++a) {
    if (distances_[a][state[a]] == std::numeric_limits<double>::infinity()) {
      return static_cast<int>(a);
    }
  }
  return -1;
}

}  // namespace chaoreo
