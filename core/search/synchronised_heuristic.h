#pragma once
// A tighter h for the body search. The plain sum of per-joint Dijkstra distances
// (GoalHeuristic) lets each joint arrive whenever it likes, but a body reaches the goal only
// when every joint is at its goal state *at the same step*; a joint whose goal state has no
// self-loop, or a cheap path of the wrong length, must take a detour. This heuristic solves that
// relaxation exactly for paths of up to `horizon` steps: per joint, by dynamic programming on
// its graph, E_j[k][s] = least weight of a walk of exactly k steps from s to the goal state, and
// h(u) = min over k <= horizon of sum_j E_j[k][u_j]. It ignores only the influence diagram, so
// it is admissible for paths of at most `horizon` steps and never below GoalHeuristic.

#include <span>
#include <vector>

#include "core/search/goal_heuristic.h"
#include "core/search/search_space.h"

namespace chaoreo {

class SynchronisedHeuristic {
 public:
  SynchronisedHeuristic(const SearchSpace& space, int horizon);

  int horizon() const { return horizon_; }
  // E_a[steps][state]; infinity when no walk of exactly `steps` steps reaches the goal.
  double exact(int a, int steps, int state) const {
    return table_[a][static_cast<std::size_t>(steps) * stateCounts_[a] + state];
  }
  struct Value {
    double h = 0.0;
    int steps = 0;  // the k of the minimum: the relaxation's best path length
  };
  // h(u) and its best length; h is infinity when no length up to the horizon works.
  Value operator()(std::span<const CompactState> state) const;

 private:
  int horizon_;
  std::vector<int> stateCounts_;
  std::vector<std::vector<double>> table_;  // per active joint: (horizon + 1) x states
};

}  // namespace chaoreo
