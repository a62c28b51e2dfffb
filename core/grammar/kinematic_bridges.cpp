#include "core/grammar/kinematic_bridges.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace chaoreo {

namespace {

// |p.q| ranks pairs exactly as the geodesic angle 2 acos |p.q| does (larger = closer), without
// the acos.
double closeness(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) {
  return std::abs(p.coeffs().dot(q.coeffs()));
}

}  // namespace

std::vector<std::vector<int>> kinematicBridges(const Vocabulary& vocabulary, int nearest) {
  if (nearest < 0) throw std::invalid_argument("kinematic bridges: nearest must be >= 0");
  const int n = vocabulary.size();
  const auto states = vocabulary.states();
  std::vector<std::vector<int>> links(n);
  const auto link = [&](int a, int b) {
    links[a].push_back(b);
    links[b].push_back(a);
  };
  if (n < 2) return links;

  // Prim's algorithm on the complete graph, dense form: O(n^2), no edge list.
  std::vector<double> best(n, -std::numeric_limits<double>::infinity());
  std::vector<int> via(n, -1);
  std::vector<bool> inTree(n, false);
  int current = 0;
  inTree[0] = true;
  for (int added = 1; added < n; ++added) {
    int next = -1;
    for (int s = 0; s < n; ++s) {
      if (inTree[s]) continue;
      const double c = closeness(states[current], states[s]);
      if (c > best[s]) {
        best[s] = c;
        via[s] = current;
      }
      if (next < 0 || best[s] > best[next]) next = s;
    }
    inTree[next] = true;
    link(next, via[next]);
    current = next;
  }

  if (nearest > 0) {
    std::vector<std::pair<double, int>> order;
    order.reserve(static_cast<std::size_t>(n - 1));
    for (int q = 0; q < n; ++q) {
      order.clear();
      for (int r = 0; r < n; ++r) {
        if (r != q) order.push_back({-closeness(states[q], states[r]), r});
      }
      const int k = std::min<int>(nearest, static_cast<int>(order.size()));
      std::partial_sort(order.begin(), order.begin() + k, order.end());
      for (int i = 0; i < k; ++i) link(q, order[i].second);
    }
  }
  for (std::vector<int>& l : links) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return links;
}

}  // namespace chaoreo
