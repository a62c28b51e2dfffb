#include "core/inbetween/inbetween_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace chaoreo {
namespace {

// One joint; quaternion components given as (x, y, z, w) per frame, unnormalised on purpose
// (the metrics are plain arithmetic on the numbers).
GlobalMotion sequence(const std::vector<Eigen::Vector4d>& xyzw,
                      const std::vector<Eigen::Vector3d>& positions = {}) {
  GlobalMotion g;
  g.frames = static_cast<int>(xyzw.size());
  g.joints = 1;
  for (const auto& c : xyzw) g.rotations.emplace_back(c[3], c[0], c[1], c[2]);
  g.positions = positions.empty() ? std::vector<Eigen::Vector3d>(xyzw.size(), Eigen::Vector3d::Zero())
                                  : positions;
  return g;
}

TEST(InbetweenMetrics, QuaternionErrorIsTheL2NormPerFrameWithoutSignCanonicalisation) {
  const GlobalMotion truth = sequence({{0, 0, 0, 1}, {0, 0, 0, 1}});
  const GlobalMotion predicted = sequence({{0, 0, 0, 1}, {1, 0, 0, 0}});
  EXPECT_NEAR(sumOfFrameQuaternionErrors(predicted, truth), std::sqrt(2.0), 1e-12);
  // -q is the same rotation but the metric, like LaFAN1's, counts it as different.
  const GlobalMotion flipped = sequence({{0, 0, 0, -1}, {0, 0, 0, 1}});
  EXPECT_NEAR(sumOfFrameQuaternionErrors(flipped, truth), 2.0, 1e-12);
  EXPECT_EQ(sumOfFrameQuaternionErrors(truth, truth), 0.0);
}

TEST(InbetweenMetrics, PositionErrorUsesTheTrainingDeviationPerCoordinate) {
  const GlobalMotion a = sequence({{0, 0, 0, 1}, {0, 0, 0, 1}}, {{0, 0, 0}, {2, 0, 0}});
  const GlobalMotion b = sequence({{0, 0, 0, 1}, {0, 0, 0, 1}}, {{0, 0, 0}, {0, 0, 0}});
  // Training: x takes 0 and 4 (deviation 2), y is constant (deviation 0 -> scale 1), z 1 and 3.
  const GlobalMotion training =
      sequence({{0, 0, 0, 1}, {0, 0, 0, 1}}, {{0, 5, 1}, {4, 5, 3}});
  const PositionStatistics stats = positionStatistics({training});
  ASSERT_EQ(stats.mean.size(), 3u);
  EXPECT_NEAR(stats.mean[0], 2.0, 1e-12);
  EXPECT_NEAR(stats.stddev[0], 2.0, 1e-12);
  EXPECT_NEAR(stats.stddev[1], 1.0, 1e-12);
  EXPECT_NEAR(stats.stddev[2], 1.0, 1e-12);
  EXPECT_NEAR(sumOfFramePositionErrors(a, b, stats), 1.0, 1e-12);
}

TEST(InbetweenMetrics, NpssOfAHandComputedSpectrum) {
  // x = [1, 0]: Re DFT = [1, 1], power [1, 1] -> cdf [0.5, 1]. Prediction x = [1, 1]:
  // Re DFT = [2, 0], power [4, 0] -> cdf [1, 1]. EMD = 0.5, the only component with power.
  NpssAccumulator npss;
  npss.add(sequence({{1, 0, 0, 0}, {1, 0, 0, 0}}), sequence({{1, 0, 0, 0}, {0, 0, 0, 0}}));
  EXPECT_NEAR(npss.value(), 0.5, 1e-12);
}

TEST(InbetweenMetrics, NpssWeightsComponentsByTheTruthsPower) {
  // Component x as above (EMD 0.5, power 2); component w constant 3 in both (EMD 0, power
  // [36, 0] -> 36): weighted mean 0.5 * 2 / 38.
  NpssAccumulator npss;
  npss.add(sequence({{1, 0, 0, 3}, {1, 0, 0, 3}}), sequence({{1, 0, 0, 3}, {0, 0, 0, 3}}));
  EXPECT_NEAR(npss.value(), 1.0 / 38.0, 1e-12);
}

TEST(InbetweenMetrics, NpssIgnoresPhaseWhereL2QDoesNot) {
  // Reversing [1, 2, 3] keeps the real part of its spectrum: NPSS 0, L2Q not.
  const GlobalMotion forward = sequence({{1, 0, 0, 0}, {2, 0, 0, 0}, {3, 0, 0, 0}});
  const GlobalMotion backward = sequence({{3, 0, 0, 0}, {2, 0, 0, 0}, {1, 0, 0, 0}});
  NpssAccumulator npss;
  npss.add(backward, forward);
  EXPECT_NEAR(npss.value(), 0.0, 1e-12);
  EXPECT_NEAR(sumOfFrameQuaternionErrors(backward, forward), 4.0, 1e-12);
}

TEST(InbetweenMetrics, AccumulatorAveragesOverFramesOfAllSequences) {
  const GlobalMotion truth = sequence({{0, 0, 0, 1}, {0, 0, 0, 1}});
  InbetweenScoreAccumulator scores(positionStatistics({truth}));
  scores.add(sequence({{0, 0, 0, 1}, {1, 0, 0, 0}}), truth);  // errors 0 and sqrt 2
  scores.add(truth, truth);                                   // errors 0 and 0
  EXPECT_EQ(scores.sequences(), 2);
  EXPECT_NEAR(scores.scores().l2q, std::sqrt(2.0) / 4.0, 1e-12);
  EXPECT_NEAR(scores.scores().l2p, 0.0, 1e-12);
}

TEST(InbetweenMetrics, RejectsMismatchedShapes) {
  const GlobalMotion two = sequence({{0, 0, 0, 1}, {0, 0, 0, 1}});
  const GlobalMotion three = sequence({{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}});
  EXPECT_THROW(sumOfFrameQuaternionErrors(two, three), std::invalid_argument);
  NpssAccumulator npss;
  EXPECT_THROW(npss.add(two, three), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
