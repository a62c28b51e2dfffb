#include "core/variation/posture_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

Clip danceClip() {
  return loadBvh(testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh"));
}

// Frame `frame` of `clip` turned by `yaw` about the vertical axis and moved on the floor.
Clip withTurnedCopy(const Clip& clip, int frame, double yaw, const Eigen::Vector3d& floorShift) {
  Clip two = sliceClip(clip, frame, frame + 2);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
  for (int j = 0; j < two.skeleton.jointCount(); ++j)
    two.motion.rotation(j, 1) = two.motion.rotation(j, 0);
  two.motion.rotation(0, 1) = turn * two.motion.rotation(0, 0);
  EXPECT_TRUE(two.motion.hasTranslation(0));
  const Eigen::Vector3d t = two.motion.translations(0)[0];
  two.motion.translations(0)[1] = turn * t + floorShift;
  return two;
}

TEST(PostureDistance, SameFrameIsZero) {
  const Clip clip = danceClip();
  PostureDistance distance(clip);
  const PostureDifference d = distance.between(40, 40);
  EXPECT_EQ(d.score, 0.0);
}

TEST(PostureDistance, IgnoresFacingAndFloorPosition) {
  const Clip clip = danceClip();
  const Clip two = withTurnedCopy(clip, 120, 2.0, {55.0, 0.0, -30.0});
  PostureDistance distance(two);
  const PostureDifference d = distance.between(0, 1);
  EXPECT_NEAR(d.positionTerm, 0.0, 1e-9);
  EXPECT_NEAR(d.rotationTerm, 0.0, 1e-9);
}

TEST(PostureDistance, CountsHeightAndTilt) {
  const Clip clip = danceClip();
  Clip two = withTurnedCopy(clip, 120, 0.0, {0.0, 0.0, 0.0});
  // Lift the body by a tenth of its height: the position term is exactly 0.1.
  two.motion.translations(0)[1].y() += 0.1 * two.skeleton.restHeight();
  PostureDistance lifted(two);
  EXPECT_NEAR(lifted.between(0, 1).positionTerm, 0.1, 1e-9);
  // Tilting the root forward moves every joint but rotates no child joint.
  two.motion.translations(0)[1] = two.motion.translations(0)[0];
  two.motion.rotation(0, 1) =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()) * two.motion.rotation(0, 0);
  PostureDistance tilted(two);
  EXPECT_GT(tilted.between(0, 1).positionTerm, 0.02);
  EXPECT_NEAR(tilted.between(0, 1).rotationTerm, 0.0, 1e-9);
}

TEST(PostureDistance, RotationTermIsTheRmsGeodesicAngle) {
  const Clip clip = danceClip();
  Clip two = withTurnedCopy(clip, 120, 0.0, {0.0, 0.0, 0.0});
  const int joints = two.skeleton.jointCount();
  // Bend one non-root joint that has children by 0.3 rad: RMS over the joints - 1 non-root joints.
  int bent = 1;
  while (two.skeleton.children(bent).empty()) ++bent;
  two.motion.rotation(bent, 1) =
      two.motion.rotation(bent, 0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  PostureDistance distance(two, {.rotationWeight = 0.5});
  const PostureDifference d = distance.between(0, 1);
  EXPECT_NEAR(d.rotationTerm, 0.3 / std::sqrt(joints - 1.0), 1e-9);
  EXPECT_NEAR(d.score, d.positionTerm + 0.5 * d.rotationTerm, 1e-12);
  EXPECT_GT(d.positionTerm, 0.0);
}

TEST(PostureDistance, IsSymmetricAndGrowsWithTimeApart) {
  const Clip clip = danceClip();
  PostureDistance distance(clip);
  EXPECT_NEAR(distance.between(100, 220).score, distance.between(220, 100).score, 1e-12);
  // Neighbouring frames are much closer than frames two seconds apart.
  double neighbours = 0.0;
  double apart = 0.0;
  for (int f = 20; f < 150; f += 10) {
    neighbours += distance.between(f, f + 1).score;
    apart += distance.between(f, f + 120).score;
  }
  EXPECT_LT(neighbours * 5.0, apart);
}

}  // namespace
}  // namespace chaoreo
