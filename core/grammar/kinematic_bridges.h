#pragma once
// Kinematic bridges: the unobserved transitions a joint's graph may still take, at a high price.
// A corpus of a few clips leaves each joint's transition graph with states that have no way in
// (seen only at a clip's start), no way out (seen only at its end) and separate chains that
// never join, so two random postures are often not connected at all. A small step to a nearby
// orientation is always kinematically plausible, so each state is linked, both ways, to
//  - its neighbours in the vocabulary's minimum spanning tree under the geodesic angle (this
//    alone makes every graph strongly connected: every state can reach every other), and
//  - its `nearest` nearest states (local alternatives, so the detours are not a single chain).
// TransitionGraph turns these links into edges of low probability (docs/grammar.md,
// "Kinematic prior"); observed transitions stay far cheaper.

#include <vector>

#include "core/grammar/vocabulary.h"

namespace chaoreo {

// result[q] = the states q is linked to, sorted, without q itself; symmetric (r in result[q]
// iff q in result[r]). Deterministic: ties are broken by state index. Empty for a one-state
// vocabulary. Costs O(size^2) time and O(size) memory.
std::vector<std::vector<int>> kinematicBridges(const Vocabulary& vocabulary, int nearest);

}  // namespace chaoreo
