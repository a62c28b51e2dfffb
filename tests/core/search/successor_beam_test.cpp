#include "core/search/successor_beam.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/core/search/tiny_grammar.h"

namespace chaoreo {
namespace {

using testing::makeTinyGrammar;

// Root joint 0 stays in state 0 or 1; child joint 1 takes states {0, 1} while the root is in 0
// and {1, 2} while it is in 1; child state 3 (seen once, with root 1) leads only to 2.
GrammarModel coupledGrammar() {
  std::vector<std::vector<std::vector<int>>> sequences(2);
  sequences[0] = {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}, {1, 1}};
  sequences[1] = {{0, 1, 0, 1, 0}, {2, 1, 2, 1, 2}, {3, 2}};
  return makeTinyGrammar({2, 4}, sequences);
}

std::set<std::vector<int>> successorsOf(const GrammarModel& model, std::vector<int> from,
                                        std::vector<int> goal, double minInfluence, int beam = 16,
                                        int reach = 0) {
  const SearchSpace space(model, from, goal);
  const GoalHeuristic heuristic(space);
  SearchSettings settings;
  settings.minInfluence = minInfluence;
  settings.beamWidth = beam;
  settings.influenceReach = reach;
  SuccessorBeam successorBeam(space, heuristic, settings);
  SuccessorSet out;
  successorBeam.expand(space.start(), out);
  std::set<std::vector<int>> states;
  for (int i = 0; i < out.size(); ++i) states.insert(space.expand(out.state(i, space.activeCount())));
  return states;
}

TEST(SuccessorBeam, TheInfluenceDiagramPrunesMovesNeverSeenWithTheParentsNewState) {
  const GrammarModel model = coupledGrammar();
  // The child may go 1 -> 0 or 1 -> 2, but state 2 was never seen while the root was in 0.
  EXPECT_EQ(successorsOf(model, {0, 1}, {0, 0}, 1e-9), (std::set<std::vector<int>>{{0, 0}}));
  EXPECT_EQ(successorsOf(model, {0, 1}, {0, 0}, 0.0),
            (std::set<std::vector<int>>{{0, 0}, {0, 2}}));
}

TEST(SuccessorBeam, AReachOfOneAlsoAllowsOneGraphStepFromWhatTheDiagramAllows) {
  const GrammarModel model = coupledGrammar();
  // With the root in 0 the diagram allows child states {0, 1}; 1 -> 2 is an edge of the child's
  // graph, so with reach 1 the move to 2 is allowed too.
  EXPECT_EQ(successorsOf(model, {0, 1}, {0, 0}, 1e-9, 16, 1),
            (std::set<std::vector<int>>{{0, 0}, {0, 2}}));
}

TEST(SuccessorBeam, FallsBackToTheGraphWhenTheDiagramAllowsNothing) {
  const GrammarModel model = coupledGrammar();
  // From child state 3 the only move is to 2, never seen with root state 0: kept anyway.
  EXPECT_EQ(successorsOf(model, {0, 3}, {0, 0}, 1e-9), (std::set<std::vector<int>>{{0, 2}}));
}

TEST(SuccessorBeam, KeepsAtMostBeamWidthSuccessorsBestFirst) {
  std::vector<std::vector<std::vector<int>>> sequences(2);
  sequences[0] = {{0, 1, 2, 0, 2, 1, 0, 0, 1, 1, 2, 2, 0}};
  sequences[1] = {{0, 2, 1, 0, 1, 2, 0, 2, 2, 0, 0, 1, 1}};
  const GrammarModel model = makeTinyGrammar({3, 3}, sequences);
  const SearchSpace space(model, std::vector<int>{0, 0}, std::vector<int>{2, 2});
  const GoalHeuristic heuristic(space);
  SearchSettings settings;
  settings.strategy = SearchStrategy::AStar;
  settings.minInfluence = 0.0;
  for (int beam : {1, 2, 4, 100}) {
    settings.beamWidth = beam;
    SuccessorBeam successorBeam(space, heuristic, settings);
    SuccessorSet out;
    successorBeam.expand(space.start(), out);
    ASSERT_GE(out.size(), 1);
    EXPECT_LE(out.size(), beam);
    for (int i = 1; i < out.size(); ++i) {
      EXPECT_LE(out.costs[i - 1] + out.heuristics[i - 1], out.costs[i] + out.heuristics[i] + 1e-12);
    }
    for (int i = 0; i < out.size(); ++i) {
      EXPECT_NEAR(out.heuristics[i], heuristic(out.state(i, space.activeCount())), 1e-12);
    }
  }
}

}  // namespace
}  // namespace chaoreo
