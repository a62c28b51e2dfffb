#pragma once
// The influence diagram (the seed's section 2.2.2): a tree over the modelled joints, rooted
// at the skeleton root, where a parent's state conditions its child's: for every tree edge a
// sparse table P(child = r | parent = q) estimated from frames where both are observed.
// The topology is replaceable (lumping, mirrored counterparts): build an InfluenceTopology,
// edit parents, validate, then train on it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/grammar/corpus.h"
#include "core/motion/skeleton.h"

namespace chaoreo {

// parent[j] = the node conditioning joint j, -1 for the root and for unmodelled joints.
struct InfluenceTopology {
  std::vector<int> parent;  // per skeleton joint

  // The skeleton hierarchy restricted to modelled joints: a joint whose skeleton parent is
  // masked out hangs from its nearest modelled ancestor. The root must be modelled.
  static InfluenceTopology fromSkeleton(const Skeleton& skeleton, const JointMask& mask);
  // fromSkeleton, then each joint named right*/Right*/r* (case-insensitive "right" or a
  // leading 'r' before an upper-case letter, e.g. rShldr) whose left counterpart
  // (left*/l*) is modelled hangs from that counterpart instead of its skeleton parent, so the
  // mirrored pair is coupled (the seed's "combine left and right counterparts").
  static InfluenceTopology mirrored(const Skeleton& skeleton, const JointMask& mask);

  // Throws std::invalid_argument naming the problem unless: one parent entry per joint,
  // exactly one root (a modelled joint with parent -1), every modelled non-root joint's parent
  // is modelled, unmodelled joints have parent -1, and there is no cycle.
  void validate(const Skeleton& skeleton, const JointMask& mask) const;
  // Modelled joints in an order where every parent comes before its children (root first).
  std::vector<int> topologicalOrder() const;
  std::vector<int> children(int joint) const;
  int root() const;  // -1 when there is none
};

// One row entry of a conditional table.
struct ConditionalEntry {
  int childState = 0;
  std::int64_t count = 0;  // frames with parent = q and child = r
  double probability = 0;  // count / frames with parent = q
};

class InfluenceDiagram {
 public:
  InfluenceDiagram() = default;

  // `states[j][c]` = snapped state sequence of joint j in clip c (empty for unmodelled
  // joints); `stateCounts[j]` = vocabulary size of joint j. Validates the topology.
  static InfluenceDiagram fromStates(const InfluenceTopology& topology,
                                     const std::vector<std::vector<std::vector<int>>>& states,
                                     std::span<const int> stateCounts);

  // Raw co-occurrence counts of one edge, for the model file: (parentState, childState, count).
  struct CountEntry {
    int parentState = 0;
    int childState = 0;
    std::int64_t count = 0;
  };
  // Rebuilds from stored counts; throws std::invalid_argument for out-of-range states,
  // non-positive counts or a bad topology.
  static InfluenceDiagram fromCounts(const InfluenceTopology& topology,
                                     const std::vector<std::vector<CountEntry>>& countsPerJoint,
                                     std::span<const int> stateCounts);

  const InfluenceTopology& topology() const { return topology_; }
  int parentOf(int joint) const { return topology_.parent.at(joint); }

  // P(child = r | parent = q) for every r seen with q, sorted by probability descending
  // (ties by state). Empty when q was never observed (the caller decides the fallback, e.g.
  // the child's graph alone). Throws std::out_of_range for a root/unmodelled child.
  std::span<const ConditionalEntry> childGiven(int childJoint, int parentState) const;
  // P(child = r | parent = q), 0 when never seen together.
  double probability(int childJoint, int parentState, int childState) const;
  // Number of non-zero entries of the edge's table.
  int entryCount(int childJoint) const;
  // Every (parentState, childState, count) of the edge into `childJoint`, sorted.
  std::vector<CountEntry> counts(int childJoint) const;

 private:
  struct Table {
    std::vector<int> rowOffsets;            // parent state count + 1
    std::vector<ConditionalEntry> entries;  // rows by parent state
  };
  static Table buildTable(std::vector<CountEntry> counts, int parentStates);

  InfluenceTopology topology_;
  std::vector<Table> tables_;  // per child joint; empty for the root and unmodelled joints
};

}  // namespace chaoreo
