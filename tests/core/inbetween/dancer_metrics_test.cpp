#include "core/inbetween/dancer_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "tests/core/inbetween/test_skeletons.h"

namespace chaoreo {
namespace {

using testing::oneLeg;
using testing::rotationAbout;

constexpr double kFps = 30.0;

// A one-legged body (1 unit tall, ankle on the floor at rest) whose root is at x(f) each frame.
Motion rootTrack(const Skeleton& s, int frames, const std::function<Eigen::Vector3d(int)>& root) {
  Motion m(s, frames, 1.0 / kFps);
  for (int f = 0; f < frames; ++f) m.translations(0)[f] = root(f);
  return m;
}

struct Scored {
  DancerScores predicted;
  DancerScores truth;
};
Scored score(const Skeleton& s, const Motion& predicted, const Motion& truth, const Gap& gap,
             const NearestPostureIndex* nearest = nullptr) {
  DancerMetricAccumulator acc(s, kFps, nearest);
  acc.add(globalMotion(s, predicted, 0, gap.after + 1), globalMotion(s, truth, 0, gap.after + 2),
          predicted, truth, gap);
  return {acc.predicted(), acc.truth()};
}

TEST(DancerMetrics, APlantedFootThatSlidesSkatesAtItsSpeed) {
  const Skeleton s = oneLeg();
  ASSERT_DOUBLE_EQ(s.restHeight(), 1.0);
  const Gap gap{.before = 9, .after = 20};
  const Motion truth = rootTrack(s, 30, [](int) { return Eigen::Vector3d(0, 1, 0); });
  // The prediction slides the whole body 0.01 per frame during the gap.
  const Motion sliding = rootTrack(s, 30, [&](int f) {
    const int moved = std::clamp(f - gap.before, 0, gap.after - gap.before);
    return Eigen::Vector3d(0.01 * moved, 1, 0);
  });
  const Scored r = score(s, sliding, truth, gap);
  EXPECT_EQ(r.predicted.plantedFootFrames, gap.length());  // one foot, every gap frame
  EXPECT_NEAR(r.predicted.footSkate, 0.01 * kFps, 1e-9);   // 0.3 body heights per second
  EXPECT_NEAR(r.truth.footSkate, 0.0, 1e-12);
  // A truth whose foot is off the floor during the gap has no planted frames to judge.
  const Motion jumping = rootTrack(s, 30, [&](int f) {
    return Eigen::Vector3d(0, f > gap.before && f < gap.after ? 1.2 : 1.0, 0);
  });
  EXPECT_EQ(score(s, sliding, jumping, gap).predicted.plantedFootFrames, 0);
}

TEST(DancerMetrics, FreezingAMovingBodyJumpsInVelocityAtBothSeams) {
  const Skeleton s = oneLeg();
  const Gap gap{.before = 9, .after = 15};  // n = 5 frames
  const double u = 0.02;                    // the truth moves u per frame along x
  const Motion truth = rootTrack(s, 30, [&](int f) { return Eigen::Vector3d(u * f, 1, 0); });
  Motion frozen = truth;
  for (int f = gap.before + 1; f < gap.after; ++f)
    frozen.translations(0)[f] = truth.translations(0)[gap.before];
  const Scored r = score(s, frozen, truth, gap);
  // Start: u -> 0 (jump u); end: the last step covers (n + 1) u, the truth goes on at u (jump n u).
  EXPECT_NEAR(r.predicted.seamVelocityJump, (u + 5 * u) / 2 * kFps, 1e-9);
  EXPECT_NEAR(r.truth.seamVelocityJump, 0.0, 1e-9);
}

TEST(DancerMetrics, JerkIsTheThirdDifference) {
  const Skeleton s = oneLeg();
  const Gap gap{.before = 9, .after = 20};
  const double a = 1e-4;
  const Motion cubic =
      rootTrack(s, 30, [&](int f) { return Eigen::Vector3d(a * f * f * f, 1, 0); });
  const Motion parabola = rootTrack(s, 30, [&](int f) { return Eigen::Vector3d(a * f * f, 1, 0); });
  const Scored r = score(s, cubic, parabola, gap);
  EXPECT_NEAR(r.predicted.jerk, 6 * a * kFps * kFps * kFps, 1e-6);
  EXPECT_NEAR(r.truth.jerk, 0.0, 1e-6);
}

TEST(DancerMetrics, NearestTrainingPostureDistanceIsTheAngleToTheClosestOne) {
  const Skeleton s = oneLeg();
  Clip training;
  training.skeleton = s;
  training.motion = Motion(s, 2, 1.0 / kFps);
  training.motion.rotation(1, 1) = rotationAbout(Eigen::Vector3d::UnitX(), 30);
  training.motion.rotation(0, 1) = rotationAbout(Eigen::Vector3d::UnitY(), 90);  // root: ignored
  const NearestPostureIndex index({training});
  EXPECT_EQ(index.movingJoints(), 1);  // the thigh; the root is left out, shin and foot never move
  Posture p = training.motion.posture(s, 0);
  p.rotations[1] = rotationAbout(Eigen::Vector3d::UnitX(), 10);
  EXPECT_NEAR(index.distanceDeg(p), 10.0, 1e-9);
  p.rotations[1] = rotationAbout(Eigen::Vector3d::UnitX(), 22);
  EXPECT_NEAR(index.distanceDeg(p), 8.0, 1e-9);
  p.rotations[1] = Eigen::Quaterniond(-rotationAbout(Eigen::Vector3d::UnitX(), 30).coeffs());
  EXPECT_NEAR(index.distanceDeg(p), 0.0, 1e-5);  // the sign of a quaternion does not matter

  // Through the accumulator: every gap frame at 10 degrees from the corpus, the truth on it.
  const Gap gap{.before = 2, .after = 6};
  Motion truth(s, 8, 1.0 / kFps);
  Motion predicted = truth;
  for (int f = gap.before + 1; f < gap.after; ++f)
    predicted.rotation(1, f) = rotationAbout(Eigen::Vector3d::UnitX(), 10);
  const Scored r = score(s, predicted, truth, gap, &index);
  EXPECT_NEAR(r.predicted.nearestTrainingDeg, 10.0, 1e-9);
  EXPECT_NEAR(r.truth.nearestTrainingDeg, 0.0, 1e-9);
}

TEST(DancerMetrics, WindowsThatDoNotCoverTheSeamsAreRefused) {
  const Skeleton s = oneLeg();
  const Motion m(s, 10, 1.0 / kFps);
  DancerMetricAccumulator acc(s, kFps, nullptr);
  const Gap gap{.before = 2, .after = 9};  // the truth would need frame 10
  EXPECT_THROW(acc.add(globalMotion(s, m, 0, 10), globalMotion(s, m, 0, 10), m, m, gap),
               std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
