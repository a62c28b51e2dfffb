#pragma once
// Training one joint from its posture sample (training_job.cpp's worker step): whether it is
// static, its vocabulary (learned, or the one given), the sample's quantization error and,
// when the sample is the whole corpus, its state sequences and transition graph.

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/grammar/training_job.h"

namespace chaoreo {

struct JointOutcome {
  Vocabulary vocabulary;
  std::vector<std::vector<int>> bridges;  // kinematic bridges per state (empty: none)
  TransitionGraph graph;                  // only when the sample was complete
  std::vector<std::vector<int>> states;   // per clip; only when the sample was complete
  JointTrainingStats stats;
};

struct JointTraining {
  int joint = 0;
  std::string name;
  std::span<const Eigen::Quaterniond> samples;  // normalised
  // The clip boundaries when `samples` is the whole corpus in order; empty otherwise.
  std::span<const int> clipFrames;
  bool complete = false;
  long long corpusFrames = 0;  // frames of the whole corpus (the joint's sample count)
  const TrainingOptions* options = nullptr;
  const Progress* progress = nullptr;

  JointOutcome run() const;
};

// SplitMix64 finaliser: decorrelates the seeds derived from one user seed (per joint, and
// for the posture sample with stream = -1).
std::uint64_t mixSeed(std::uint64_t seed, int stream);

}  // namespace chaoreo
