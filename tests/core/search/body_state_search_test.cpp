#include "core/search/body_state_search.h"

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <queue>

#include "tests/core/search/tiny_grammar.h"

namespace chaoreo {
namespace {

using testing::makeTinyGrammar;

// Three joints with 6 states each moving around rings at different paces, with dwelling, so
// that the joints must synchronise to meet the goal together.
GrammarModel ringGrammar() {
  std::vector<std::vector<std::vector<int>>> sequences(3);
  sequences[0] = {{0, 0, 1, 2, 3, 4, 5, 0, 1, 1, 2, 3, 4, 5, 0, 0, 1, 2}};
  sequences[1] = {{0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 0, 0, 1, 1, 2, 3, 3}};
  sequences[2] = {{0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5}};
  return makeTinyGrammar({6, 6, 6}, sequences);
}

// The exact least cost over the full cross product of moves (no beam, no pruning).
double bruteForceCost(const GrammarModel& model, const std::vector<int>& start,
                      const std::vector<int>& goal) {
  using State = std::vector<int>;
  std::map<State, double> best{{start, 0.0}};
  using Item = std::pair<double, State>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  queue.push({0.0, start});
  while (!queue.empty()) {
    auto [cost, state] = queue.top();
    queue.pop();
    if (state == goal) return cost;
    if (cost > best[state]) continue;
    std::vector<std::pair<State, double>> partial{{{}, 0.0}};
    for (int j = 0; j < model.jointCount(); ++j) {
      std::vector<std::pair<State, double>> next;
      for (const auto& [prefix, c] : partial) {
        for (const Transition& t : model.graph(j).successors(state[j])) {
          State s = prefix;
          s.push_back(t.to);
          next.push_back({s, c + t.weight});
        }
      }
      partial.swap(next);
    }
    for (const auto& [s, c] : partial) {
      const double total = cost + c;
      auto it = best.find(s);
      if (it == best.end() || total < it->second - 1e-12) {
        best[s] = total;
        queue.push({total, s});
      }
    }
  }
  return -1.0;
}

void expectValidPath(const GrammarModel& model, const SearchResult& r, const std::vector<int>& start) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), start);
  double cost = 0.0;
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    for (int j = 0; j < model.jointCount(); ++j) {
      const double w = model.graph(j).weight(r.path[k - 1][j], r.path[k][j]);
      ASSERT_NE(w, kNoEdge) << "step " << k << " joint " << j;
      cost += w;
    }
  }
  EXPECT_NEAR(cost, r.cost, 1e-9);
}

TEST(BodyStateSearch, AStarFindsTheLeastCostPathWhenNothingIsPruned) {
  const GrammarModel model = ringGrammar();
  for (const auto& [start, goal] : std::vector<std::pair<std::vector<int>, std::vector<int>>>{
           {{0, 0, 0}, {3, 2, 5}}, {{5, 4, 1}, {1, 1, 1}}, {{2, 0, 3}, {0, 5, 2}}}) {
    BodyStateSearch search{.model = &model, .start = start, .goal = goal};
    search.settings.searchRoot = true;
    search.settings.strategy = SearchStrategy::AStar;
    search.settings.beamWidth = 1000;
    search.settings.minInfluence = 0.0;
    const SearchResult r = search.run();
    ASSERT_TRUE(r.reachedGoal) << r.reason;
    EXPECT_EQ(r.stop, SearchStop::ReachedGoal);
    EXPECT_EQ(r.path.back(), goal);
    expectValidPath(model, r, start);
    EXPECT_NEAR(r.cost, bruteForceCost(model, start, goal), 1e-9);
    EXPECT_EQ(r.remainingHeuristic, 0.0);
    EXPECT_GT(r.startHeuristic, 0.0);
  }
}

TEST(BodyStateSearch, EveryStrategyReachesTheGoalWithAValidPath) {
  const GrammarModel model = ringGrammar();
  const std::vector<int> start{0, 0, 0};
  const std::vector<int> goal{4, 3, 2};
  double astarCost = 0.0;
  for (SearchStrategy strategy :
       {SearchStrategy::AStar, SearchStrategy::WeightedAStar, SearchStrategy::Greedy}) {
    BodyStateSearch search{.model = &model, .start = start, .goal = goal};
    search.settings.searchRoot = true;
    search.settings.strategy = strategy;
    const SearchResult r = search.run();
    ASSERT_TRUE(r.reachedGoal) << searchStrategyName(strategy) << ": " << r.reason;
    expectValidPath(model, r, start);
    if (strategy == SearchStrategy::AStar) astarCost = r.cost;
    EXPECT_GE(r.cost, astarCost - 1e-9) << searchStrategyName(strategy);
    EXPECT_LE(r.peakNodes, search.settings.maxNodes);
    EXPECT_GT(r.expansions, 0);
  }
}

