#include "core/search/synchronised_heuristic.h"

#include <algorithm>
#include <limits>

namespace chaoreo {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

SynchronisedHeuristic::SynchronisedHeuristic(const SearchSpace& space, int horizon)
    : horizon_(std::max(0, horizon)) {
  const int active = space.activeCount();
  stateCounts_.resize(active);
  table_.resize(active);
  for (int a = 0; a < active; ++a) {
    const TransitionGraph& graph = space.graph(a);
    const int n = graph.stateCount();
    stateCounts_[a] = n;
    std::vector<double>& t = table_[a];
    t.assign(static_cast<std::size_t>(horizon_ + 1) * n, kInfinity);
    t[space.goal()[a]] = 0.0;
    for (int k = 1; k <= horizon_; ++k) {
      const double* previous = t.data() + static_cast<std::size_t>(k - 1) * n;
      double* current = t.data() + static_cast<std::size_t>(k) * n;
      for (const Transition& e : graph.edges()) {
        const double via = e.weight + previous[e.to];
        if (via < current[e.from]) current[e.from] = via;
      }
    }
  }
}

SynchronisedHeuristic::Value SynchronisedHeuristic::operator()(
    std::span<const CompactState> state) const {
  Value best{kInfinity, 0};
  for (int k = 0; k <= horizon_; ++k) {
    double sum = 0.0;
    for (std::size_t a = 0; a < table_.size() && sum < best.h; ++a) {
      sum += table_[a][static_cast<std::size_t>(k) * stateCounts_[a] + state[a]];
    }
    if (sum < best.h) best = {sum, k};
  }
  return best;
}

}  // namespace chaoreo
