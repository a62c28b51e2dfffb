#include "core/grammar/vocabulary_learner.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>

#include "core/grammar/rotation_distance.h"

namespace chaoreo {

namespace {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}
double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

// Uniform double in [0, 1) from the generator's bits, so results do not depend on the
// standard library's distribution implementation.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// The k-means++ state: centres chosen so far and each sample's distance 1 - |p.q| to its
// nearest centre, with the number of samples that break the bound kept up to date.
class Seeding {
 public:
  Seeding(std::span<const Eigen::Quaterniond> samples, double boundDistance)
      : samples_(samples),
        bound_(boundDistance),
        distance_(samples.size(), std::numeric_limits<double>::infinity()),
        violators_(static_cast<long long>(samples.size())) {}

  void add(const Eigen::Quaterniond& centre) {
    centres_.push_back(centre);
    violators_ = 0;
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      distance_[i] = std::min(distance_[i], rotationDistance(centre, samples_[i]));
      if (distance_[i] > bound_) ++violators_;
    }
  }

  // Restarts from refined centres.
  void reset(std::vector<Eigen::Quaterniond> centres) {
    std::fill(distance_.begin(), distance_.end(), std::numeric_limits<double>::infinity());
    centres_.clear();
    for (const Eigen::Quaterniond& c : centres) add(c);
  }

  // D^2 sampling: a sample with probability proportional to its squared distance.
  // Returns nullopt when every sample coincides with a centre.
  std::optional<std::size_t> pick(std::mt19937_64& rng) const {
    double total = 0;
    for (double d : distance_) total += d * d;
    if (!(total > 0)) return std::nullopt;
    const double target = uniform01(rng) * total;
    double running = 0;
    std::size_t last = 0;
    for (std::size_t i = 0; i < distance_.size(); ++i) {
      if (distance_[i] <= 0) continue;
      running += distance_[i] * distance_[i];
      last = i;
      if (running > target) return i;
    }
    return last;
  }

  long long violators() const { return violators_; }
  const std::vector<Eigen::Quaterniond>& centres() const { return centres_; }

 private:
  std::span<const Eigen::Quaterniond> samples_;
  double bound_;
  std::vector<double> distance_;
  long long violators_;
  std::vector<Eigen::Quaterniond> centres_;
};

// One Lloyd step: assign every sample to its nearest centre (k-d tree, searched from the
// sample's previous centre: most keep theirs, and the search only has to confirm it), replace each
// centre by the principal eigenvector of its cluster's sum q q^T. Returns how many assignments
// changed; empty clusters keep their centre.
long long lloydStep(std::span<const Eigen::Quaterniond> samples,
                    std::vector<Eigen::Quaterniond>& centres, std::vector<int>& assignment) {
  const Vocabulary current(centres);
  std::vector<Eigen::Matrix4d> scatter(centres.size(), Eigen::Matrix4d::Zero());
  long long changed = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int nearest = current.nearest(samples[i], assignment[i]);
    if (nearest != assignment[i]) ++changed;
    assignment[i] = nearest;
    const Eigen::Vector4d v = samples[i].coeffs();
    scatter[nearest].noalias() += v * v.transpose();
  }
  for (std::size_t c = 0; c < centres.size(); ++c) {
    if (scatter[c].trace() <= 0) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(scatter[c]);
    const Eigen::Vector4d principal = solver.eigenvectors().col(3);  // largest eigenvalue last
    Eigen::Quaterniond q;
    q.coeffs() = principal;
    centres[c] = canonicalQuaternion(q);
  }
  return changed;
}

}  // namespace

QuantizationError measureQuantizationError(const Vocabulary& vocabulary,
                                           std::span<const Eigen::Quaterniond> samples) {
  QuantizationError error;
  error.samples = static_cast<long long>(samples.size());
  if (samples.empty()) return error;
  std::vector<double> angles(samples.size());
  double sum = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    angles[i] = vocabulary.snap(samples[i]).angle;
    sum += angles[i];
  }
  error.meanDeg = degrees(sum / static_cast<double>(samples.size()));
  error.maxDeg = degrees(*std::max_element(angles.begin(), angles.end()));
  // Nearest-rank 95th percentile: the smallest angle that at least 95% of samples do not exceed.
  const std::size_t rank =
      static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(samples.size()))) - 1;
  std::nth_element(angles.begin(), angles.begin() + static_cast<std::ptrdiff_t>(rank),
                   angles.end());
  error.p95Deg = degrees(angles[rank]);
  return error;
}

Vocabulary VocabularyLearner::run() const {
  if (samples.empty()) throw std::invalid_argument("cannot learn a vocabulary from no samples");
  if (!(options.errorBoundDeg > 0) || !(options.errorBoundDeg < 180)) {
    throw std::invalid_argument(
        fmt::format("error bound must be in (0, 180) degrees, got {}", options.errorBoundDeg));
  }
  if (!(options.coverage > 0) || options.coverage > 1) {
    throw std::invalid_argument(
        fmt::format("coverage must be in (0, 1], got {}", options.coverage));
  }
  if (options.maxStates < 1) {
    throw std::invalid_argument(fmt::format("max states must be >= 1, got {}", options.maxStates));
  }
  std::mt19937_64 rng(options.seed);
  const double bound = 1.0 - std::cos(radians(options.errorBoundDeg) / 2.0);
  const auto allowed = static_cast<long long>(
      std::floor((1.0 - options.coverage) * static_cast<double>(samples.size())));
  const auto check = [this] {
    if (progress) progress->check();
  };

  Seeding seeding(samples, bound);
  const auto seedUntilBound = [&] {
    while (seeding.violators() > allowed &&
           static_cast<int>(seeding.centres().size()) < options.maxStates) {
      const std::optional<std::size_t> next = seeding.pick(rng);
      if (!next) break;
      seeding.add(canonicalQuaternion(samples[*next]));
      if (seeding.centres().size() % 16 == 0) check();
    }
  };
  seeding.add(canonicalQuaternion(samples[rng() % samples.size()]));

  // Seed to the bound, refine, and grow again if refinement broke the bound. Refinement
  // lowers the mean error, usually the tail too; three rounds were enough on the corpus.
  constexpr int kRounds = 3;
  std::vector<int> assignment(samples.size(), -1);
  for (int round = 0; round < kRounds; ++round) {
    seedUntilBound();
    std::vector<Eigen::Quaterniond> centres = seeding.centres();
    if (centres.size() > 1) {
      const auto settled = static_cast<long long>(samples.size() / 500);  // < 0.2% moved
      std::fill(assignment.begin(), assignment.end(), -1);
      for (int iteration = 0; iteration < options.maxLloydIterations; ++iteration) {
        check();
        if (lloydStep(samples, centres, assignment) <= settled) break;
      }
    }
    seeding.reset(std::move(centres));
    if (seeding.violators() <= allowed) break;
  }
  seedUntilBound();  // the last word is the bound's, never a refinement that broke it
  return Vocabulary(seeding.centres());
}

}  // namespace chaoreo
