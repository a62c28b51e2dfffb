#include "core/inbetween/continuous_seams.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/inbetween/baseline_fill.h"
#include "tests/core/inbetween/test_skeletons.h"

namespace chaoreo {
namespace {

using testing::rotationAbout;

TEST(SeamProfile, StartsWithUnitSlopeAndVanishesWithItsSlopeAtTheFarEnd) {
  const double span = 30.0;
  const double decay = 2.0 * std::numbers::ln2 / 6.0;
  const double h = 1e-6;
  EXPECT_DOUBLE_EQ(seamProfile(0.0, span, decay), 0.0);
  EXPECT_NEAR((seamProfile(h, span, decay) - seamProfile(0.0, span, decay)) / h, 1.0, 1e-5);
  EXPECT_NEAR(seamProfile(span, span, decay), 0.0, 1e-12);
  EXPECT_NEAR((seamProfile(span, span, decay) - seamProfile(span - h, span, decay)) / h, 0.0, 1e-5);
  // It decays: most of the correction is spent within a few half-lives of the seam.
  EXPECT_GT(seamProfile(3.0, span, decay), seamProfile(25.0, span, decay));
}

// A root that moves and turns at one constant rate before the gap and at another after it:
// the SLERP/LERP fill jumps in velocity at both seams, the seams take the jumps out.
Motion twoSpeeds(int before, int gapFrames, int after) {
  const Skeleton s = testing::oneLeg();
  const int frames = before + gapFrames + after;
  Motion m(s, frames, 1.0 / 120.0);
  for (int f = 0; f < frames; ++f) {
    const bool late = f >= before + gapFrames;
    const int k = f - before - gapFrames;  // frames after the gap
    const double x = late ? 0.5 - 0.05 * k : 0.02 * f;
    const double degrees = late ? 40.0 + 0.2 * k : 1.5 * f;
    m.translations(0)[f] = Eigen::Vector3d(x, 1.0, late ? 0.3 + 0.01 * f : 0.01 * f);
    m.rotation(0, f) = rotationAbout(Eigen::Vector3d::UnitY(), degrees);
    m.rotation(1, f) = rotationAbout(Eigen::Vector3d::UnitX(), late ? -10.0 + 0.5 * f : 0.8 * f);
  }
  return m;
}

Eigen::Vector3d rotationStep(const Motion& m, int joint, int from) {
  const Eigen::AngleAxisd d(m.rotation(joint, from + 1) * m.rotation(joint, from).conjugate());
  const double angle = d.angle() > std::numbers::pi ? d.angle() - 2 * std::numbers::pi : d.angle();
  return angle * d.axis();
}

Eigen::Vector3d translationStep(const Motion& m, int from) {
  return m.translations(0)[from + 1] - m.translations(0)[from];
}

TEST(ContinuousSeams, MatchValueAndVelocityAtBothEnds) {
  Motion m = twoSpeeds(10, 40, 10);
  const Gap gap{.before = 9, .after = 50};
  const Motion original = m;
  fillInterpolation(m, gap);
  const double jumpBefore =
      (translationStep(m, gap.before) - translationStep(m, gap.before - 1)).norm();
  ASSERT_GT(jumpBefore, 1e-3);  // the plain fill does jump
  double rotationJumps[2][2];
  for (int joint : {0, 1}) {
    rotationJumps[joint][0] =
        (rotationStep(m, joint, gap.before) - rotationStep(m, joint, gap.before - 1)).norm();
    rotationJumps[joint][1] =
        (rotationStep(m, joint, gap.after - 1) - rotationStep(m, joint, gap.after)).norm();
    ASSERT_GT(rotationJumps[joint][0], 1e-3) << joint;
    ASSERT_GT(rotationJumps[joint][1], 1e-3) << joint;
  }
  applyContinuousSeams(m, gap, {.halfLifeSeconds = 0.1});
  // Values: the known frames are untouched, the fill starts and ends next to them.
  for (int f : {gap.before - 1, gap.before, gap.after, gap.after + 1}) {
    EXPECT_EQ(m.translations(0)[f], original.translations(0)[f]) << f;
    EXPECT_TRUE(m.rotation(1, f).isApprox(original.rotation(1, f))) << f;
  }
  // Velocities: the first and the last frame steps of the fill are the context's.
  EXPECT_NEAR((translationStep(m, gap.before) - translationStep(m, gap.before - 1)).norm(), 0.0,
              1e-9);
  EXPECT_NEAR((translationStep(m, gap.after - 1) - translationStep(m, gap.after)).norm(), 0.0,
              1e-9);
  for (int joint : {0, 1}) {
    // Rotation offsets compose by multiplication, so the match is exact only to first order.
    EXPECT_LT((rotationStep(m, joint, gap.before) - rotationStep(m, joint, gap.before - 1)).norm(),
              0.02 * rotationJumps[joint][0])
        << joint;
    EXPECT_LT((rotationStep(m, joint, gap.after - 1) - rotationStep(m, joint, gap.after)).norm(),
              0.02 * rotationJumps[joint][1])
        << joint;
  }
  // Smooth inside: no frame step is far from the two speeds it blends.
  for (int f = gap.before; f < gap.after; ++f) EXPECT_LT(translationStep(m, f).norm(), 0.2) << f;
}

TEST(ContinuousSeams, LeaveASeamWithoutContextAlone) {
  // The gap ends at the last frame: only the start seam is matched, the end keeps the fill's.
  Motion m = twoSpeeds(10, 40, 1);
  const Gap gap{.before = 9, .after = 50};
  fillInterpolation(m, gap);
  const Eigen::Vector3d lastStep = translationStep(m, gap.after - 1);
  applyContinuousSeams(m, gap, {.halfLifeSeconds = 0.1});
  EXPECT_NEAR((translationStep(m, gap.before) - translationStep(m, gap.before - 1)).norm(), 0.0,
              1e-9);
  EXPECT_NEAR((translationStep(m, gap.after - 1) - lastStep).norm(), 0.0, 1e-3);
}

TEST(ContinuousSeams, OffDoesNothingAndABadGapThrows) {
  Motion m = twoSpeeds(10, 40, 10);
  fillInterpolation(m, {.before = 9, .after = 50});
  const Motion filled = m;
  applyContinuousSeams(m, {.before = 9, .after = 50}, {.halfLifeSeconds = 0.0});
  for (int f = 0; f < m.frameCount(); ++f)
    EXPECT_EQ(m.translations(0)[f], filled.translations(0)[f]);
  EXPECT_THROW(applyContinuousSeams(m, {.before = 9, .after = 60}), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
