#include "core/inbetween/foot_lock.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/motion/forward_kinematics.h"
#include "tests/core/inbetween/test_skeletons.h"

namespace chaoreo {
namespace {

using testing::oneLeg;
using testing::bentLeg;
using testing::rotationAbout;

const FootLockOptions kOn{.enabled = true};

Eigen::Vector3d ankle(const Skeleton& s, const Motion& m, int f) {
  return forwardKinematics(s, m.posture(s, f)).jointPositions[3];
}

// The largest horizontal ankle step, heights per second, over frames first..last.
double fastestFoot(const Skeleton& s, const Motion& m, int first, int last) {
  double fastest = 0.0;
  for (int f = first; f <= last; ++f) {
    const Eigen::Vector3d d = ankle(s, m, f) - ankle(s, m, f - 1);
    fastest = std::max(fastest, std::hypot(d.x(), d.z()) / m.frameTime() / s.restHeight());
  }
  return fastest;
}

// Ten context frames standing still on the foot, a gap of nine frames in which the fill's hips
// glide out along x and back (as a SLERP line between two poses on the same foot would make
// the foot slide), and the target standing where the context stood.
Motion standingWithASlidingFill(const Skeleton& s) {
  Motion m(s, 20, 1.0 / 30.0);
  for (int f = 0; f < 20; ++f) {
    m.setPosture(f, bentLeg(s));
    const double out = f > 9 && f < 19 ? 0.006 * (5 - std::abs(f - 14)) : 0.0;
    m.translations(0)[f] = Eigen::Vector3d(out, 1.0, 0.0);
  }
  return m;
}

TEST(FootLock, AFootPlantedThroughTheGapDoesNotSlide) {
  const Skeleton s = oneLeg();
  const Gap gap{.before = 9, .after = 19};
  Motion sliding = standingWithASlidingFill(s);
  ASSERT_GT(fastestFoot(s, sliding, 10, 19), 0.15);  // the fill's foot slides 0.18 heights/s

  Motion locked = sliding;
  const FootLockResult result = lockPlantedFeet(s, locked, gap, kOn);
  EXPECT_EQ(result.plants, 1);
  EXPECT_EQ(result.lockedFrames, 9);
  EXPECT_LT(fastestFoot(s, locked, 10, 19), 1e-6);
  const Eigen::Vector3d planted = ankle(s, sliding, 9);
  for (int f = 10; f < 19; ++f) EXPECT_LT((ankle(s, locked, f) - planted).norm(), 1e-9) << f;
  // The known frames are never changed, and the hips still go where the fill took them.
  for (int f : {9, 19}) EXPECT_TRUE(locked.rotation(1, f).isApprox(sliding.rotation(1, f)));
  EXPECT_EQ(locked.translations(0)[14], sliding.translations(0)[14]);

  Motion off = sliding;
  lockPlantedFeet(s, off, gap);  // off by default
  EXPECT_GT(fastestFoot(s, off, 10, 19), 0.15);
}

TEST(FootLock, LetsGoWhereTheBodyMovesOnRatherThanCrossTheLegs) {
  const Skeleton s = oneLeg();
  const Gap gap{.before = 9, .after = 19};
  Motion m = standingWithASlidingFill(s);
  // The hips glide out 0.06 and back (0.36 heights/s, slow enough to read as a sliding plant):
  // held all the way, the foot would end up 0.06 from under the body.
  for (int f = 10; f < 19; ++f) m.translations(0)[f].x() *= 2.0;
  const Motion fill = m;
  lockPlantedFeet(s, m, gap, kOn);
  double furthest = 0.0;
  for (int f = 10; f < 19; ++f) {
    const Eigen::Vector3d d = ankle(s, m, f) - ankle(s, fill, f);
    furthest = std::max(furthest, std::hypot(d.x(), d.z()));
  }
  EXPECT_LE(furthest, kOn.releaseDistance + 1e-9);
  EXPECT_GT(furthest, 0.0);  // it was held where the body stayed near
}

TEST(FootLock, ReleasesAFootThatLiftsWithoutAPop) {
  const Skeleton s = oneLeg();
  const Gap gap{.before = 9, .after = 19};
  Motion m(s, 20, 1.0 / 30.0);
  // The hips travel along x at a constant 0.24 heights/s from the context on; in the gap they
  // rise from frame 14, lifting the foot off the floor for good (the target is in the air).
  for (int f = 0; f < 20; ++f) {
    m.setPosture(f, bentLeg(s));
    const double rise = f >= 14 ? 0.02 * (f - 13) : 0.0;
    m.translations(0)[f] = Eigen::Vector3d(f < 10 ? 0.0 : 0.008 * (f - 9), 1.0 + rise, 0.0);
  }
  const Motion fill = m;
  lockPlantedFeet(s, m, gap, kOn);
  // Held while it is on the floor (to frame 14, 0.02 up) ...
  const Eigen::Vector3d planted = ankle(s, fill, 9);
  for (int f = 10; f <= 14; ++f) {
    const Eigen::Vector3d d = ankle(s, m, f) - planted;
    EXPECT_LT(std::hypot(d.x(), d.z()), 1e-9) << f;
  }
  // ... and eased back onto the fill's foot by the target, never faster than the catch-up
  // needs: the fill's own 0.24 heights/s plus a smoothstep's 1.5x the mean catch-up (the 0.04
  // the hips went on while the foot was held, over the last five frames: 0.36 heights/s). A
  // foot let go at once would jump the 0.04 in one frame (1.44 heights/s).
  EXPECT_TRUE(ankle(s, m, 19).isApprox(ankle(s, fill, 19)));
  EXPECT_LT(fastestFoot(s, m, 10, 19), 0.24 + 1.5 * 0.04 * 30.0 / 5.0 + 0.01);
}

}  // namespace
}  // namespace chaoreo
