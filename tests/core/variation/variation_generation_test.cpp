#include "core/variation/variation_generation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

const Clip& danceClip() {
  static const Clip clip =
      sliceClip(loadBvh(testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh")), 0, 240);
  return clip;
}

VariationParameters someParameters() {
  VariationParameters p;
  p.perturbation = Eigen::Vector3d(0.5, 0.0, 0.0);
  return p;
}

TEST(VariationGenerationTest, ParametersConvertBothWays) {
  VariationParameters p = someParameters();
  p.system = "lorenz";
  p.systemParameters = {10.0, 28.0, 8.0 / 3.0};
  p.mapping = "dabby";
  p.projection = "yz";
  p.length = 77;
  p.placement = "absolute";
  EXPECT_EQ(toVariationParameters(toVariationSettings(p)), p);
  EXPECT_EQ(toVariationSettings(p).placement, Placement::Absolute);
  EXPECT_EQ(toVariationSettings(VariationParameters{}).placement, Placement::Travel);
}

// Issue 14: one set of defaults. The project's plain values once started at a perturbation of
// 0.01 while the job and the CLI used 0.05, so a new project varied less than `chaoreo-cli vary`.
TEST(VariationGenerationTest, DefaultsAreTheJobsDefaults) {
  EXPECT_EQ(VariationParameters{}, toVariationParameters(VariationSettings{}));
}

TEST(VariationGenerationTest, BadNamesAreRefused) {
  VariationParameters p;
  p.system = "henon";
  EXPECT_THROW(toVariationSettings(p), std::invalid_argument);
  p = VariationParameters();
  p.mapping = "closest";
  EXPECT_THROW(toVariationSettings(p), std::invalid_argument);
  p = VariationParameters();
  p.placement = "teleport";
  EXPECT_THROW(toVariationSettings(p), std::invalid_argument);
  p = VariationParameters();
  p.stride = 0;
  EXPECT_THROW(toVariationSettings(p), std::invalid_argument);
}

TEST(VariationGenerationTest, GeneratedVariationMatchesTheChaosModule) {
  const GeneratedVariation g = generateVariation(danceClip(), 3, someParameters(), "v1");
  const Variation direct = makeVariation(danceClip(), toVariationSettings(someParameters()));
  EXPECT_EQ(g.variation.sourceClip, 3);
  EXPECT_EQ(g.variation.order, direct.order);
  ASSERT_EQ(g.variation.transitions.size(), direct.transitions.size());
  ASSERT_FALSE(direct.transitions.empty()) << "this perturbation should shuffle the clip";
  for (std::size_t i = 0; i < direct.transitions.size(); ++i) {
    EXPECT_EQ(g.variation.transitions[i].index, direct.transitions[i].index);
    EXPECT_EQ(g.variation.transitions[i].score, direct.transitions[i].difference.score);
  }
  EXPECT_EQ(g.reference.size(), 240u);
  EXPECT_EQ(g.trajectory.size(), g.variation.order.size());
}

TEST(VariationGenerationTest, FillsAreSplicedIntoThePlayedClip) {
  ProjectVariation v = generateVariation(danceClip(), 0, someParameters(), "v").variation;
  const Clip plain = playVariation(danceClip(), v);
  ASSERT_EQ(plain.motion.frameCount(), static_cast<int>(v.order.size()));
  // A three-frame fill replacing two frames: the played clip grows by one.
  ProjectFill fill;
  fill.begin = 10;
  fill.end = 12;
  const Posture marker = danceClip().motion.posture(danceClip().skeleton, 100);
  for (int f = 0; f < 3; ++f) {
    fill.rotations.push_back(marker.rotations);
    fill.translations.push_back(marker.translations);
  }
  EXPECT_EQ(insertFill(v, fill), 0);
  EXPECT_THROW(insertFill(v, fill), std::invalid_argument);  // overlaps itself
  const Clip filled = playVariation(danceClip(), v);
  EXPECT_EQ(filled.motion.frameCount(), plain.motion.frameCount() + 1);
  EXPECT_TRUE(filled.motion.rotation(5, 11).isApprox(marker.rotations[5]) ||
              filled.motion.rotation(5, 11).coeffs().isApprox(-marker.rotations[5].coeffs()));
  EXPECT_TRUE(filled.motion.rotation(5, 20).coeffs().cwiseAbs().isApprox(
      plain.motion.rotation(5, 19).coeffs().cwiseAbs()));
  EXPECT_EQ(playedFrameOf(v, 9), 9);
  EXPECT_EQ(playedFrameOf(v, 11), 10);
  EXPECT_EQ(playedFrameOf(v, 12), 13);
  EXPECT_TRUE(overlapsFill(v, 11, 14));
  EXPECT_FALSE(overlapsFill(v, 12, 14));
}

TEST(VariationGenerationTest, InsertFillsGoBetweenTheSeamFramesAndShiftWhatFollows) {
  ProjectVariation v = generateVariation(danceClip(), 0, someParameters(), "v").variation;
  const Clip plain = playVariation(danceClip(), v);
  ProjectFill fill;
  fill.begin = 30;
  fill.end = 30;  // inserts before frame 30
  const Posture marker = danceClip().motion.posture(danceClip().skeleton, 100);
  for (int f = 0; f < 4; ++f) {
    fill.rotations.push_back(marker.rotations);
    fill.translations.push_back(marker.translations);
  }
  fill.shift = Eigen::Vector3d(5.0, 0.0, -2.0);
  insertFill(v, fill);
  EXPECT_TRUE(overlapsFill(v, 30, 30));  // the seam is smoothed
  EXPECT_TRUE(overlapsFill(v, 30, 31));
  EXPECT_FALSE(overlapsFill(v, 31, 33));
  const Clip filled = playVariation(danceClip(), v);
  ASSERT_EQ(filled.motion.frameCount(), plain.motion.frameCount() + 4);
  const auto before = plain.motion.translations(0);
  const auto after = filled.motion.translations(0);
  EXPECT_EQ(after[29], before[29]);
  EXPECT_EQ(after[31], marker.translations[0]);
  EXPECT_TRUE(after[34].isApprox(before[30] + fill.shift));  // every later frame moves on
  EXPECT_TRUE(after[filled.motion.frameCount() - 1].isApprox(before[plain.motion.frameCount() - 1] +
                                                             fill.shift));
  EXPECT_EQ(playedFrameOf(v, 30), 34);
}

TEST(VariationGenerationTest, PlacementDecidesWhereRunsStand) {
  VariationParameters p = someParameters();
  const ProjectVariation travel = generateVariation(danceClip(), 0, p, "t").variation;
  p.placement = "absolute";
  const ProjectVariation absolute = generateVariation(danceClip(), 0, p, "a").variation;
  ASSERT_EQ(travel.order, absolute.order);  // placement does not change the order
  const Clip t = playVariation(danceClip(), travel);
  const Clip a = playVariation(danceClip(), absolute);
  EXPECT_EQ(a.motion.translations(0)[50], danceClip().motion.translations(0)[absolute.order[50]]);
  const auto cut = std::find_if(travel.transitions.begin(), travel.transitions.end(),
                                [](const ProjectTransition& c) { return c.to != c.from; });
  ASSERT_NE(cut, travel.transitions.end());
  const int firstCut = cut->index;
  EXPECT_EQ(t.motion.translations(0)[firstCut - 1], a.motion.translations(0)[firstCut - 1]);
  EXPECT_FALSE(t.motion.translations(0)[firstCut].isApprox(a.motion.translations(0)[firstCut]));
}

}  // namespace
}  // namespace chaoreo
