#pragma once
// One joint's transition graph G^lambda over its vocabulary states (the seed's section 2.2.1):
// an edge q -> r for each transition seen in the corpus between consecutive frames, with
// weight w(q, r) = -log P(r | q) = log C(q) - log C(q, r). Unseen transitions have no edge
// (infinite weight), except kinematic bridges: when the builder is given a state's kinematic
// neighbours (kinematic_bridges.h) and the policy's bridgeMass > 0, each unobserved
// neighbour gets an edge of low probability. Self-loops, smoothing and bridges follow
// TransitionPolicy (docs/grammar.md).

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace chaoreo {

inline constexpr double kNoEdge = std::numeric_limits<double>::infinity();

// How the joint staying in the same state between consecutive frames is counted.
enum class SelfLoopPolicy {
  // Default. Every consecutive frame pair counts, q -> q included, as the seed's counts do:
  // self-loop weights reflect how long the joint dwells, moving edges how it leaves.
  Counted,
  // Runs of one state collapse to a single visit before counting, so C(q, r) counts only
  // changes; every state then gets a self-loop of weight `selfLoopWeight` (count 0)
  // (staying is allowed and priced by the caller's choice, not by the frame rate).
  Collapsed,
  // As Collapsed, but no self-loops at all: the joint must move at every step.
  Excluded,
};
std::string_view selfLoopPolicyName(SelfLoopPolicy policy);
std::optional<SelfLoopPolicy> parseSelfLoopPolicy(std::string_view name);  // "counted", ...

struct TransitionPolicy {
  SelfLoopPolicy selfLoops = SelfLoopPolicy::Counted;
  double selfLoopWeight = 0.0;  // Collapsed only; must be >= 0 and finite
  // Additive smoothing alpha >= 0 over the *observed* successors of q only:
  // P(r|q) = (C(q,r) + alpha) / (C(q) + alpha * outDegree(q)). It flattens the estimate
  // for rarely seen states without inventing transitions (unseen stays infinite). 0 = none.
  double smoothing = 0.0;
  // Kinematic prior: a pseudo-count `bridgeMass` >= 0 shared equally by the unobserved
  // kinematic neighbours u(q) of q (bridges), P(r|q) = (bridgeMass / u(q)) / D(q) for them and
  // D(q) = C(q) + alpha * outDegree(q) + bridgeMass the denominator of every edge of q.
  // 0 = no bridges. Only used when the builder is given the neighbours.
  double bridgeMass = 0.01;
  // How many nearest states each state is linked to besides its spanning-tree neighbours
  // (kinematicBridges' `nearest`); >= 0.
  int bridgeNearest = 3;
};

// One edge with its evidence. In successors(q) `from == q`; in predecessors(r) `to == r`.
struct Transition {
  int from = 0;
  int to = 0;
  std::int64_t count = 0;  // C(from, to) after the self-loop policy (0 for a policy self-loop)
  double weight = 0;       // -log P(to | from) >= 0
  bool bridge = false;     // a kinematic bridge: never observed (count 0), from != to
};

// A path through one graph and its total weight (sum of edge weights).
struct GraphPath {
  std::vector<int> states;  // first = source, last = target
  double weight = 0;
};

class TransitionGraph {
 public:
  TransitionGraph() = default;

  // Counts the transitions of each state sequence (one per clip: nothing is counted across
  // clip boundaries). States must be in [0, stateCount); throws std::invalid_argument
  // otherwise or for an invalid policy.
  // `bridges[q]` (empty, or one list per state, as kinematicBridges returns) are the states q
  // may bridge to when policy.bridgeMass > 0.
  static TransitionGraph fromSequences(int stateCount, std::span<const std::vector<int>> sequences,
                                       const TransitionPolicy& policy,
                                       std::span<const std::vector<int>> bridges = {});
  // From raw counts C(from, to) (the model file stores these; weights are recomputed).
  // Duplicate pairs are summed; counts must be > 0; self-loop pairs are ignored under the
  // Collapsed/Excluded policies. Throws std::invalid_argument for bad input.
  static TransitionGraph fromCounts(int stateCount, std::span<const Transition> counts,
                                    const TransitionPolicy& policy,
                                    std::span<const std::vector<int>> bridges = {});

  int stateCount() const { return stateCount_; }
  int edgeCount() const { return static_cast<int>(edges_.size()); }  // bridges included
  int bridgeCount() const { return bridgeCount_; }
  const TransitionPolicy& policy() const { return policy_; }

  // Out-edges of `state`, sorted by `to`. Empty for a state never left (a dead end).
  std::span<const Transition> successors(int state) const;
  // In-edges of `state`, sorted by `from` (the reversed graph, for searches from the goal).
  std::span<const Transition> predecessors(int state) const;
  // Every edge, sorted by (from, to).
  std::span<const Transition> edges() const { return edges_; }

  // C(q): corpus transitions out of q after the self-loop policy (sum of out-counts).
  std::int64_t outCount(int state) const;
  // C(q, r), 0 when unseen.
  std::int64_t count(int from, int to) const;
  // w(q, r), kNoEdge when there is no edge.
  double weight(int from, int to) const;
  // P(r | q) = exp(-w), 0 when there is no edge.
  double probability(int from, int to) const;

  // Dijkstra from `source`: result[s] = least total weight source ~> s, kNoEdge if unreachable.
  std::vector<double> distancesFrom(int source) const;
  // Dijkstra on the reversed graph: result[s] = least total weight s ~> goal (the search's
  // heuristic h for one joint), kNoEdge if the goal cannot be reached from s.
  std::vector<double> distancesTo(int goal) const;
  // Least-weight path, nullopt if `to` is unreachable. from == to gives the one-state path.
  std::optional<GraphPath> shortestPath(int from, int to) const;

 private:
  void index();  // builds offsets and the reversed edge list from edges_

  int stateCount_ = 0;
  TransitionPolicy policy_;
  std::vector<Transition> edges_;        // sorted by (from, to)
  std::vector<int> outOffsets_;          // stateCount_ + 1
  std::vector<Transition> reversed_;     // sorted by (to, from)
  std::vector<int> inOffsets_;           // stateCount_ + 1
  std::vector<std::int64_t> outCounts_;  // C(q)
  int bridgeCount_ = 0;
};

}  // namespace chaoreo
