#pragma once
// A force-directed layout (Fruchterman & Reingold 1991) for small graphs: connected nodes
// attract, all nodes repel, the step cools each iteration. Deterministic: the start is a
// circle, so the same graph always gets the same picture.

#include <QPointF>
#include <span>
#include <vector>

namespace chaoreo {

struct LayoutEdge {
  int from = 0;
  int to = 0;
  double strength = 1.0;  // > 0; stronger edges pull their ends closer
};

// Positions in the unit square [0, 1]^2, one per node.
std::vector<QPointF> forceLayout(int nodeCount, std::span<const LayoutEdge> edges,
                                 int iterations = 300);

}  // namespace chaoreo
