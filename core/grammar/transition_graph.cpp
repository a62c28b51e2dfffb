#include "core/grammar/transition_graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <queue>
#include <stdexcept>

#include "core/util/enum_names.h"

namespace chaoreo {

namespace {
constexpr EnumName<SelfLoopPolicy> kSelfLoopPolicyNames[] = {
    {SelfLoopPolicy::Counted, "counted"},
    {SelfLoopPolicy::Collapsed, "collapsed"},
    {SelfLoopPolicy::Excluded, "excluded"}};
}  // namespace

// Falls back to "counted", the default policy, so a model file always names one it reads.
std::string_view selfLoopPolicyName(SelfLoopPolicy policy) {
  return enumName(kSelfLoopPolicyNames, policy, "counted");
}

std::optional<SelfLoopPolicy> parseSelfLoopPolicy(std::string_view name) {
  return enumFromName(kSelfLoopPolicyNames, name);
}

namespace {

void validatePolicy(const TransitionPolicy& policy) {
  if (!(policy.smoothing >= 0) || !std::isfinite(policy.smoothing)) {
    throw std::invalid_argument(
        fmt::format("smoothing must be finite and >= 0, got {}", policy.smoothing));
  }
  if (!(policy.selfLoopWeight >= 0) || !std::isfinite(policy.selfLoopWeight)) {
    throw std::invalid_argument(
        fmt::format("self-loop weight must be finite and >= 0, got {}", policy.selfLoopWeight));
  }
  if (!(policy.bridgeMass >= 0) || !std::isfinite(policy.bridgeMass)) {
    throw std::invalid_argument(
        fmt::format("bridge mass must be finite and >= 0, got {}", policy.bridgeMass));
  }
  if (policy.bridgeNearest < 0) {
    throw std::invalid_argument(
        fmt::format("bridge neighbour count must be >= 0, got {}", policy.bridgeNearest));
  }
}

void checkState(int state, int stateCount) {
  if (state < 0 || state >= stateCount) {
    throw std::invalid_argument(
        fmt::format("state {} is outside the vocabulary of {} states", state, stateCount));
  }
}

}  // namespace

TransitionGraph TransitionGraph::fromSequences(int stateCount,
                                               std::span<const std::vector<int>> sequences,
                                               const TransitionPolicy& policy,
                                               std::span<const std::vector<int>> bridges) {
  std::vector<Transition> counts;
  const bool countStays = policy.selfLoops == SelfLoopPolicy::Counted;
  std::map<std::pair<int, int>, std::int64_t> pairs;
  for (const std::vector<int>& sequence : sequences) {
    for (int s : sequence) checkState(s, stateCount);
    for (std::size_t t = 1; t < sequence.size(); ++t) {
      const int from = sequence[t - 1];
      const int to = sequence[t];
      if (from == to && !countStays) continue;  // a run collapses to one visit
      ++pairs[{from, to}];
    }
  }
  counts.reserve(pairs.size());
  for (const auto& [pair, n] : pairs) counts.push_back({pair.first, pair.second, n, 0});
  return fromCounts(stateCount, counts, policy, bridges);
}

TransitionGraph TransitionGraph::fromCounts(int stateCount, std::span<const Transition> counts,
                                            const TransitionPolicy& policy,
                                            std::span<const std::vector<int>> bridges) {
  if (stateCount < 0) throw std::invalid_argument("negative state count");
  validatePolicy(policy);
  if (!bridges.empty() && static_cast<int>(bridges.size()) != stateCount) {
    throw std::invalid_argument(
        fmt::format("{} bridge lists for {} states", bridges.size(), stateCount));
  }
  TransitionGraph graph;
  graph.stateCount_ = stateCount;
  graph.policy_ = policy;
  std::map<std::pair<int, int>, std::int64_t> pairs;
  for (const Transition& t : counts) {
    checkState(t.from, stateCount);
    checkState(t.to, stateCount);
    if (t.from == t.to && policy.selfLoops != SelfLoopPolicy::Counted) continue;
    if (t.count <= 0) {
      throw std::invalid_argument(
          fmt::format("transition {} -> {} has count {}, must be > 0", t.from, t.to, t.count));
    }
    pairs[{t.from, t.to}] += t.count;
  }
  graph.outCounts_.assign(stateCount, 0);
  std::vector<int> degree(stateCount, 0);
  for (const auto& [pair, n] : pairs) {
    graph.outCounts_[pair.first] += n;
    ++degree[pair.first];
  }
  // Per state, its unobserved kinematic neighbours: they share the bridge pseudo-count.
  const bool bridging = policy.bridgeMass > 0.0 && !bridges.empty();
  std::vector<std::vector<int>> unobserved(bridging ? stateCount : 0);
  if (bridging) {
    for (int q = 0; q < stateCount; ++q) {
      for (int r : bridges[q]) {
        checkState(r, stateCount);
        if (r != q && !pairs.contains({q, r})) unobserved[q].push_back(r);
      }
    }
  }
  const double alpha = policy.smoothing;
  const auto denominator = [&](int q) {
    const double mass = bridging && !unobserved[q].empty() ? policy.bridgeMass : 0.0;
    return static_cast<double>(graph.outCounts_[q]) + alpha * degree[q] + mass;
  };
  for (const auto& [pair, n] : pairs) {
    const double numerator = static_cast<double>(n) + alpha;
    // log C(q) - log C(q, r), exactly 0 when q has a single successor and no bridge.
    const double weight = std::max(0.0, std::log(denominator(pair.first)) - std::log(numerator));
    graph.edges_.push_back({pair.first, pair.second, n, weight});
  }
  for (std::size_t q = 0; q < unobserved.size(); ++q) {
    const std::vector<int>& targets = unobserved[q];
    if (targets.empty()) continue;
    const double share = policy.bridgeMass / static_cast<double>(targets.size());
    const double weight =
        std::max(0.0, std::log(denominator(static_cast<int>(q))) - std::log(share));
    for (int r : targets) graph.edges_.push_back({static_cast<int>(q), r, 0, weight, true});
    graph.bridgeCount_ += static_cast<int>(targets.size());
  }
  if (policy.selfLoops == SelfLoopPolicy::Collapsed) {
    // Staying is allowed everywhere at a fixed price; unvisited states are unreachable anyway,
    // and giving every state the loop keeps a saved-and-reloaded graph identical.
    for (int s = 0; s < stateCount; ++s) graph.edges_.push_back({s, s, 0, policy.selfLoopWeight});
  }
  graph.index();
  return graph;
}

void TransitionGraph::index() {
  const auto byFromTo = [](const Transition& a, const Transition& b) {
    return std::tie(a.from, a.to) < std::tie(b.from, b.to);
  };
  std::sort(edges_.begin(), edges_.end(), byFromTo);
  edges_.erase(std::unique(edges_.begin(), edges_.end(),
                           [](const Transition& a, const Transition& b) {
                             return a.from == b.from && a.to == b.to;
                           }),
               edges_.end());
  reversed_ = edges_;
  std::sort(reversed_.begin(), reversed_.end(), [](const Transition& a, const Transition& b) {
    return std::tie(a.to, a.from) < std::tie(b.to, b.from);
  });
  outOffsets_.assign(stateCount_ + 1, 0);
  inOffsets_.assign(stateCount_ + 1, 0);
  for (const Transition& t : edges_) {
    ++outOffsets_[t.from + 1];
    ++inOffsets_[t.to + 1];
  }
  for (int s = 0; s < stateCount_; ++s) {
    outOffsets_[s + 1] += outOffsets_[s];
    inOffsets_[s + 1] += inOffsets_[s];
  }
  if (outCounts_.size() != static_cast<std::size_t>(stateCount_)) outCounts_.assign(stateCount_, 0);
}

std::span<const Transition> TransitionGraph::successors(int state) const {
  if (state < 0 || state >= stateCount_) throw std::out_of_range("state out of range");
  return std::span(edges_).subspan(outOffsets_[state], outOffsets_[state + 1] - outOffsets_[state]);
}

std::span<const Transition> TransitionGraph::predecessors(int state) const {
  if (state < 0 || state >= stateCount_) throw std::out_of_range("state out of range");
  return std::span(reversed_).subspan(inOffsets_[state], inOffsets_[state + 1] - inOffsets_[state]);
}

std::int64_t TransitionGraph::outCount(int state) const {
  if (state < 0 || state >= stateCount_) throw std::out_of_range("state out of range");
  return outCounts_[state];
}

namespace {
const Transition* findEdge(std::span<const Transition> out, int to) {
  const auto it = std::lower_bound(out.begin(), out.end(), to,
                                   [](const Transition& t, int target) { return t.to < target; });
  return it != out.end() && it->to == to ? &*it : nullptr;
}
}  // namespace

std::int64_t TransitionGraph::count(int from, int to) const {
  const Transition* t = findEdge(successors(from), to);
  return t ? t->count : 0;
}

double TransitionGraph::weight(int from, int to) const {
  const Transition* t = findEdge(successors(from), to);
  return t ? t->weight : kNoEdge;
}

double TransitionGraph::probability(int from, int to) const {
  const Transition* t = findEdge(successors(from), to);
  return t ? std::exp(-t->weight) : 0.0;
}

namespace {

// Dijkstra over one direction of the graph; `previous` (optional) receives the tree.
std::vector<double> dijkstra(int stateCount, int source,
                             const std::function<std::span<const Transition>(int)>& neighbours,
                             bool forward, std::vector<int>* previous) {
  std::vector<double> distance(stateCount, kNoEdge);
  if (previous) previous->assign(stateCount, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  distance[source] = 0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, s] = open.top();
    open.pop();
    if (d > distance[s]) continue;
    for (const Transition& t : neighbours(s)) {
      const int next = forward ? t.to : t.from;
      const double candidate = d + t.weight;
      if (candidate < distance[next]) {
        distance[next] = candidate;
        if (previous) (*previous)[next] = s;
        open.push({candidate, next});
      }
    }
  }
  return distance;
}

}  // namespace

std::vector<double> TransitionGraph::distancesFrom(int source) const {
  if (source < 0 || source >= stateCount_) throw std::out_of_range("state out of range");
  return dijkstra(
      stateCount_, source, [this](int s) { return successors(s); }, true, nullptr);
}

std::vector<double> TransitionGraph::distancesTo(int goal) const {
  if (goal < 0 || goal >= stateCount_) throw std::out_of_range("state out of range");
  return dijkstra(
      stateCount_, goal, [this](int s) { return predecessors(s); }, false, nullptr);
}

std::optional<GraphPath> TransitionGraph::shortestPath(int from, int to) const {
  if (from < 0 || from >= stateCount_ || to < 0 || to >= stateCount_) {
    throw std::out_of_range("state out of range");
  }
  std::vector<int> previous;
  const std::vector<double> distance = dijkstra(
      stateCount_, from, [this](int s) { return successors(s); }, true, &previous);
  if (distance[to] == kNoEdge) return std::nullopt;
  GraphPath path;
  path.weight = distance[to];
  for (int s = to; s != -1; s = previous[s]) {
    path.states.push_back(s);
    if (s == from) break;
  }
  std::reverse(path.states.begin(), path.states.end());
  return path;
}

}  // namespace chaoreo
