#include "core/grammar/transition_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace chaoreo {
namespace {

// Sequence 0 0 1 0 2 (one clip) and 1 1 (another): counted pairs 0->0, 0->1, 1->0, 0->2, 1->1.
const std::vector<std::vector<int>> kSequences = {{0, 0, 1, 0, 2}, {1, 1}};

TEST(TransitionGraphTest, CountedWeightsAreExactNegativeLogConditionals) {
  const TransitionGraph g = TransitionGraph::fromSequences(3, kSequences, {});
  EXPECT_EQ(g.outCount(0), 3);  // 0->0, 0->1, 0->2
  EXPECT_EQ(g.outCount(1), 2);  // 1->0, 1->1
  EXPECT_EQ(g.outCount(2), 0);  // last frame of a clip
  EXPECT_EQ(g.count(0, 1), 1);
  EXPECT_EQ(g.count(1, 1), 1);
  EXPECT_DOUBLE_EQ(g.weight(0, 0), std::log(3.0));
  EXPECT_DOUBLE_EQ(g.weight(0, 2), std::log(3.0));
  EXPECT_DOUBLE_EQ(g.weight(1, 0), std::log(2.0));
  EXPECT_DOUBLE_EQ(g.probability(1, 1), 0.5);
  EXPECT_EQ(g.weight(2, 0), kNoEdge);  // unseen: no edge
  EXPECT_EQ(g.probability(1, 2), 0.0);
  EXPECT_EQ(g.edgeCount(), 5);
}

TEST(TransitionGraphTest, NothingIsCountedAcrossClipBoundaries) {
  // 2 ends clip one and 1 starts clip two: 2 -> 1 must not exist.
  const TransitionGraph g = TransitionGraph::fromSequences(3, kSequences, {});
  EXPECT_EQ(g.count(2, 1), 0);
}

TEST(TransitionGraphTest, CollapsedCountsOnlyChangesAndPricesStaying) {
  TransitionPolicy policy;
  policy.selfLoops = SelfLoopPolicy::Collapsed;
  policy.selfLoopWeight = 0.25;
  const TransitionGraph g = TransitionGraph::fromSequences(3, kSequences, policy);
  EXPECT_EQ(g.outCount(0), 2);  // 0->1, 0->2 (the stay 0->0 collapsed)
  EXPECT_DOUBLE_EQ(g.weight(0, 1), std::log(2.0));
  EXPECT_DOUBLE_EQ(g.weight(1, 0), 0.0);  // the only change out of 1
  EXPECT_DOUBLE_EQ(g.weight(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(g.weight(2, 2), 0.25);
  EXPECT_EQ(g.count(0, 0), 0);
}

TEST(TransitionGraphTest, ExcludedHasNoSelfLoops) {
  TransitionPolicy policy;
  policy.selfLoops = SelfLoopPolicy::Excluded;
  const TransitionGraph g = TransitionGraph::fromSequences(3, kSequences, policy);
  for (const Transition& t : g.edges()) EXPECT_NE(t.from, t.to);
  EXPECT_EQ(g.edgeCount(), 3);
}

TEST(TransitionGraphTest, SmoothingFlattensObservedSuccessorsOnly) {
  // From 0: 0->1 three times, 0->2 once. alpha = 1: P = 4/6 and 2/6.
  const std::vector<std::vector<int>> seq = {{0, 1}, {0, 1}, {0, 1}, {0, 2}};
  TransitionPolicy policy;
  policy.smoothing = 1.0;
  const TransitionGraph g = TransitionGraph::fromSequences(3, seq, policy);
  EXPECT_NEAR(g.probability(0, 1), 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(g.probability(0, 2), 2.0 / 6.0, 1e-12);
  EXPECT_EQ(g.weight(0, 0), kNoEdge);
}

TEST(TransitionGraphTest, ShortestPathsForwardAndReversed) {
  // 0 -> 1 -> 2 is cheaper than 0 -> 2 directly.
  std::vector<Transition> counts = {{0, 1, 9, 0}, {0, 2, 1, 0}, {1, 2, 1, 0}};
  const TransitionGraph g = TransitionGraph::fromCounts(4, counts, {});
  const double w01 = std::log(10.0 / 9.0);
  const double w02 = std::log(10.0);
  ASSERT_NEAR(g.weight(0, 1), w01, 1e-12);
  ASSERT_NEAR(g.weight(1, 2), 0.0, 1e-12);
  const auto from = g.distancesFrom(0);
  EXPECT_NEAR(from[2], w01, 1e-12);
  EXPECT_LT(from[2], w02);
  EXPECT_EQ(from[3], kNoEdge);
  const auto to = g.distancesTo(2);
  EXPECT_NEAR(to[0], w01, 1e-12);
  EXPECT_NEAR(to[1], 0.0, 1e-12);
  EXPECT_NEAR(to[2], 0.0, 1e-12);
  EXPECT_EQ(to[3], kNoEdge);
  const auto path = g.shortestPath(0, 2);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->states, (std::vector<int>{0, 1, 2}));
  EXPECT_NEAR(path->weight, w01, 1e-12);
  EXPECT_FALSE(g.shortestPath(2, 0));
  EXPECT_EQ(g.predecessors(2).size(), 2u);
  EXPECT_EQ(g.successors(0).size(), 2u);
}

TEST(TransitionGraphTest, RejectsBadInput) {
  EXPECT_THROW(TransitionGraph::fromSequences(2, std::vector<std::vector<int>>{{0, 2}}, {}),
               std::invalid_argument);
  std::vector<Transition> zero = {{0, 1, 0, 0}};
  EXPECT_THROW(TransitionGraph::fromCounts(2, zero, {}), std::invalid_argument);
  TransitionPolicy negative;
  negative.smoothing = -1;
  EXPECT_THROW(TransitionGraph::fromSequences(2, kSequences, negative), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
