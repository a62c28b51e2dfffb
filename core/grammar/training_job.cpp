#include "core/grammar/training_job.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/grammar/kinematic_bridges.h"
#include "core/grammar/rotation_distance.h"

namespace chaoreo {

namespace {

// SplitMix64 finaliser: decorrelates the per-joint seeds derived from one user seed.
std::uint64_t mixSeed(std::uint64_t seed, int joint) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(joint + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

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

struct JointOutcome {
  Vocabulary vocabulary;
  TransitionGraph graph;
  std::vector<std::vector<int>> states;  // per clip
  JointTrainingStats stats;
};

JointOutcome trainJoint(const Corpus& corpus, int joint, const TrainingOptions& options,
                        const Progress& progress) {
  std::vector<Eigen::Quaterniond> samples;
  samples.reserve(static_cast<std::size_t>(corpus.frameCount()));
  for (const Clip& clip : corpus.clips()) {
    for (const Eigen::Quaterniond& q : clip.motion.rotations(joint))
      samples.push_back(q.normalized());
  }
  JointOutcome out;
  out.stats.samples = static_cast<long long>(samples.size());
  const std::string& name = corpus.skeleton().joints[joint].name;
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
    if (widest * 180.0 / std::numbers::pi <= options.staticThresholdDeg) staticAt = mean;
  }
  if (const auto fixed = options.fixedVocabularies.find(name);
      fixed != options.fixedVocabularies.end()) {
    out.vocabulary = fixed->second;
    // A static joint given several states (an imported library) is searched like any other.
    out.stats.isStatic = staticAt.has_value() && out.vocabulary.size() == 1;
  } else if (staticAt) {
    out.vocabulary = Vocabulary({*staticAt});
    out.stats.isStatic = true;
  } else {
    VocabularyLearningOptions learning = options.vocabulary;
    learning.seed = mixSeed(options.vocabulary.seed, joint);
    out.vocabulary = VocabularyLearner{samples, learning, &progress}.run();
  }
  progress.check();
  // Snap every frame once: the states feed the graph and the influence tables, the angles
  // the quantization error.
  std::vector<double> angles;
  angles.reserve(samples.size());
  std::size_t next = 0;
  for (const Clip& clip : corpus.clips()) {
    std::vector<int>& sequence = out.states.emplace_back();
    sequence.reserve(static_cast<std::size_t>(clip.motion.frameCount()));
    for (int f = 0; f < clip.motion.frameCount(); ++f) {
      const Snap snap = out.vocabulary.snap(samples[next++]);
      sequence.push_back(snap.state);
      angles.push_back(snap.angle);
    }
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
  const std::vector<std::vector<int>> bridges =
      options.transitions.bridgeMass > 0.0
          ? kinematicBridges(out.vocabulary, options.transitions.bridgeNearest)
          : std::vector<std::vector<int>>{};
  out.graph = TransitionGraph::fromSequences(out.vocabulary.size(), out.states, options.transitions,
                                             bridges);
  return out;
}

}  // namespace

TrainingResult TrainingJob::run() const {
  const auto start = std::chrono::steady_clock::now();
  if (!corpus) throw std::invalid_argument("training needs a corpus");
  const Skeleton& skeleton = corpus->skeleton();
  const JointMask mask = JointMask::excluding(skeleton, options.maskedJoints);
  if (!mask.isModelled(0)) throw std::invalid_argument("the root joint cannot be masked out");
  for (const auto& [name, vocabulary] : options.fixedVocabularies) {
    const std::optional<int> joint = skeleton.findJoint(name);
    if (!joint) throw std::invalid_argument(fmt::format("vocabulary for unknown joint '{}'", name));
    if (!mask.isModelled(*joint)) {
      throw std::invalid_argument(fmt::format("vocabulary given for masked joint '{}'", name));
    }
    if (vocabulary.empty())
      throw std::invalid_argument(fmt::format("empty vocabulary for '{}'", name));
  }
  if (!(options.staticThresholdDeg >= 0)) {
    throw std::invalid_argument("static threshold must be >= 0 degrees");
  }
  const InfluenceTopology topology = options.topology.parent.empty()
                                         ? InfluenceTopology::fromSkeleton(skeleton, mask)
                                         : options.topology;
  topology.validate(skeleton, mask);

  std::vector<int> work;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (mask.isModelled(j)) work.push_back(j);
  }
  const int n = skeleton.jointCount();
  std::vector<JointOutcome> outcomes(n);
  std::atomic<std::size_t> nextJob{0};
  std::atomic<bool> failed{false};
  std::exception_ptr firstError;
  std::mutex mutex;  // guards firstError, done and progress reports
  std::size_t done = 0;
  const auto worker = [&] {
    for (;;) {
      if (failed.load()) return;
      const std::size_t i = nextJob.fetch_add(1);
      if (i >= work.size()) return;
      try {
        outcomes[work[i]] = trainJoint(*corpus, work[i], options, progress);
        const std::lock_guard lock(mutex);
        ++done;
        progress.report(0.9 * static_cast<double>(done) / static_cast<double>(work.size()),
                        "vocabulary");
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!firstError) firstError = std::current_exception();
        failed.store(true);
        return;
      }
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int threads = std::clamp(options.threads > 0 ? options.threads : static_cast<int>(hardware),
                                 1, std::max(1, static_cast<int>(work.size())));
  progress.report(0.0, "vocabulary");
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();  // the calling thread works too
  for (std::thread& t : pool) t.join();
  if (firstError) std::rethrow_exception(firstError);
  progress.check();

  progress.report(0.9, "influence");
  std::vector<std::vector<std::vector<int>>> states(n);
  std::vector<int> stateCounts(n, 0);
  std::vector<Vocabulary> vocabularies(n);
  std::vector<TransitionGraph> graphs(n);
  std::vector<JointTrainingStats> stats(n);
  for (int j = 0; j < n; ++j) {
    states[j] = std::move(outcomes[j].states);
    stateCounts[j] = outcomes[j].vocabulary.size();
    vocabularies[j] = std::move(outcomes[j].vocabulary);
    graphs[j] = std::move(outcomes[j].graph);
    stats[j] = outcomes[j].stats;
  }
  InfluenceDiagram diagram = InfluenceDiagram::fromStates(topology, states, stateCounts);

  TrainingSettings settings;
  settings.vocabulary = options.vocabulary;
  settings.transitions = options.transitions;
  settings.staticThresholdDeg = options.staticThresholdDeg;
  for (const Clip& clip : corpus->clips()) {
    settings.sourceFiles.push_back(clip.sourcePath.empty() ? clip.name : clip.sourcePath);
  }
  std::vector<LostLabel> lostLabels;
  for (const auto& [name, labelled] : options.carriedLabels) {
    const std::optional<int> joint = skeleton.findJoint(name);
    if (joint && mask.isModelled(*joint) && options.fixedVocabularies.count(name) == 0) {
      for (LostLabel& lost :
           carryLabels(name, labelled, vocabularies[*joint], options.vocabulary.errorBoundDeg)) {
        lostLabels.push_back(std::move(lost));
      }
    } else if (!joint || !mask.isModelled(*joint)) {
      Vocabulary none;  // the joint is not modelled any more: every label is lost
      for (LostLabel& lost : carryLabels(name, labelled, none, 0.0)) {
        lostLabels.push_back(std::move(lost));
      }
    }
  }
  TrainingResult result{GrammarModel(skeleton, mask, std::move(vocabularies), std::move(graphs),
                                     std::move(diagram), std::move(stats), std::move(settings)),
                        0.0, std::move(lostLabels)};
  progress.report(1.0, "done");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace chaoreo
