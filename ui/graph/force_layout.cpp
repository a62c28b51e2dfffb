#include "ui/graph/force_layout.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chaoreo {

std::vector<QPointF> forceLayout(int nodeCount, std::span<const LayoutEdge> edges, int iterations) {
  std::vector<QPointF> p(static_cast<std::size_t>(nodeCount));
  if (nodeCount == 0) return p;
  for (int i = 0; i < nodeCount; ++i) {
    const double a = 2 * std::numbers::pi * i / nodeCount;
    p[static_cast<std::size_t>(i)] = {0.5 + 0.4 * std::cos(a), 0.5 + 0.4 * std::sin(a)};
  }
  const double k = std::sqrt(1.0 / nodeCount);  // ideal edge length in the unit square
  double temperature = 0.1;
  std::vector<QPointF> move(p.size());
  for (int it = 0; it < iterations; ++it) {
    std::fill(move.begin(), move.end(), QPointF());
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        QPointF d = p[i] - p[j];
        const double dist = std::max(1e-4, std::hypot(d.x(), d.y()));
        const QPointF push = d / dist * (k * k / dist);
        move[i] += push;
        move[j] -= push;
      }
    }
    for (const LayoutEdge& e : edges) {
      if (e.from == e.to) continue;
      auto& a = p[static_cast<std::size_t>(e.from)];
      auto& b = p[static_cast<std::size_t>(e.to)];
      const QPointF d = a - b;
      const double dist = std::max(1e-4, std::hypot(d.x(), d.y()));
      const QPointF pull = d / dist * (dist * dist / k) * std::min(e.strength, 4.0);
      move[static_cast<std::size_t>(e.from)] -= pull;
      move[static_cast<std::size_t>(e.to)] += pull;
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double length = std::hypot(move[i].x(), move[i].y());
      if (length > 0) p[i] += move[i] / length * std::min(length, temperature);
      // A weak pull to the centre keeps separate components on the page.
      p[i] += (QPointF(0.5, 0.5) - p[i]) * 0.01;
    }
    temperature = std::max(0.002, temperature * 0.985);
  }
  // Fit into the unit square.
  double x0 = p[0].x(), x1 = x0, y0 = p[0].y(), y1 = y0;
  for (const QPointF& q : p) {
    x0 = std::min(x0, q.x());
    x1 = std::max(x1, q.x());
    y0 = std::min(y0, q.y());
    y1 = std::max(y1, q.y());
  }
  const double w = std::max(1e-9, x1 - x0), h = std::max(1e-9, y1 - y0);
  for (QPointF& q : p) q = {(q.x() - x0) / w, (q.y() - y0) / h};
  return p;
}

}  // namespace chaoreo
