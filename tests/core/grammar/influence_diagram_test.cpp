#include "core/grammar/influence_diagram.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace chaoreo {
namespace {

Skeleton namedSkeleton(const std::vector<std::pair<std::string, int>>& joints) {
  Skeleton s;
  for (const auto& [name, parent] : joints) s.joints.push_back(Joint{name, parent, {}, {}});
  return s;
}

TEST(InfluenceTopologyTest, FollowsTheHierarchySkippingMaskedJoints) {
  const Skeleton s = namedSkeleton({{"Hips", -1}, {"Spine", 0}, {"Neck", 1}, {"Head", 2}});
  const JointMask mask = JointMask::excluding(s, {"Neck"});
  const InfluenceTopology t = InfluenceTopology::fromSkeleton(s, mask);
  EXPECT_EQ(t.parent, (std::vector<int>{-1, 0, -1, 1}));
  EXPECT_NO_THROW(t.validate(s, mask));
  EXPECT_EQ(t.topologicalOrder(), (std::vector<int>{0, 1, 3}));
}

TEST(InfluenceTopologyTest, MirroredHangsRightJointsFromTheirLeftCounterparts) {
  const Skeleton s = namedSkeleton({{"hip", -1},
                                    {"lThigh", 0},
                                    {"lShin", 1},
                                    {"rThigh", 0},
                                    {"rShin", 3},
                                    {"RightArm", 0},
                                    {"LeftArm", 0}});
  const InfluenceTopology t = InfluenceTopology::mirrored(s, JointMask::all(s));
  EXPECT_EQ(t.parent[3], 1);  // rThigh <- lThigh
  EXPECT_EQ(t.parent[4], 2);  // rShin <- lShin
  EXPECT_EQ(t.parent[5], 6);  // RightArm <- LeftArm
  EXPECT_NO_THROW(t.validate(s, JointMask::all(s)));
}

TEST(InfluenceTopologyTest, ValidateRejectsCyclesAndSecondRoots) {
  const Skeleton s = namedSkeleton({{"a", -1}, {"b", 0}, {"c", 1}});
  const JointMask all = JointMask::all(s);
  EXPECT_THROW((InfluenceTopology{{-1, 2, 1}}.validate(s, all)), std::invalid_argument);
  EXPECT_THROW((InfluenceTopology{{-1, -1, 1}}.validate(s, all)), std::invalid_argument);
  EXPECT_THROW((InfluenceTopology{{-1, 0}}.validate(s, all)), std::invalid_argument);
}

TEST(InfluenceDiagramTest, ConditionalTablesFromHandCountedStates) {
  // parent 0 0 0 1 ; child 2 2 0 1  ->  P(2|0) = 2/3, P(0|0) = 1/3, P(1|1) = 1.
  const InfluenceTopology t{{-1, 0}};
  const std::vector<std::vector<std::vector<int>>> states = {{{0, 0, 0, 1}}, {{2, 2, 0, 1}}};
  const std::vector<int> sizes = {2, 3};
  const InfluenceDiagram d = InfluenceDiagram::fromStates(t, states, sizes);
  const auto row = d.childGiven(1, 0);
  ASSERT_EQ(row.size(), 2u);
  EXPECT_EQ(row[0].childState, 2);  // most likely first
  EXPECT_DOUBLE_EQ(row[0].probability, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(d.probability(1, 0, 0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(d.probability(1, 1, 1), 1.0);
  EXPECT_DOUBLE_EQ(d.probability(1, 1, 2), 0.0);
  EXPECT_EQ(d.entryCount(1), 3);
  EXPECT_THROW(d.childGiven(0, 0), std::out_of_range);
  const InfluenceDiagram again = InfluenceDiagram::fromCounts(t, {{}, d.counts(1)}, sizes);
  EXPECT_DOUBLE_EQ(again.probability(1, 0, 2), 2.0 / 3.0);
}

}  // namespace
}  // namespace chaoreo
