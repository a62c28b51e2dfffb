#pragma once
// Learns one joint's vocabulary from its corpus samples: antipodal-aware k-means with
// k-means++ seeding, distance 1 - |p.q|, centroid = principal eigenvector of sum q q^T.
// The size is chosen per joint by an error bound: seeding adds states (k-means++ D^2
// sampling) until `coverage` of the samples lie within `errorBoundDeg` of a state, Lloyd
// iterations refine the states, and seeding resumes if refinement left the bound unmet.
// Never more than `maxStates` states (the bound is then reported as unmet, not hidden).

#include <Eigen/Geometry>
#include <cstdint>
#include <span>

#include "core/grammar/vocabulary.h"
#include "core/util/progress.h"

namespace chaoreo {

struct VocabularyLearningOptions {
  double errorBoundDeg = 8.0;  // geodesic error bound for `coverage` of the samples
  double coverage = 0.95;      // fraction of samples that must meet the bound
  int maxStates = 400;         // the seed's M^lambda < 400
  int maxLloydIterations = 20;
  std::uint64_t seed = 1;  // same seed + same samples -> same vocabulary
};

// Quantization error of a set of samples against a vocabulary, in degrees.
struct QuantizationError {
  double meanDeg = 0;
  double p95Deg = 0;
  double maxDeg = 0;
  long long samples = 0;
};

QuantizationError measureQuantizationError(const Vocabulary& vocabulary,
                                           std::span<const Eigen::Quaterniond> samples);

// The learning job for one joint. Inputs are fixed on construction; run() may be called from
// any thread (no shared state). Throws std::invalid_argument for no samples or bad options
// (errorBoundDeg <= 0, coverage outside (0, 1], maxStates < 1), Cancelled when
// `progress` is cancelled (checked between Lloyd iterations and every few seeding steps).
struct VocabularyLearner {
  std::span<const Eigen::Quaterniond> samples;
  VocabularyLearningOptions options;
  const Progress* progress = nullptr;  // only check() is used here; may be null

  Vocabulary run() const;
};

}  // namespace chaoreo
