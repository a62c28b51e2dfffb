#pragma once
// h(u) = sum over active joints of the least graph weight from u's state to the goal's state
// (Dijkstra from the goal on each reversed graph, once per search). Every body move moves every
// joint along one edge, so h never overestimates the remaining cost: it is admissible and
// consistent, and A* with it returns the least-cost path among the successors the beam allows.

#include <limits>
#include <span>
#include <vector>

#include "core/search/search_space.h"

namespace chaoreo {

class GoalHeuristic {
 public:
  explicit GoalHeuristic(const SearchSpace& space);

  // Least weight from `state` of active joint a to its goal state; infinity when unreachable.
  double distance(int a, int state) const { return distances_[a][state]; }
  double operator()(std::span<const CompactState> state) const;
  // The first active joint whose goal is unreachable from `state`, or -1.
  int firstUnreachableJoint(std::span<const CompactState> state) const;

 private:
  std::vector<std::vector<double>> distances_;
};

}  // namespace chaoreo