TEST(BodyStateSearch, NeverHoldsMoreNodesThanTheBoundAndForgetsToStayWithinIt) {
  const GrammarModel model = ringGrammar();
  const std::vector<int> start{0, 0, 0};
  const std::vector<int> goal{3, 2, 5};
  bool anyForgot = false;
  for (int bound : {3, 5, 8, 12, 20, 40}) {
    BodyStateSearch search{.model = &model, .start = start, .goal = goal};
    search.settings.searchRoot = true;
    search.settings.strategy = SearchStrategy::AStar;
    search.settings.maxNodes = bound;
    search.settings.maxExpansions = 20000;
    const SearchResult r = search.run();
    EXPECT_LE(r.peakNodes, bound) << "bound " << bound;
    anyForgot = anyForgot || r.forgotten > 0;
    expectValidPath(model, r, start);
    if (bound >= 12) {
      EXPECT_TRUE(r.reachedGoal) << "bound " << bound << ": " << r.reason;
    } else if (!r.reachedGoal) {
      EXPECT_FALSE(r.reason.empty());
    }
  }
  EXPECT_TRUE(anyForgot);
}

TEST(BodyStateSearch, ReportsAnUnreachableJointByName) {
  // Joint 1 never returns to state 0 once it has left it.
  std::vector<std::vector<std::vector<int>>> sequences{{{0, 1, 0, 1, 0, 1}}, {{0, 1, 2, 1, 2, 1}}};
  const GrammarModel model = makeTinyGrammar({2, 3}, sequences);
  BodyStateSearch search{.model = &model, .start = {0, 2}, .goal = {1, 0}};
  search.settings.searchRoot = true;
  const SearchResult r = search.run();
  EXPECT_FALSE(r.reachedGoal);
  EXPECT_EQ(r.stop, SearchStop::Unreachable);
  EXPECT_NE(r.reason.find("joint1"), std::string::npos) << r.reason;
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.path.front(), (std::vector<int>{0, 2}));
}

// Stage 2 (docs/search.md, "Relaxing the diagram"): when the search honouring the influence
// diagram has not reached the goal after relaxInfluenceAfter expansions, it searches again
// without the pruning in what is left of the budgets, and says so.
TEST(BodyStateSearch, RelaxesTheInfluencePruningAfterItsExpansionShare) {
  std::vector<std::vector<std::vector<int>>> sequences(3);
  sequences[0] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0}};
  sequences[1] = {{0, 0, 0, 0}, {1, 1, 1, 1}, {0, 1}};
  sequences[2] = {{0, 1, 0, 1}, {1, 2, 1, 2}, {1, 1}};
  const GrammarModel model = makeTinyGrammar({1, 2, 3}, sequences);
  BodyStateSearch search{.model = &model, .start = {0, 0, 0}, .goal = {0, 0, 2}};
  search.settings.maxExpansions = 1;  // the goal is two steps away
  search.settings.relaxInfluenceAfter = 0;
  const SearchResult once = search.run();
  EXPECT_FALSE(once.reachedGoal);
  EXPECT_EQ(once.stop, SearchStop::ExpansionBudget);
  EXPECT_FALSE(once.relaxedInfluence);

  search.settings.maxExpansions = 100;
  search.settings.relaxInfluenceAfter = 1;
  const SearchResult relaxed = search.run();
  ASSERT_TRUE(relaxed.reachedGoal) << relaxed.reason;
  EXPECT_TRUE(relaxed.relaxedInfluence);
  EXPECT_NE(relaxed.reason.find("without the influence pruning"), std::string::npos)
      << relaxed.reason;
  EXPECT_NE(relaxed.reason.find("after 1 expansions"), std::string::npos) << relaxed.reason;
  EXPECT_GE(relaxed.expansions, 3);  // 1 in stage 1, then at least 2 more
  EXPECT_LE(relaxed.peakNodes, search.settings.maxNodes);
  EXPECT_EQ(relaxed.path.front(), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(relaxed.path.back(), (std::vector<int>{0, 0, 2}));

  // Without pruning to relax there is no second stage.
  search.settings.minInfluence = 0.0;
  search.settings.maxExpansions = 1;
  const SearchResult unpruned = search.run();
  EXPECT_FALSE(unpruned.relaxedInfluence);
  EXPECT_EQ(unpruned.stop, SearchStop::ExpansionBudget);
}

TEST(BodyStateSearch, StopsOnTheExpansionBudgetWithTheBestPartialPath) {
  // A chain with dwelling, so that every forward move has a positive weight.
  std::vector<std::vector<std::vector<int>>> sequences{
      {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9}}};
  const GrammarModel model = makeTinyGrammar({10}, sequences);
  BodyStateSearch search{.model = &model, .start = {0}, .goal = {9}};
  search.settings.searchRoot = true;
  search.settings.maxExpansions = 3;
  const SearchResult r = search.run();
  EXPECT_FALSE(r.reachedGoal);
  EXPECT_EQ(r.stop, SearchStop::ExpansionBudget);
  EXPECT_EQ(r.expansions, 3);
  ASSERT_EQ(r.path.size(), 4u);  // the start and three moves towards the goal
  EXPECT_EQ(r.path.back(), (std::vector<int>{3}));
  EXPECT_LT(r.remainingHeuristic, r.startHeuristic);
}

