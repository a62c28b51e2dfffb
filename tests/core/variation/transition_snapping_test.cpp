#include "core/variation/transition_snapping.h"

#include <gtest/gtest.h>

#include <numeric>
#include <set>
#include <stdexcept>

#include "core/variation/variation.h"

namespace chaoreo {
namespace {

using Outcome = TransitionSnap::Outcome;

std::vector<int> transitionFrames(const std::vector<int>& order) {
  std::vector<int> out;
  for (std::size_t i = 1; i < order.size(); ++i)
    if (order[i] != order[i - 1] + 1) out.push_back(static_cast<int>(i));
  return out;
}

// Source frames [from, from + n).
std::vector<int> run(int from, int n) {
  std::vector<int> r(static_cast<std::size_t>(n));
  std::iota(r.begin(), r.end(), from);
  return r;
}

std::vector<int> concat(std::initializer_list<std::vector<int>> runs) {
  std::vector<int> out;
  for (const auto& r : runs) out.insert(out.end(), r.begin(), r.end());
  return out;
}

TEST(TransitionSnapping, LaterPlaysTheRunBeforeOn) {
  // 0..9 then 50..59: the jump at frame 10 moved to the beat at 12.
  const std::vector<int> order = concat({run(0, 10), run(50, 10)});
  const std::vector<int> beats = {4, 12, 20};
  const SnappedOrder s =
      snapTransitionsToFrames(order, 100, std::vector<int>{10}, {.targets = beats, .maxShift = 5});
  EXPECT_EQ(s.order, concat({run(0, 12), run(52, 8)}));
  ASSERT_EQ(s.snaps.size(), 1u);
  EXPECT_EQ(s.snaps[0].outcome, Outcome::Moved);
  EXPECT_EQ(s.snaps[0].to, 12);
  EXPECT_EQ(transitionFrames(s.order), std::vector<int>{12});
}

TEST(TransitionSnapping, EarlierStartsTheRunAfterSooner) {
  const std::vector<int> order = concat({run(0, 10), run(50, 10)});
  const std::vector<int> beats = {8, 20};
  const SnappedOrder s =
      snapTransitionsToFrames(order, 100, std::vector<int>{10}, {.targets = beats, .maxShift = 5});
  EXPECT_EQ(s.order, concat({run(0, 8), run(48, 12)}));
  EXPECT_EQ(s.snaps[0].to, 8);
}

TEST(TransitionSnapping, NeverOntoOrPastANeighbour) {
  // Transitions at 10 and 13; the nearest beat to 10 is 13 (the neighbour), then 6.
  const std::vector<int> order = concat({run(0, 10), run(50, 3), run(80, 10)});
  const std::vector<int> beats = {6, 13};
  const SnappedOrder s =
      snapTransitionsToFrames(order, 100, std::vector<int>{10}, {.targets = beats, .maxShift = 4});
  EXPECT_EQ(s.snaps[0].to, 6);
  EXPECT_EQ(transitionFrames(s.order), (std::vector<int>{6, 13}));
  // With only the neighbour's frame in reach it stays.
  const std::vector<int> only = {13};
  const SnappedOrder t =
      snapTransitionsToFrames(order, 100, std::vector<int>{10}, {.targets = only, .maxShift = 4});
  EXPECT_EQ(t.order, order);
  EXPECT_EQ(t.snaps[0].outcome, Outcome::NoTargetNear);
}

TEST(TransitionSnapping, TheSourceBoundsHold) {
  // The run before ends on the source's last frame (99): it cannot play on; the earlier beat
  // would need source frame -2 for the run after: it stays.
  const std::vector<int> order = concat({run(90, 10), run(1, 10)});
  const std::vector<int> beats = {7, 12};
  const SnappedOrder s =
      snapTransitionsToFrames(order, 100, std::vector<int>{10}, {.targets = beats, .maxShift = 3});
  EXPECT_EQ(s.order, order);
  EXPECT_EQ(s.snaps[0].outcome, Outcome::SourceEnds);
  for (int f : s.order) {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, 100);
  }
}

TEST(TransitionSnapping, AFillAndTheFramesBesideItStay) {
  const std::vector<int> order = concat({run(0, 10), run(50, 10), run(20, 10)});
  const std::vector<int> beats = {12};
  const std::vector<FrameSpan> fills = {{12, 16}};  // frame 11 changes, beside 12
  const SnappedOrder s = snapTransitionsToFrames(
      order, 100, std::vector<int>{10}, {.targets = beats, .maxShift = 3, .locked = fills});
  EXPECT_EQ(s.order, order);
  EXPECT_EQ(s.snaps[0].outcome, Outcome::Locked);
  const std::vector<FrameSpan> farther = {{13, 16}};  // meets frame 12, which stays
  const SnappedOrder t = snapTransitionsToFrames(
      order, 100, std::vector<int>{10}, {.targets = beats, .maxShift = 3, .locked = farther});
  EXPECT_EQ(t.snaps[0].outcome, Outcome::Moved);
}

TEST(TransitionSnapping, WhatIsNotAMovableTransitionIsSaidSo) {
  const std::vector<int> order = concat({run(0, 10), run(50, 10)});
  const std::vector<int> beats = {10, 30};
  const SnappedOrder s = snapTransitionsToFrames(order, 100, std::vector<int>{10, 5, 5},
                                                 {.targets = beats, .maxShift = 3});
  ASSERT_EQ(s.snaps.size(), 2u);  // duplicates once, by frame
  EXPECT_EQ(s.snaps[0].from, 5);
  EXPECT_EQ(s.snaps[0].outcome, Outcome::NotATransition);
  EXPECT_EQ(s.snaps[1].outcome, Outcome::AlreadyOnTarget);
  EXPECT_EQ(s.order, order);
  EXPECT_THROW(snapTransitionsToFrames(std::vector<int>{0, 100}, 100, {}, {}),
               std::invalid_argument);
}

// The attractor's own order of a 600-frame clip, every transition asked to move onto a beat
// every 15 frames: each lands on one, unless it says why not; the length and the other
// transitions' frames stay.
TEST(TransitionSnapping, AChaoticVariationOnTheBeat) {
  const int n = 600;
  const Variation v = variationOrder(n, VariationSettings{});
  const std::vector<int> before = transitionFrames(v.order);
  ASSERT_GT(before.size(), 10u);
  std::vector<int> beats;
  for (int f = 3; f < n; f += 15) beats.push_back(f);
  const SnappedOrder s =
      snapTransitionsToFrames(v.order, n, before, {.targets = beats, .maxShift = 8});
  ASSERT_EQ(s.order.size(), v.order.size());
  const std::set<int> beatSet(beats.begin(), beats.end());
  const std::vector<int> after = transitionFrames(s.order);
  EXPECT_EQ(after.size(), before.size());
  int moved = 0;
  for (const TransitionSnap& snap : s.snaps) {
    if (snap.outcome == Outcome::Moved || snap.outcome == Outcome::AlreadyOnTarget) {
      EXPECT_TRUE(beatSet.count(snap.to)) << snap.from << " -> " << snap.to;
      moved += snap.outcome == Outcome::Moved;
    } else {
      EXPECT_EQ(snap.to, snap.from);
    }
  }
  EXPECT_GT(moved, static_cast<int>(before.size()) / 2);
  std::vector<int> expected;
  for (const TransitionSnap& snap : s.snaps) expected.push_back(snap.to);
  EXPECT_EQ(after, expected);
  for (int f : s.order) {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, n);
  }
}

}  // namespace
}  // namespace chaoreo
