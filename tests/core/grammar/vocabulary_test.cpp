#include "core/grammar/vocabulary.h"

#include <gtest/gtest.h>

#include <random>

#include "core/grammar/rotation_distance.h"
#include "core/grammar/vocabulary_learner.h"

namespace chaoreo {
namespace {

Eigen::Quaterniond randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

TEST(VocabularyTest, QAndMinusQSnapToTheSameState) {
  std::mt19937_64 rng(7);
  std::vector<Eigen::Quaterniond> states;
  for (int i = 0; i < 200; ++i) states.push_back(randomRotation(rng));
  const Vocabulary v(states);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Quaterniond q = randomRotation(rng);
    Eigen::Quaterniond minus;
    minus.coeffs() = -q.coeffs();
    EXPECT_EQ(v.nearest(q), v.nearest(minus));
  }
}

TEST(VocabularyTest, KdTreeAgreesWithALinearScan) {
  std::mt19937_64 rng(11);
  std::vector<Eigen::Quaterniond> states;
  for (int i = 0; i < 300; ++i) states.push_back(randomRotation(rng));
  const Vocabulary v(states);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Quaterniond q = randomRotation(rng);
    double best = 10;
    for (const Eigen::Quaterniond& s : v.states()) best = std::min(best, geodesicAngle(s, q));
    EXPECT_NEAR(v.snap(q).angle, best, 1e-12);
  }
}

TEST(VocabularyTest, StatesAreCanonicalAndEditable) {
  Vocabulary v({Eigen::Quaterniond(-1, 0, 0, 0), Eigen::Quaterniond(0, 0, 0, 2)});
  EXPECT_DOUBLE_EQ(v.state(0).w(), 1.0);
  EXPECT_DOUBLE_EQ(v.state(1).z(), 1.0);
  const int added = v.addState(Eigen::Quaterniond(0, 1, 0, 0), "side");
  EXPECT_EQ(v.label(added), "side");
  EXPECT_EQ(v.label(0), "");
  EXPECT_EQ(v.nearest(Eigen::Quaterniond(0.1, 0.99, 0, 0).normalized()), added);
  v.removeState(0);
  EXPECT_EQ(v.size(), 2);
  EXPECT_EQ(v.nearest(Eigen::Quaterniond::Identity()) >= 0, true);
  EXPECT_THROW(Vocabulary({Eigen::Quaterniond(0, 0, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(Vocabulary().snap(Eigen::Quaterniond::Identity()), std::logic_error);
}

std::vector<Eigen::Quaterniond> armLikeSamples(int count, std::uint64_t seed) {
  // A swing of +-60 degrees about x with a little noise, sign flipped at random.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-1.05, 1.05);
  std::normal_distribution<double> noise(0, 0.02);
  std::vector<Eigen::Quaterniond> out;
  for (int i = 0; i < count; ++i) {
    Eigen::Quaterniond q(
        Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(1, noise(rng), noise(rng)).normalized()));
    if (rng() % 2) q.coeffs() = -q.coeffs();
    out.push_back(q);
  }
  return out;
}

TEST(VocabularyLearnerTest, MeetsTheErrorBoundWithinTheSizeLimit) {
  const auto samples = armLikeSamples(4000, 3);
  VocabularyLearningOptions options;
  options.errorBoundDeg = 5;
  const Vocabulary v = VocabularyLearner{samples, options}.run();
  const QuantizationError error = measureQuantizationError(v, samples);
  EXPECT_LE(error.p95Deg, 5.0);
  EXPECT_LE(v.size(), 400);
  EXPECT_GT(v.size(), 5);  // 120 degrees of swing cannot fit in a handful of 5-degree cells
}

TEST(VocabularyLearnerTest, RespectsMaxStatesEvenWhenTheBoundCannotBeMet) {
  const auto samples = armLikeSamples(2000, 4);
  VocabularyLearningOptions options;
  options.errorBoundDeg = 0.5;
  options.maxStates = 10;
  const Vocabulary v = VocabularyLearner{samples, options}.run();
  EXPECT_EQ(v.size(), 10);
}

TEST(VocabularyLearnerTest, DeterministicForAFixedSeed) {
  const auto samples = armLikeSamples(3000, 5);
  VocabularyLearningOptions options;
  options.seed = 42;
  const Vocabulary a = VocabularyLearner{samples, options}.run();
  const Vocabulary b = VocabularyLearner{samples, options}.run();
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a.state(i).coeffs(), b.state(i).coeffs());
}

TEST(VocabularyLearnerTest, RejectsBadOptions) {
  const auto samples = armLikeSamples(10, 6);
  VocabularyLearningOptions bad;
  bad.errorBoundDeg = 0;
  EXPECT_THROW((VocabularyLearner{samples, bad}.run()), std::invalid_argument);
  EXPECT_THROW((VocabularyLearner{{}, {}}.run()), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