TEST(BodyStateSearch, FindsAPathOfExactlyTheRequestedLength) {
  const GrammarModel model = ringGrammar();
  const std::vector<int> start{0, 0, 0};
  const std::vector<int> goal{3, 2, 5};
  for (int steps : {5, 11, 17, 29}) {  // joint 2 has no self-loop: 0 -> 5 takes 5 + 6 m steps
    BodyStateSearch search{.model = &model, .start = start, .goal = goal};
    search.settings.searchRoot = true;
    search.settings.exactSteps = steps;
    const SearchResult r = search.run();
    ASSERT_TRUE(r.reachedGoal) << steps << ": " << r.reason;
    EXPECT_TRUE(r.exactLength);
    EXPECT_EQ(r.path.size(), static_cast<std::size_t>(steps) + 1);
    EXPECT_EQ(r.path.back(), goal);
    expectValidPath(model, r, start);
  }
  // Joint 2 needs at least 5 steps from 0 to 5: a shorter exact length falls back to free length.
  BodyStateSearch tooShort{.model = &model, .start = start, .goal = goal};
  tooShort.settings.searchRoot = true;
  tooShort.settings.exactSteps = 2;
  const SearchResult r = tooShort.run();
  EXPECT_TRUE(r.reachedGoal);
  EXPECT_FALSE(r.exactLength);
  EXPECT_GT(r.path.size(), 3u);
}

TEST(BodyStateSearch, StopsWhenCancelled) {
  const GrammarModel model = ringGrammar();
  std::atomic<bool> cancel{true};
  BodyStateSearch search{.model = &model, .start = {0, 0, 0}, .goal = {3, 2, 5}};
  search.settings.searchRoot = true;
  search.progress.cancelRequested = &cancel;
  const SearchResult r = search.run();
  EXPECT_EQ(r.stop, SearchStop::Cancelled);
  EXPECT_FALSE(r.reachedGoal);
  EXPECT_FALSE(r.path.empty());
}

TEST(BodyStateSearch, LeavesTheRootOutByDefault) {
  const GrammarModel model = ringGrammar();
  BodyStateSearch search{.model = &model, .start = {0, 0, 0}, .goal = {3, 2, 5}};
  const SearchResult r = search.run();
  ASSERT_TRUE(r.reachedGoal) << r.reason;
  for (const auto& body : r.path) EXPECT_EQ(body[0], kUnmodelledState);
  EXPECT_EQ(r.path.front()[2], 0);
  EXPECT_EQ(r.path.back()[1], 2);
  EXPECT_EQ(r.path.back()[2], 5);
}

TEST(BodyStateSearch, StartEqualToGoalIsAOneStatePath) {
  const GrammarModel model = ringGrammar();
  BodyStateSearch search{.model = &model, .start = {1, 2, 3}, .goal = {1, 2, 3}};
  search.settings.searchRoot = true;
  const SearchResult r = search.run();
  EXPECT_TRUE(r.reachedGoal);
  EXPECT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.naturalFrames(), 0);
}

TEST(BodyStateSearch, RejectsBadInput) {
  const GrammarModel model = ringGrammar();
  EXPECT_THROW((BodyStateSearch{.start = {0, 0, 0}, .goal = {0, 0, 0}}.run()), std::invalid_argument);
  EXPECT_THROW((BodyStateSearch{.model = &model, .start = {0, 0}, .goal = {0, 0, 0}}.run()),
               std::invalid_argument);
  EXPECT_THROW((BodyStateSearch{.model = &model, .start = {0, 0, 6}, .goal = {0, 0, 0}}.run()),
               std::invalid_argument);
  BodyStateSearch badWeight{.model = &model, .start = {0, 0, 0}, .goal = {1, 1, 1}};
  badWeight.settings.searchRoot = true;
  badWeight.settings.weight = 0.5;
  EXPECT_THROW(badWeight.run(), std::invalid_argument);
  BodyStateSearch badBound{.model = &model, .start = {0, 0, 0}, .goal = {1, 1, 1}};
  badBound.settings.searchRoot = true;
  badBound.settings.maxNodes = 1;
  EXPECT_THROW(badBound.run(), std::invalid_argument);
}

TEST(SearchNames, RoundTrip) {
  for (SearchStrategy s : {SearchStrategy::Greedy, SearchStrategy::AStar, SearchStrategy::WeightedAStar}) {
    EXPECT_EQ(parseSearchStrategy(searchStrategyName(s)), s);
  }
  EXPECT_FALSE(parseSearchStrategy("dfs").has_value());
  EXPECT_EQ(searchStopName(SearchStop::NodeBound), "node_bound");
}

}  // namespace
}  // namespace chaoreo
