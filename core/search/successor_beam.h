#pragma once
// The successor rule of the in-betweening search (docs/search.md, "Successors"). The full
// cross-product of every joint's moves is exponential, so successors are built joint by joint
// in influence-diagram order (parents first) as a beam of partial body states:
//  1. a joint's candidate moves are its out-edges in its transition graph whose target can
//     still reach the joint's goal state (finite heuristic);
//  2. for a child joint, a move to r is kept only if P(child = r | parent's *new* state) >=
//     minInfluence in the influence diagram; if that leaves no move for a partial state, all of
//     its candidate moves are kept (the diagram prunes, it never creates a dead end);
//  3. each partial state is scored by the strategy's f increment of the joints chosen so far
//     (greedy: sum d_j; A*: sum w_j + d_j; weighted A*: sum w_j + W d_j, with w_j the edge weight
//     and d_j the joint's distance to its goal), and only the `beamWidth` best are extended.
//     With a SynchronisedHeuristic and the current state's best length k, d_j is E_j[k - 1]:
//     the joint's cost to the goal in exactly the remaining steps of the relaxed plan; moves
//     that cannot finish in k - 1 steps are dropped unless a partial state has no other.
// The result is the beamWidth body states of least f among those the rule allows, best first.

#include <span>
#include <vector>

#include "core/search/goal_heuristic.h"
#include "core/search/search_settings.h"
#include "core/search/search_space.h"
#include "core/search/synchronised_heuristic.h"

namespace chaoreo {

// Successors in a flat buffer: successor i's state is states[i * activeCount, ...).
struct SuccessorSet {
  std::vector<CompactState> states;
  std::vector<double> costs;       // sum of the edge weights of the move
  std::vector<double> heuristics;  // h of the successor
  int size() const { return static_cast<int>(costs.size()); }
  std::span<const CompactState> state(int i, int activeCount) const {
    return {states.data() + static_cast<std::size_t>(i) * activeCount,
            static_cast<std::size_t>(activeCount)};
  }
};

class SuccessorBeam {
 public:
  // Keeps references: space and heuristic must outlive the beam.
  // `synchronised` may be null (rank by Dijkstra distances only).
  SuccessorBeam(const SearchSpace& space, const GoalHeuristic& heuristic,
                const SearchSettings& settings, const SynchronisedHeuristic* synchronised = nullptr);

  // Replaces `out` with the successors of `state`, sorted by f increment (best first).
  // `steps` is the state's best length under the synchronised heuristic (0: not used).
  // out.heuristics holds the ranking distances' sums (the Dijkstra h when steps is 0).
  void expand(std::span<const CompactState> state, SuccessorSet& out, int steps = 0);

 private:
  struct Candidate {
    double score;
    double cost;
    double heuristic;
    int partial;
    CompactState next;
  };
  double increment(double weight, double distance) const;

  const SearchSpace& space_;
  const GoalHeuristic& heuristic_;
  const SynchronisedHeuristic* synchronised_;
  SearchStrategy strategy_;
  double weight_;
  int beamWidth_;
  double minInfluence_;
  int influenceReach_;
  // Double-buffered partial states (beamWidth rows of activeCount) and their scores.
  std::vector<CompactState> partials_;
  std::vector<CompactState> nextPartials_;
  std::vector<double> scores_, costs_, heuristics_;
  std::vector<double> nextScores_, nextCosts_, nextHeuristics_;
  std::vector<Candidate> candidates_;
  std::vector<char> allowed_;  // scratch marks of the moves the diagram allows, per state
  std::vector<int> touched_;   // the states marked in allowed_, to clear them
};

}  // namespace chaoreo
