#include "core/search/body_state_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/search/bounded_node_store.h"
#include "core/search/goal_heuristic.h"
#include "core/search/search_space.h"
#include "core/search/successor_beam.h"
#include "core/search/synchronised_heuristic.h"

namespace chaoreo {

namespace {

using Clock = std::chrono::steady_clock;
constexpr long kPollEvery = 16;  // expansions between clock / cancellation checks

void validate(const BodyStateSearch& job) {
  if (job.model == nullptr) throw std::invalid_argument("search: no grammar model");
  const SearchSettings& s = job.settings;
  if (!(s.weight >= 1.0)) throw std::invalid_argument("search: the weight must be >= 1");
  if (s.beamWidth < 1) throw std::invalid_argument("search: the beam width must be >= 1");
  if (s.maxNodes < 2) throw std::invalid_argument("search: the node bound must be >= 2");
  if (s.maxExpansions < 0) throw std::invalid_argument("search: the expansion budget is negative");
  if (s.exactSteps < 0 || s.exactSteps > 65535) {
    throw std::invalid_argument("search: the exact length must lie in 0..65535 steps");
  }
}

double priority(const SearchSettings& s, double g, double h) {
  switch (s.strategy) {
    case SearchStrategy::Greedy:
      return h;
    case SearchStrategy::AStar:
      return g + h;
    case SearchStrategy::WeightedAStar:
      return g + s.weight * h;
  }
  return g + h;
}

bool equalStates(std::span<const CompactState> a, std::span<const CompactState> b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

// One best-first search under `settings` (the job's own, or relaxed ones); the clock started
// at `began` for the whole job, so every stage shares the time budget.
SearchResult searchStage(const BodyStateSearch& job, const SearchSettings& settings,
                         Clock::time_point began) {
  const GrammarModel* model = job.model;
  const std::vector<int>& start = job.start;
  const std::vector<int>& goal = job.goal;
  const Progress& progress = job.progress;
  const SearchSpace space(*model, start, goal, settings.searchRoot);
  const GoalHeuristic heuristic(space);
  const int activeCount = space.activeCount();
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // The synchronised heuristic is used when the start can reach the goal within its horizon;
  // otherwise (or with horizon 0) the plain Dijkstra sum ranks and guides alone.
  const int target = settings.exactSteps;
  std::optional<SynchronisedHeuristic> synchronised;
  if ((settings.horizon > 0 || target > 0) && heuristic.firstUnreachableJoint(space.start()) < 0) {
    synchronised.emplace(space, std::max(settings.horizon, target));
  }
  // With an exact length the depth is part of the state (the last entry of a stored state).
  bool exact = target > 0 && synchronised.has_value();
  if (exact) {
    double h = 0.0;
    for (int a = 0; a < activeCount; ++a) h += synchronised->exact(a, target, space.start()[a]);
    exact = h < kInfinity;
  }
  if (synchronised && !exact && (*synchronised)(space.start()).h == kInfinity) synchronised.reset();
  const int width = activeCount + (exact ? 1 : 0);
  const auto jointsOf = [&](std::span<const CompactState> state) { return state.first(activeCount); };
  const auto depthOf = [&](std::span<const CompactState> state) { return exact ? state[activeCount] : 0; };
  // h and the relaxed plan's length (steps left) of a stored state.
  const auto estimate = [&](std::span<const CompactState> state) -> SynchronisedHeuristic::Value {
    const auto joints = jointsOf(state);
    if (exact) {
      const int left = target - depthOf(state);
      if (left < 0) return {kInfinity, 0};
      double h = 0.0;
      for (int a = 0; a < activeCount && h < kInfinity; ++a) h += synchronised->exact(a, left, joints[a]);
      return {h, left};
    }
    if (synchronised) {
      const auto v = (*synchronised)(joints);
      if (v.h < kInfinity) return v;
    }
    return {heuristic(joints), 0};
  };
  const auto isGoal = [&](std::span<const CompactState> state) {
    return equalStates(jointsOf(state), space.goal()) && (!exact || depthOf(state) == target);
  };
  SuccessorBeam beam(space, heuristic, settings, synchronised ? &*synchronised : nullptr);
  BoundedNodeStore store(settings.maxNodes, width);
  std::vector<CompactState> startState(space.start().begin(), space.start().end());
  if (exact) startState.push_back(0);
  std::vector<CompactState> successorState(static_cast<std::size_t>(width));
  const auto elapsedMs = [&] {
    return std::chrono::duration<double, std::milli>(Clock::now() - began).count();
  };

  SearchResult result;
  const double h0 = estimate(startState).h;
  result.exactLength = exact;
  result.startHeuristic = h0;
  const auto finish = [&](int last, SearchStop stop, std::string reason) {
    std::vector<int> chain;
    for (int id = last; id >= 0; id = store.node(id).parent) chain.push_back(id);
    std::reverse(chain.begin(), chain.end());
    for (int id : chain) result.path.push_back(space.expand(jointsOf(store.state(id))));
    result.cost = store.node(last).g;
    result.remainingHeuristic = store.node(last).h;
    result.stop = stop;
    result.reachedGoal = stop == SearchStop::ReachedGoal;
    result.reason = std::move(reason);
    result.peakNodes = store.peak();
    result.forgotten = store.forgotten();
    result.milliseconds = elapsedMs();
    return result;
  };

  const int startId = store.add(startState, -1, 0.0, h0, priority(settings, 0.0, h0));
  store.node(startId).pinned = true;
  if (const int a = heuristic.firstUnreachableJoint(space.start()); a >= 0) {
    const int j = space.joint(a);
    return finish(startId, SearchStop::Unreachable,
                  fmt::format("joint '{}' cannot reach its goal state {} from state {} in its "
                              "transition graph",
                              model->skeleton().joints[j].name, goal[j], start[j]));
  }
  if (isGoal(startState)) {
    return finish(startId, SearchStop::ReachedGoal, "the start is the goal");
  }

  int best = startId;  // least h so far: the end of the partial path if the goal is not reached
  const auto improveBest = [&](int id) {
    const auto& n = store.node(id);
    const auto& b = store.node(best);
    if (n.h < b.h || (n.h == b.h && n.g < b.g)) {
      if (best != startId) store.node(best).pinned = false;
      best = id;
      store.node(best).pinned = true;
    }
  };
  const bool goalAtGeneration = settings.strategy == SearchStrategy::Greedy;
  bool memoryExhausted = false;
  SuccessorSet successors;

  while (true) {
    if (!store.hasOpen()) {
      if (memoryExhausted) {
        return finish(best, SearchStop::NodeBound,
                      fmt::format("the node bound ({}) is too small for a path to the goal",
                                  settings.maxNodes));
      }
      return finish(best, SearchStop::FrontierExhausted,
                    "no body state the successor rule allows leads to the goal");
    }
    if (result.expansions % kPollEvery == 0) {
      if (progress.cancelled()) return finish(best, SearchStop::Cancelled, "cancelled");
      if (settings.timeLimitMs > 0.0 && elapsedMs() > settings.timeLimitMs) {
        return finish(best, SearchStop::TimeBudget,
                      fmt::format("the time budget ({} ms) ran out", settings.timeLimitMs));
      }
      if (h0 > 0.0) progress.report(1.0 - store.node(best).h / h0, "search");
    }
    if (result.expansions >= settings.maxExpansions) {
      return finish(best, SearchStop::ExpansionBudget,
                    fmt::format("the expansion budget ({}) ran out", settings.maxExpansions));
    }

    const int current = store.popBest();
    if (isGoal(store.state(current))) {
      return finish(current, SearchStop::ReachedGoal, "reached the goal");
    }
    ++result.expansions;
    store.beginExpansion(current);
    const bool wasPinned = store.node(current).pinned;
    store.node(current).pinned = true;
    beam.expand(jointsOf(store.state(current)), successors, estimate(store.state(current)).steps);
    const int childDepth = depthOf(store.state(current)) + 1;
    result.generated += successors.size();
    int reached = -1;
    for (int i = 0; i < successors.size(); ++i) {
      const auto moved = successors.state(i, activeCount);
      std::copy(moved.begin(), moved.end(), successorState.begin());
      if (exact) successorState[activeCount] = static_cast<CompactState>(childDepth);
      const std::span<const CompactState> state = successorState;
      const double g = store.node(current).g + successors.costs[i];
      const double h = synchronised ? estimate(state).h : successors.heuristics[i];
      if (h == kInfinity) continue;  // cannot finish (in the exact number of steps)
      // Pathmax keeps f monotone along a path, which SMA*'s backed-up values rely on.
      const double f = goalAtGeneration ? h
                                        : std::max(priority(settings, g, h), store.node(current).f);
      if (const int held = store.find(state); held >= 0) {
        const auto& n = store.node(held);
        if (g < n.g && n.children == 0) store.reparent(held, current, g, f);
        continue;
      }
      if (store.size() == store.capacity()) {
        bool anyForgettable = false;
        if (!store.makeRoom(f, anyForgettable)) {
          if (anyForgettable) {
            store.forgetNewcomer(current, f);
          } else {
            memoryExhausted = true;  // only the path to the pinned nodes is held: nowhere to go
          }
          continue;
        }
      }
      const int id = store.add(state, current, g, h, f);
      improveBest(id);
      if (goalAtGeneration && reached < 0 && isGoal(state)) reached = id;
    }
    store.node(current).pinned = wasPinned;
    store.endExpansion(current);
    if (reached >= 0) return finish(reached, SearchStop::ReachedGoal, "reached the goal");
  }
}

}  // namespace

SearchResult BodyStateSearch::run() const {
  validate(*this);
  const auto began = Clock::now();
  // Stage 1 honours the influence diagram; if that has not reached the goal within
  // relaxInfluenceAfter expansions (the diagram's pruning and the heuristic, which ignores it,
  // disagree), stage 2 searches again without the pruning in what is left of the budgets.
  const bool twoStages = settings.relaxInfluenceAfter > 0 && settings.minInfluence > 0.0;
  SearchSettings strict = settings;
  if (twoStages)
    strict.maxExpansions = std::min(settings.maxExpansions, settings.relaxInfluenceAfter);
  SearchResult first = searchStage(*this, strict, began);
  if (!twoStages || first.reachedGoal || first.expansions >= settings.maxExpansions) return first;
  if (first.stop == SearchStop::Unreachable || first.stop == SearchStop::Cancelled ||
      first.stop == SearchStop::TimeBudget) {
    return first;
  }
  SearchSettings relaxed = settings;
  relaxed.minInfluence = 0.0;
  relaxed.maxExpansions = settings.maxExpansions - first.expansions;
  SearchResult second = searchStage(*this, relaxed, began);
  second.expansions += first.expansions;
  second.generated += first.generated;
  second.forgotten += first.forgotten;
  second.peakNodes = std::max(second.peakNodes, first.peakNodes);
  second.relaxedInfluence = true;
  second.reason = fmt::format(
      "{}, without the influence pruning (which stopped after {} "
      "expansions: {})",
      second.reason, first.expansions, first.reason);
  return second;
}

}  // namespace chaoreo
