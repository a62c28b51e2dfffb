#include "core/grammar/kinematic_bridges.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

#include "core/grammar/transition_graph.h"

namespace chaoreo {
namespace {

Eigen::Quaterniond aboutZ(double degrees) {
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
}

// Two clusters far apart: 0..3 near 0 degrees, 4..6 near 120 degrees.
Vocabulary twoClusters() {
  return Vocabulary(
      {aboutZ(0), aboutZ(5), aboutZ(10), aboutZ(15), aboutZ(120), aboutZ(126), aboutZ(131)});
}

bool linked(const std::vector<std::vector<int>>& links, int a, int b) {
  return std::binary_search(links[a].begin(), links[a].end(), b);
}

TEST(KinematicBridgesTest, SymmetricSortedWithoutSelfAndJoinsFarClusters) {
  const auto links = kinematicBridges(twoClusters(), 1);
  ASSERT_EQ(links.size(), 7u);
  for (int q = 0; q < 7; ++q) {
    EXPECT_TRUE(std::is_sorted(links[q].begin(), links[q].end()));
    EXPECT_FALSE(linked(links, q, q));
    for (int r : links[q]) EXPECT_TRUE(linked(links, r, q)) << q << " " << r;
  }
  // The spanning tree crosses the 105-degree gap once, between its closest pair (15 and 120).
  EXPECT_TRUE(linked(links, 3, 4));
  EXPECT_FALSE(linked(links, 0, 6));
  EXPECT_FALSE(linked(links, 0, 4));
  // Nearest neighbours: 0 -> 1 (5 degrees), 5 -> 4 (6 degrees).
  EXPECT_TRUE(linked(links, 0, 1));
  EXPECT_TRUE(linked(links, 5, 4));
}

TEST(KinematicBridgesTest, NearestCountAddsLocalAlternativesAndOneStateHasNone) {
  const auto tree = kinematicBridges(twoClusters(), 0);
  const auto wider = kinematicBridges(twoClusters(), 3);
  std::size_t treeLinks = 0;
  std::size_t widerLinks = 0;
  for (int q = 0; q < 7; ++q) {
    treeLinks += tree[q].size();
    widerLinks += wider[q].size();
    for (int r : tree[q]) EXPECT_TRUE(linked(wider, q, r));
  }
  EXPECT_EQ(treeLinks, 2u * 6u);  // a spanning tree of 7 states has 6 edges, both ways
  EXPECT_GT(widerLinks, treeLinks);
  EXPECT_TRUE(linked(wider, 0, 3));  // third nearest of 0
  EXPECT_TRUE(kinematicBridges(Vocabulary({aboutZ(30)}), 3)[0].empty());
  EXPECT_THROW(kinematicBridges(twoClusters(), -1), std::invalid_argument);
}

// Clip one walks 0 1 2 3 and clip two 4 5 6 (6 only at its end): observed, neither cluster reaches
// the other and nothing returns to 0. With bridges every state reaches every other; observed moves
// stay cheaper than any bridge; each state's probabilities still sum to 1.
TEST(KinematicBridgesTest, BridgedGraphIsStronglyConnectedAndPricesObservedMovesLower) {
  const std::vector<std::vector<int>> sequences = {{0, 0, 1, 1, 2, 2, 3, 3}, {4, 4, 5, 5, 6}};
  const auto links = kinematicBridges(twoClusters(), 1);
  const TransitionGraph plain = TransitionGraph::fromSequences(7, sequences, {});
  const TransitionGraph bridged = TransitionGraph::fromSequences(7, sequences, {}, links);
  EXPECT_EQ(plain.bridgeCount(), 0);
  EXPECT_EQ(plain.distancesTo(0)[3], kNoEdge);
  EXPECT_EQ(plain.distancesTo(4)[0], kNoEdge);
  EXPECT_GT(bridged.bridgeCount(), 0);
  for (int goal = 0; goal < 7; ++goal) {
    const std::vector<double> d = bridged.distancesTo(goal);
    for (int s = 0; s < 7; ++s) EXPECT_LT(d[s], kNoEdge) << s << " -> " << goal;
  }
  double cheapestBridge = kNoEdge;
  double dearestObserved = 0.0;
  for (int q = 0; q < 7; ++q) {
    double total = 0.0;
    for (const Transition& t : bridged.successors(q)) {
      total += std::exp(-t.weight);
      EXPECT_EQ(t.bridge, t.count == 0);
      if (t.bridge) {
        EXPECT_NE(t.from, t.to);
        EXPECT_TRUE(linked(links, t.from, t.to));
        EXPECT_EQ(plain.weight(t.from, t.to), kNoEdge);
        // A state that was left in the corpus pays for a bridge.
        if (bridged.outCount(q) > 0) cheapestBridge = std::min(cheapestBridge, t.weight);
      } else {
        dearestObserved = std::max(dearestObserved, t.weight);
        EXPECT_EQ(t.count, plain.count(t.from, t.to));
      }
    }
    EXPECT_NEAR(total, 1.0, 1e-12) << q;
  }
  EXPECT_GT(cheapestBridge, dearestObserved + 3.0);
  // The end of a clip (never left) leaves only by bridges: its move is then cheap.
  EXPECT_EQ(bridged.outCount(6), 0);
  EXPECT_LT(bridged.successors(6).front().weight, std::log(8.0));
}

TEST(KinematicBridgesTest, ZeroMassOrNoNeighboursAddsNothing) {
  const std::vector<std::vector<int>> sequences = {{0, 0, 1, 1, 2, 2, 3, 3}, {4, 4, 5, 5, 6}};
  const auto links = kinematicBridges(twoClusters(), 1);
  TransitionPolicy none;
  none.bridgeMass = 0.0;
  const TransitionGraph off = TransitionGraph::fromSequences(7, sequences, none, links);
  const TransitionGraph plain = TransitionGraph::fromSequences(7, sequences, {});
  EXPECT_EQ(off.bridgeCount(), 0);
  ASSERT_EQ(off.edgeCount(), plain.edgeCount());
  for (int e = 0; e < off.edgeCount(); ++e) {
    EXPECT_DOUBLE_EQ(off.edges()[e].weight, plain.edges()[e].weight);
  }
  TransitionPolicy negative;
  negative.bridgeMass = -1.0;
  EXPECT_THROW(TransitionGraph::fromSequences(7, sequences, negative, links),
               std::invalid_argument);
  const std::vector<std::vector<int>> tooFew(3);
  EXPECT_THROW(TransitionGraph::fromSequences(7, sequences, {}, tooFew), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
