#include "core/inbetween/leg_ik.h"

#include <gtest/gtest.h>

#include "core/motion/forward_kinematics.h"
#include "tests/core/inbetween/test_skeletons.h"

namespace chaoreo {
namespace {

using testing::oneLeg;
using testing::bentLeg;
using testing::rotationAbout;

TEST(LegIk, FindsTheLegByItsFootJoint) {
  const auto chains = findLegChains(oneLeg());
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].hip, 1);
  EXPECT_EQ(chains[0].knee, 2);
  EXPECT_EQ(chains[0].ankle, 3);
}

TEST(LegIk, PutsTheAnkleOnAReachableTargetAndKeepsTheFootsOrientation) {
  const Skeleton s = oneLeg();
  const LegChain chain = findLegChains(s).front();
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.1, 0.2, 0.1), Eigen::Vector3d(0.3, 0.3, -0.2), Eigen::Vector3d(0.0, 0.5, 0.4)}) {
    Posture p = bentLeg(s);
    const Eigen::Quaterniond footBefore = forwardKinematics(s, p).jointRotations[3];
    ASSERT_TRUE(solveLegIk(s, chain, target, p));
    const WorldPose after = forwardKinematics(s, p);
    EXPECT_LT((after.jointPositions[3] - target).norm(), 1e-9) << target.transpose();
    EXPECT_NEAR(after.jointRotations[3].angularDistance(footBefore), 0.0, 1e-9);
    EXPECT_TRUE(after.jointPositions[1].isApprox(forwardKinematics(s, bentLeg(s)).jointPositions[1]));
  }
}

TEST(LegIk, StretchesTowardsATargetOutOfReach) {
  const Skeleton s = oneLeg();
  Posture p = bentLeg(s);
  ASSERT_TRUE(solveLegIk(s, findLegChains(s).front(), Eigen::Vector3d(0.1, -5.0, 0.0), p));
  const WorldPose after = forwardKinematics(s, p);
  EXPECT_NEAR((after.jointPositions[3] - after.jointPositions[1]).norm(), 1.0, 1e-4);
  EXPECT_LT(after.jointPositions[3].y(), 0.01);
}

TEST(LegIk, PinsAFootPlantedAtBothEnds) {
  const Skeleton s = oneLeg();
  Motion m(s, 6, 1.0 / 30.0);
  for (int f = 0; f < 6; ++f) {
    m.setPosture(f, bentLeg(s));
    // The hips dip in the middle of the gap, as an interpolated root would make the foot slide.
    m.translations(0)[f] = Eigen::Vector3d(0.02 * f * (f == 0 || f == 5 ? 0 : 1), 1.0 - 0.02 * (f % 5 != 0), 0);
  }
  const Eigen::Vector3d planted = forwardKinematics(s, m.posture(s, 0)).jointPositions[3];
  EXPECT_EQ(pinPlantedFeet(s, m, {.before = 0, .after = 5}, 0.01), 1);
  for (int f = 1; f < 5; ++f) {
    EXPECT_LT((forwardKinematics(s, m.posture(s, f)).jointPositions[3] - planted).norm(), 1e-9) << f;
  }
}

TEST(LegIk, LeavesAFootThatMovesAlone) {
  const Skeleton s = oneLeg();
  Motion m(s, 4, 1.0 / 30.0);
  for (int f = 0; f < 4; ++f) m.setPosture(f, bentLeg(s));
  m.translations(0)[3] = Eigen::Vector3d(0.5, 1, 0);  // the body travels: the foot is not planted
  const Motion before = m;
  EXPECT_EQ(pinPlantedFeet(s, m, {.before = 0, .after = 3}, 0.01), 0);
  for (int f = 0; f < 4; ++f) EXPECT_TRUE(m.rotation(1, f).isApprox(before.rotation(1, f)));
}

}  // namespace
}  // namespace chaoreo
