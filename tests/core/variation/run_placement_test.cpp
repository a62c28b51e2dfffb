#include "core/variation/run_placement.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/io/bvh_import.h"
#include "core/variation/variation.h"
#include "tests/support/corpus.h"

namespace chaoreo {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Quaterniond yawOf(double radians) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitY()));
}

// A root that walks along a circle: position (R sin a, 1 + 0.1 sin(3a), R (1 - cos a)) facing
// its direction of travel (yaw = a), with a fixed forward tilt; 0.05 rad per frame.
struct Walk {
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> positions;
};
Walk circleWalk(int frames) {
  Walk w;
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  for (int f = 0; f < frames; ++f) {
    const double a = 0.05 * f;
    w.rotations.push_back(yawOf(a) * tilt);
    w.positions.emplace_back(10 * std::sin(a), 1 + 0.1 * std::sin(3 * a), 10 * (1 - std::cos(a)));
  }
  return w;
}

TEST(FloorTransform, ComposesAndInvertsAsRigidMotions) {
  const FloorTransform a{0.7, Eigen::Vector3d(1, 0, -2)};
  const FloorTransform b{-2.1, Eigen::Vector3d(-3, 0, 0.5)};
  const Eigen::Vector3d p(0.3, 1.7, -0.4);
  EXPECT_TRUE(a.then(b).apply(p).isApprox(b.apply(a.apply(p)), 1e-12));
  EXPECT_TRUE(a.inverse().apply(a.apply(p)).isApprox(p, 1e-12));
  EXPECT_DOUBLE_EQ(a.apply(p).y(), p.y());  // height is kept
}

TEST(FloorTransform, FloorFrameIsTheHeadingAndTheFloorPosition) {
  const FloorTransform f = floorFrameOf(
      yawOf(0.9) * Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())),
      Eigen::Vector3d(2, 5, 3));
  EXPECT_NEAR(f.yaw, 0.9, 1e-12);
  EXPECT_TRUE(f.translation.isApprox(Eigen::Vector3d(2, 0, 3)));
  // Lying on the back (+z points up): the heading comes from the +x axis.
  const FloorTransform lying = floorFrameOf(
      yawOf(0.4) * Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX())),
      Eigen::Vector3d::Zero());
  EXPECT_NEAR(lying.yaw, 0.4, 1e-9);
}

TEST(RunPlacement, EachRunContinuesWhereThePreviousOneEnded) {
  const Walk w = circleWalk(200);
  // Runs 10..19, 150..159 (a cut), the same frame held, 40..49, then the clip's last frame
  // followed by another run (extrapolated step).
  std::vector<int> order;
  for (int f = 10; f < 20; ++f) order.push_back(f);
  for (int f = 150; f < 160; ++f) order.push_back(f);
  order.push_back(159);  // hold
  for (int f = 40; f < 50; ++f) order.push_back(f);
  order.push_back(199);
  for (int f = 60; f < 65; ++f) order.push_back(f);
  const auto placed = runPlacements(w.rotations, w.positions, order, Placement::Travel);
  ASSERT_EQ(placed.size(), order.size());
  const double step = (w.positions[1] - w.positions[0]).norm();
  std::vector<Eigen::Vector3d> root;
  std::vector<Eigen::Quaterniond> rotation;
  for (std::size_t i = 0; i < order.size(); ++i) {
    Eigen::Quaterniond q = w.rotations[order[i]];
    Eigen::Vector3d p = w.positions[order[i]];
    placeRoot(placed[i], q, p);
    root.push_back(p);
    rotation.push_back(q);
    // Height and tilt stay as captured.
    EXPECT_NEAR(p.y(), w.positions[order[i]].y(), 1e-12);
    const Eigen::Vector3d up = q * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d capturedUp = w.rotations[order[i]] * Eigen::Vector3d::UnitY();
    EXPECT_NEAR(up.y(), capturedUp.y(), 1e-12);
  }
  EXPECT_TRUE(placed[0].translation.isZero());  // the first run is where it was captured
  for (std::size_t i = 1; i < order.size(); ++i) {
    const Eigen::Vector3d d = root[i] - root[i - 1];
    const double floorStep = std::hypot(d.x(), d.z());
    const double turn =
        floorFrameOf(rotation[i], root[i]).yaw - floorFrameOf(rotation[i - 1], root[i - 1]).yaw;
    const double wrapped = std::remainder(turn, 2 * kPi);
    if (order[i] == order[i - 1]) {
      EXPECT_NEAR(floorStep, 0.0, 1e-9) << i;  // a hold stands still
      EXPECT_NEAR(wrapped, 0.0, 1e-9) << i;
    } else {
      // Every step, across cuts too, is the walk's own: same length, same turn.
      EXPECT_NEAR(
          floorStep,
          std::hypot((w.positions[1] - w.positions[0]).x(), (w.positions[1] - w.positions[0]).z()),
          1e-9)
          << i;
      EXPECT_NEAR(wrapped, 0.05, 1e-9) << i;
    }
    EXPECT_LE(d.norm(), step * 1.5) << i;
  }
  // Absolute placement leaves every root where it was captured.
  for (const FloorTransform& t :
       runPlacements(w.rotations, w.positions, order, Placement::Absolute)) {
    EXPECT_EQ(t.yaw, 0.0);
    EXPECT_TRUE(t.translation.isZero());
  }
}

TEST(RunPlacement, TravelVariationOfADanceNeverJumpsOnTheFloorAtACut) {
  for (const char* file :
       {"cmu-modern-dance-iclone/005_02.bvh", "cmu-salsa-beemsoft/60_01_scaled.bvh"}) {
    const Clip clip = loadBvh(testing::corpusFile(file));
    const Variation v = makeVariation(clip, VariationSettings{});
    ASSERT_GT(v.transitions.size(), 3u) << file;
    const auto source = clip.motion.translations(0);
    double largestJump = 0.0;
    for (Placement placement : {Placement::Travel, Placement::Absolute}) {
      const Clip played = playOrder(clip, v.order, placement);
      const auto root = played.motion.translations(0);
      for (const AbruptTransition& t : v.transitions) {
        const Eigen::Vector3d d = root[t.index] - root[t.index - 1];
        const double floorJump = std::hypot(d.x(), d.z());
        if (placement == Placement::Absolute) {
          largestJump = std::max(largestJump, floorJump);
          continue;
        }
        // The floor step at the cut is the source's own step after the frame before the cut.
        const int p = t.from;
        Eigen::Vector3d own = Eigen::Vector3d::Zero();  // a hold stands still
        if (t.to != p) {
          own = p + 1 < clip.motion.frameCount() ? Eigen::Vector3d(source[p + 1] - source[p])
                                                 : Eigen::Vector3d(source[p] - source[p - 1]);
        }
        EXPECT_NEAR(floorJump, std::hypot(own.x(), own.z()), 1e-6) << file << " cut " << t.index;
        // Height stays as captured.
        EXPECT_NEAR(root[t.index].y(), source[t.to].y(), 1e-9);
      }
    }
    // Absolute placement does teleport (so the check above can fail).
    EXPECT_GT(largestJump, 0.05 * clip.skeleton.restHeight()) << file;
  }
}

}  // namespace
}  // namespace chaoreo
