#include "core/grammar/joint_training.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/grammar/kinematic_bridges.h"
#include "core/grammar/rotation_distance.h"
#include "core/grammar/vocabulary_learner.h"

namespace chaoreo {

std::uint64_t mixSeed(std::uint64_t seed, int stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

namespace {

// Sign-invariant mean: principal eigenvector of sum q q^T.
Eigen::Quaterniond meanRotation(std::span<const Eigen::Quaterniond> samples) {
  Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
  for (const Eigen::Quaterniond& q : samples)
    scatter.noalias() += q.coeffs() * q.coeffs().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(scatter);
  Eigen::Quaterniond mean;
  mean.coeffs() = solver.eigenvectors().col(3);
  return canonicalQuaternion(mean);
}

}  // namespace

JointOutcome JointTraining::run() const {
  JointOutcome out;
  out.stats.samples = corpusFrames;
  // Whether the joint moves is a fact of the corpus, whoever made the vocabulary: a fixed
  // vocabulary (every joint's, after a rename in the vocabulary editor) used to leave every
  // static joint "moving" (the Grammar summary went from 17 to 43 moving joints).
  std::optional<Eigen::Quaterniond> staticAt;  // the one orientation of a static joint
  if (samples.empty()) {
    staticAt = Eigen::Quaterniond::Identity();
  } else {
    const Eigen::Quaterniond mean = meanRotation(samples);
    double widest = 0;
    for (const Eigen::Quaterniond& q : samples) widest = std::max(widest, geodesicAngle(mean, q));
    if (widest * 180.0 / std::numbers::pi <= options->staticThresholdDeg) staticAt = mean;
  }
  if (const auto fixed = options->fixedVocabularies.find(name);
      fixed != options->fixedVocabularies.end()) {
    out.vocabulary = fixed->second;
    // A static joint given several states (an imported library) is searched like any other.
    out.stats.isStatic = staticAt.has_value() && out.vocabulary.size() == 1;
  } else if (staticAt) {
    out.vocabulary = Vocabulary({*staticAt});
    out.stats.isStatic = true;
  } else {
    VocabularyLearningOptions learning = options->vocabulary;
    learning.seed = mixSeed(options->vocabulary.seed, joint);
    out.vocabulary = VocabularyLearner{samples, learning, progress}.run();
  }
  progress->check();
  // Snap every sampled frame once: the angles give the quantization error (of the corpus when
  // the sample is complete, an estimate from the sample otherwise), the states of a complete
  // sample feed the graph and the influence tables.
  std::vector<double> angles;
  angles.reserve(samples.size());
  if (complete) {
    std::size_t next = 0;
    for (const int frames : clipFrames) {
      std::vector<int>& sequence = out.states.emplace_back();
      sequence.reserve(static_cast<std::size_t>(frames));
      for (int f = 0; f < frames; ++f) {
        const Snap snap = out.vocabulary.snap(samples[next++]);
        sequence.push_back(snap.state);
        angles.push_back(snap.angle);
      }
    }
  } else {
    for (const Eigen::Quaterniond& q : samples) angles.push_back(out.vocabulary.snap(q).angle);
  }
  if (!angles.empty()) {
    double sum = 0;
    for (double a : angles) sum += a;
    const auto rank =
        static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(angles.size()))) - 1;
    std::nth_element(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(rank),
                     angles.end());
    constexpr double kDeg = 180.0 / std::numbers::pi;
    out.stats.error.samples = static_cast<long long>(angles.size());
    out.stats.error.meanDeg = sum / static_cast<double>(angles.size()) * kDeg;
    out.stats.error.p95Deg = angles[rank] * kDeg;
    out.stats.error.maxDeg = *std::max_element(angles.begin(), angles.end()) * kDeg;
  }
  if (options->transitions.bridgeMass > 0.0) {
    out.bridges = kinematicBridges(out.vocabulary, options->transitions.bridgeNearest);
  }
  if (complete) {
    out.graph = TransitionGraph::fromSequences(out.vocabulary.size(), out.states,
                                               options->transitions, out.bridges);
  }
  return out;
}

}  // namespace chaoreo
