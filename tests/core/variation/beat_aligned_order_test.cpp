#include "core/variation/beat_aligned_order.h"

#include <gtest/gtest.h>

#include <set>

#include "core/variation/variation.h"

namespace chaoreo {
namespace {

std::set<int> transitionFrames(const std::vector<int>& order) {
  std::set<int> out;
  for (std::size_t i = 1; i < order.size(); ++i)
    if (order[i] != order[i - 1] + 1) out.insert(static_cast<int>(i));
  return out;
}

BeatAlignment everyNFrames(int n, int length, int minRun = 0) {
  BeatAlignment a;
  for (int f = n, beat = 1; f < length; f += n, ++beat) a.cuts.push_back({f, beat});
  a.minRunBeats = minRun;
  return a;
}

// The real attractor's order of a 600-frame clip: every transition moves onto a cut frame.
TEST(BeatAlignedOrder, EveryTransitionLandsOnACutFrame) {
  const int n = 600;
  const Variation v = variationOrder(n, VariationSettings{});
  ASSERT_GT(transitionFrames(v.order).size(), 10u);
  const BeatAlignment a = everyNFrames(15, n);
  const std::vector<int> aligned = alignCutsToBeats(v.order, n, a);
  std::set<int> cuts;
  for (const auto& c : a.cuts) cuts.insert(c.frame);
  const auto t = transitionFrames(aligned);
  EXPECT_GT(t.size(), 5u);  // the attractor still moves the dance
  for (int f : t) EXPECT_TRUE(cuts.count(f)) << "transition at frame " << f;
  for (int s : aligned) {
    EXPECT_GE(s, 0);
    EXPECT_LT(s, n);
  }
  // At each cut it jumps to where the attractor is (or earlier when the run would not fit).
  for (int f : t) EXPECT_LE(aligned[f], v.order[f]);
}

TEST(BeatAlignedOrder, MinimumRunInBeats) {
  const int n = 600;
  VariationSettings settings;
  settings.perturbation = {1.0, 0, 0};
  const Variation v = variationOrder(n, settings);
  const std::vector<int> aligned = alignCutsToBeats(v.order, n, everyNFrames(10, n, 4));
  int previous = 0;
  for (int f : transitionFrames(aligned)) {
    EXPECT_EQ(f % 10, 0);
    EXPECT_GE(f - previous, 40) << f;
    previous = f;
  }
}

TEST(BeatAlignedOrder, RunsNeverPassTheSourceEnd) {
  // The attractor holds on the last frame: the aligned order must jump back on a cut instead of
  // running off (or holding) the end.
  const int n = 50;
  std::vector<int> order(200);
  for (int i = 0; i < 200; ++i) order[static_cast<std::size_t>(i)] = std::min(i, n - 1);
  const BeatAlignment a = everyNFrames(8, 200);
  const std::vector<int> aligned = alignCutsToBeats(order, n, a);
  for (int f : transitionFrames(aligned)) EXPECT_EQ(f % 8, 0) << f;
  for (int s : aligned) EXPECT_LT(s, n);
}

TEST(BeatAlignedOrder, NoCutsPlaysStraightThrough) {
  std::vector<int> order = {0, 1, 2, 30, 31, 5, 6};
  EXPECT_EQ(alignCutsToBeats(order, 40, {}), (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_THROW(alignCutsToBeats(order, 0, {}), std::invalid_argument);
  BeatAlignment bad;
  bad.cuts = {{3, 0}, {2, 1}};
  EXPECT_THROW(alignCutsToBeats(order, 40, bad), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
