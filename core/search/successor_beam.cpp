#include "core/search/successor_beam.h"

#include <algorithm>
#include <limits>

namespace chaoreo {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

SuccessorBeam::SuccessorBeam(const SearchSpace& space, const GoalHeuristic& heuristic,
                             const SearchSettings& settings,
                             const SynchronisedHeuristic* synchronised)
    : space_(space),
      heuristic_(heuristic),
      synchronised_(synchronised),
      strategy_(settings.strategy),
      weight_(settings.weight),
      beamWidth_(std::max(1, settings.beamWidth)),
      minInfluence_(settings.minInfluence),
      influenceReach_(settings.influenceReach) {
  const std::size_t rows = static_cast<std::size_t>(beamWidth_) * space.activeCount();
  partials_.resize(rows);
  nextPartials_.resize(rows);
  int largest = 0;
  for (int a = 0; a < space.activeCount(); ++a) {
    largest = std::max(largest, space.graph(a).stateCount());
  }
  allowed_.assign(static_cast<std::size_t>(largest), 0);
}

double SuccessorBeam::increment(double weight, double distance) const {
  switch (strategy_) {
    case SearchStrategy::Greedy:
      return distance;
    case SearchStrategy::AStar:
      return weight + distance;
    case SearchStrategy::WeightedAStar:
      return weight + weight_ * distance;
  }
  return weight + distance;
}

void SuccessorBeam::expand(std::span<const CompactState> state, SuccessorSet& out, int steps) {
  const bool onPlan = synchronised_ != nullptr && steps > 0;
  const int activeCount = space_.activeCount();
  const InfluenceDiagram& influence = space_.model().influence();
  out.states.clear();
  out.costs.clear();
  out.heuristics.clear();

  int partialCount = 1;
  scores_.assign(1, 0.0);
  costs_.assign(1, 0.0);
  heuristics_.assign(1, 0.0);
  for (int a = 0; a < activeCount; ++a) {
    candidates_.clear();
    const auto edges = space_.graph(a).successors(state[a]);
    for (int p = 0; p < partialCount; ++p) {
      const CompactState* row = partials_.data() + static_cast<std::size_t>(p) * activeCount;
      const std::size_t first = candidates_.size();
      bool anyAllowed = false;
      std::span<const ConditionalEntry> conditional;
      if (space_.parentJoint(a) >= 0 && minInfluence_ > 0.0) {
        const int parentState =
            space_.parentActive(a) >= 0 ? row[space_.parentActive(a)] : space_.parentFixedState(a);
        conditional = influence.childGiven(space_.joint(a), parentState);
        // Rows are sorted by probability, so the allowed moves are a prefix; with a reach of 1
        // each one's successors in the child's graph are allowed too.
        for (const ConditionalEntry& e : conditional) {
          if (e.probability < minInfluence_) break;
          if (!allowed_[e.childState]) touched_.push_back(e.childState);
          allowed_[e.childState] = 1;
          if (influenceReach_ > 0) {
            for (const Transition& t : space_.graph(a).successors(e.childState)) {
              if (!allowed_[t.to]) touched_.push_back(t.to);
              allowed_[t.to] = 1;
            }
          }
        }
      }
      // On the relaxed plan a move must let the joint finish in the remaining steps; if no
      // move can (the plan's length does not suit this partial state), rank by Dijkstra.
      bool planFits = false;
      if (onPlan) {
        for (const Transition& edge : edges) {
          if (synchronised_->exact(a, steps - 1, edge.to) < kInfinity) {
            planFits = true;
            break;
          }
        }
      }
      for (const Transition& edge : edges) {
        const double distance = planFits ? synchronised_->exact(a, steps - 1, edge.to)
                                         : heuristic_.distance(a, edge.to);
        if (distance == kInfinity) continue;
        const bool allowed = conditional.empty() || allowed_[edge.to] != 0;
        anyAllowed = anyAllowed || allowed;
        candidates_.push_back({scores_[p] + increment(edge.weight, distance),
                               costs_[p] + edge.weight, heuristics_[p] + distance, allowed ? p : -1 - p,
                               static_cast<CompactState>(edge.to)});
      }
      for (int t : touched_) allowed_[t] = 0;
      touched_.clear();
      // Drop the disallowed moves of this partial unless they are all it has.
      if (anyAllowed) {
        auto begin = candidates_.begin() + static_cast<std::ptrdiff_t>(first);
        candidates_.erase(std::remove_if(begin, candidates_.end(),
                                         [](const Candidate& c) { return c.partial < 0; }),
                          candidates_.end());
      } else {
        for (std::size_t i = first; i < candidates_.size(); ++i) {
          candidates_[i].partial = -1 - candidates_[i].partial;
        }
      }
    }
    if (candidates_.empty()) return;  // this joint cannot move anywhere useful: no successor

    const auto byScore = [](const Candidate& x, const Candidate& y) { return x.score < y.score; };
    const int kept = std::min<int>(beamWidth_, static_cast<int>(candidates_.size()));
    std::partial_sort(candidates_.begin(), candidates_.begin() + kept, candidates_.end(), byScore);
    nextScores_.resize(kept);
    nextCosts_.resize(kept);
    nextHeuristics_.resize(kept);
    for (int k = 0; k < kept; ++k) {
      const Candidate& c = candidates_[k];
      const CompactState* from = partials_.data() + static_cast<std::size_t>(c.partial) * activeCount;
      CompactState* to = nextPartials_.data() + static_cast<std::size_t>(k) * activeCount;
      std::copy(from, from + a, to);
      to[a] = c.next;
      nextScores_[k] = c.score;
      nextCosts_[k] = c.cost;
      nextHeuristics_[k] = c.heuristic;
    }
    partials_.swap(nextPartials_);
    scores_.swap(nextScores_);
    costs_.swap(nextCosts_);
    heuristics_.swap(nextHeuristics_);
    partialCount = kept;
  }
  out.states.assign(partials_.begin(),
                    partials_.begin() + static_cast<std::ptrdiff_t>(partialCount) * activeCount);
  out.costs = costs_;
  out.heuristics = heuristics_;
}

}  // namespace chaoreo
