#include "core/search/body_state_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/search/bounded_node_store.h"
#include "core/search/goal_heuristic.h"
#include "core/search/search_space.h"
#include "core/search/successor_beam.h"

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

}  // namespace

SearchResult BodyStateSearch::run() const {
  validate(*this);
  const auto began = Clock::now();
  const SearchSpace space(*model, start, goal);
  const GoalHeuristic heuristic(space);
  SuccessorBeam beam(space, heuristic, settings);
  BoundedNodeStore store(settings.maxNodes, space.activeCount());
  const auto elapsedMs = [&] {
    return std::chrono::duration<double, std::milli>(Clock::now() - began).count();
  };

  SearchResult result;
  const double h0 = heuristic(space.start());
  result.startHeuristic = h0;
  const auto finish = [&](int last, SearchStop stop, std::string reason) {
    std::vector<int> chain;
    for (int id = last; id >= 0; id = store.node(id).parent) chain.push_back(id);
    std::reverse(chain.begin(), chain.end());
    for (int id : chain) result.path.push_back(space.expand(store.state(id)));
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

  const int startId = store.add(space.start(), -1, 0.0, h0, priority(settings, 0.0, h0));
  store.node(startId).pinned = true;
  if (const int a = heuristic.firstUnreachableJoint(space.start()); a >= 0) {
    const int j = space.joint(a);
    return finish(startId, SearchStop::Unreachable,
                  fmt::format("joint '{}' cannot reach its goal state {} from state {} in its "
                              "transition graph",
                              model->skeleton().joints[j].name, goal[j], start[j]));
  }
  if (equalStates(space.start(), space.goal())) {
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
  const int activeCount = space.activeCount();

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
    if (equalStates(store.state(current), space.goal())) {
      return finish(current, SearchStop::ReachedGoal, "reached the goal");
    }
    ++result.expansions;
    store.beginExpansion(current);
    const bool wasPinned = store.node(current).pinned;
    store.node(current).pinned = true;
    beam.expand(store.state(current), successors);
    result.generated += successors.size();
    int reached = -1;
    for (int i = 0; i < successors.size(); ++i) {
      const auto state = successors.state(i, activeCount);
      const double g = store.node(current).g + successors.costs[i];
      const double h = successors.heuristics[i];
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
      if (goalAtGeneration && reached < 0 && equalStates(state, space.goal())) reached = id;
    }
    store.node(current).pinned = wasPinned;
    store.endExpansion(current);
    if (reached >= 0) return finish(reached, SearchStop::ReachedGoal, "reached the goal");
  }
}

}  // namespace chaoreo
