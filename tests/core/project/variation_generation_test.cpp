#include "core/project/variation_generation.h"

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
  EXPECT_EQ(toVariationParameters(toVariationSettings(p)), p);
}

TEST(VariationGenerationTest, BadNamesAreRefused) {
  VariationParameters p;
  p.system = "henon";
  EXPECT_THROW(toVariationSettings(p), std::invalid_argument);
  p = VariationParameters();
  p.mapping = "closest";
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

}  // namespace
}  // namespace chaoreo
