#include "core/variation/variation.h"

#include <gtest/gtest.h>

#include <cstring>
#include <numeric>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

std::vector<int> identity(int n) {
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  return order;
}

int framesInRunsOfAtLeast(const std::vector<int>& order, int minimum) {
  int frames = 0;
  for (const auto& run : consecutiveRuns(order)) {
    if (run.length() >= minimum) frames += run.length();
  }
  return frames;
}

// The runs are FrameSpans of output frames: a new one starts at every jump, backwards,
// forwards or onto the same frame, and an empty order has none.
TEST(Variation, ConsecutiveRunsSplitAtEveryJump) {
  const std::vector<FrameSpan> expected = {{0, 3}, {3, 5}, {5, 6}, {6, 7}, {7, 9}};
  EXPECT_EQ(consecutiveRuns({3, 4, 5, 0, 1, 9, 9, 2, 3}), expected);
  EXPECT_EQ(consecutiveRuns({7}), (std::vector<FrameSpan>{{0, 1}}));
  EXPECT_TRUE(consecutiveRuns({}).empty());
}

TEST(Variation, ZeroPerturbationReproducesTheOrderForEveryMapping) {
  for (const ChaoticSystem& system : {rosslerBradleyStuart(), rosslerClassic(), lorenzClassic()}) {
    for (CellMapping mapping :
         {CellMapping::Nearest3d, CellMapping::Nearest2d, CellMapping::Dabby}) {
      VariationSettings settings;
      settings.system = system;
      settings.integration = defaultIntegrationSettings(system.kind);
      settings.perturbation.setZero();
      settings.mapping = mapping;
      const Variation v = variationOrder(1500, settings);
      EXPECT_EQ(v.order, identity(1500))
          << chaoticSystemName(system.kind) << " " << cellMappingName(mapping);
    }
  }
}

TEST(Variation, SmallPerturbationKeepsMostFramesInConsecutiveRuns) {
  VariationSettings settings;
  settings.perturbation = {0.01, 0.0, 0.0};
  const Variation v = variationOrder(1000, settings);
  const std::vector<FrameSpan> runs = consecutiveRuns(v.order);
  // A real variation: the order changes, in several places ...
  EXPECT_NE(v.order, identity(1000));
  EXPECT_GE(runs.size(), 5u);
  // ... but stays a shuffle of coherent pieces: most frames sit in runs of 10 or more.
  EXPECT_GT(framesInRunsOfAtLeast(v.order, 10), 800);
  // The opening, before the trajectories separate, is the original.
  EXPECT_EQ(runs.front().begin, 0);
  EXPECT_GE(runs.front().end, 100);
  EXPECT_EQ(v.order[0], 0);
}

TEST(Variation, LargerPerturbationShufflesMore) {
  VariationSettings small;
  small.perturbation = {0.001, 0.0, 0.0};
  VariationSettings large;
  large.perturbation = {1.0, 0.5, 0.0};
  const auto smallRuns = consecutiveRuns(variationOrder(2000, small).order).size();
  const auto largeRuns = consecutiveRuns(variationOrder(2000, large).order).size();
  EXPECT_LT(smallRuns, largeRuns);
}

TEST(Variation, SameParametersGiveTheSameBits) {
  VariationSettings settings;
  settings.system = lorenzClassic();
  settings.integration = defaultIntegrationSettings(ChaoticSystemKind::Lorenz);
  settings.perturbation = {0.01, -0.02, 0.003};
  const Variation a = variationOrder(3000, settings);
  const Variation b = variationOrder(3000, settings);
  EXPECT_EQ(a.order, b.order);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_EQ(std::memcmp(a.trajectory.data(), b.trajectory.data(),
                        a.trajectory.size() * sizeof(Eigen::Vector3d)),
            0);
  settings.perturbation.x() += 1e-6;
  EXPECT_NE(variationOrder(3000, settings).order, a.order);
}

TEST(Variation, OtherLengthsAndValidation) {
  VariationSettings settings;
  settings.length = 777;
  const Variation v = variationOrder(300, settings);
  ASSERT_EQ(v.order.size(), 777u);
  ASSERT_EQ(v.reference.size(), 300u);
  for (int index : v.order) EXPECT_TRUE(index >= 0 && index < 300);
  settings.length = 0;
  EXPECT_THROW(variationOrder(300, settings), std::invalid_argument);
  settings.length.reset();
  EXPECT_THROW(variationOrder(0, settings), std::invalid_argument);
  settings.integration.stride = 0;
  EXPECT_THROW(variationOrder(300, settings), std::invalid_argument);
}

TEST(Variation, TransitionsSitExactlyWhereTheOrderJumps) {
  const Clip clip = loadBvh(testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh"));
  VariationSettings settings;
  const Variation v = makeVariation(clip, settings);
  std::vector<int> jumps;
  for (std::size_t i = 1; i < v.order.size(); ++i) {
    if (v.order[i] != v.order[i - 1] + 1) jumps.push_back(static_cast<int>(i));
  }
  ASSERT_FALSE(jumps.empty());
  ASSERT_EQ(v.transitions.size(), jumps.size());
  PostureDistance distance(clip);
  for (std::size_t k = 0; k < jumps.size(); ++k) {
    const AbruptTransition& t = v.transitions[k];
    EXPECT_EQ(t.index, jumps[k]);
    EXPECT_EQ(t.from, v.order[t.index - 1]);
    EXPECT_EQ(t.to, v.order[t.index]);
    EXPECT_EQ(t.difference.score, distance.between(t.from, t.to).score);
    EXPECT_EQ(t.jarring, t.difference.score > settings.scoring.jarringThreshold);
  }
}

TEST(Variation, PlayOrderCopiesTheChosenFramesWithAbsolutePlacement) {
  const Clip clip = loadBvh(testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh"));
  const std::vector<int> order = {5, 6, 7, 200, 201, 3};
  const Clip out = playOrder(clip, order, Placement::Absolute);
  ASSERT_EQ(out.motion.frameCount(), 6);
  EXPECT_EQ(out.motion.frameTime(), clip.motion.frameTime());
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
      // Same rotation up to the quaternion sign (the copy is made sign-continuous).
      EXPECT_NEAR(std::abs(out.motion.rotation(j, i).dot(clip.motion.rotation(j, order[i]))), 1.0,
                  1e-12);
    }
    EXPECT_EQ(out.motion.translations(0)[i], clip.motion.translations(0)[order[i]]);
  }
  EXPECT_THROW(playOrder(clip, {0, clip.motion.frameCount()}), std::out_of_range);
}

}  // namespace
}  // namespace chaoreo
