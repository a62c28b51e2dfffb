#pragma once
// A trained grammar of one genre: the skeleton it was learned on, which joints it models,
// and per modelled joint a vocabulary and a transition graph, plus the influence diagram.
// Immutable once built (TrainingJob builds it, loadGrammarModel reads it); share it by const&.
//
// State convention used everywhere (search, GUI, CLI): a joint state is an index into that
// joint's vocabulary; unmodelled (masked-out) joints have kUnmodelledState (-1), no
// vocabulary, no graph and no diagram node. A body state is a std::vector<int> with one entry
// per skeleton joint.

#include <Eigen/Geometry>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/grammar/corpus.h"
#include "core/grammar/influence_diagram.h"
#include "core/grammar/transition_graph.h"
#include "core/grammar/vocabulary.h"
#include "core/grammar/vocabulary_learner.h"
#include "core/motion/posture.h"
#include "core/motion/skeleton.h"

namespace chaoreo {

inline constexpr int kUnmodelledState = -1;

// Per-joint facts kept with the model (what `train` prints).
struct JointTrainingStats {
  bool isStatic = false;  // the joint never moved in the corpus (see docs/grammar.md)
  long long samples = 0;
  QuantizationError error;  // of the corpus samples against the vocabulary
};

// How the model was trained, stored in the model file.
struct TrainingSettings {
  VocabularyLearningOptions vocabulary;
  TransitionPolicy transitions;
  double staticThresholdDeg = 0.5;
  std::vector<std::string> sourceFiles;
};

class GrammarModel {
 public:
  GrammarModel() = default;
  // Checks consistency (one entry per joint; unmodelled joints have empty vocabulary/graph;
  // graph sizes match vocabularies; diagram topology valid); throws std::invalid_argument.
  GrammarModel(Skeleton skeleton, JointMask mask, std::vector<Vocabulary> vocabularies,
               std::vector<TransitionGraph> graphs, InfluenceDiagram diagram,
               std::vector<JointTrainingStats> stats, TrainingSettings settings);

  const Skeleton& skeleton() const { return skeleton_; }
  const JointMask& mask() const { return mask_; }
  int jointCount() const { return skeleton_.jointCount(); }
  bool isModelled(int joint) const { return mask_.isModelled(joint); }
  // Modelled joints in influence-diagram order (root first, parents before children).
  const std::vector<int>& modelledJoints() const { return modelledJoints_; }

  // Throws std::out_of_range for an unmodelled joint.
  const Vocabulary& vocabulary(int joint) const;
  const TransitionGraph& graph(int joint) const;
  const InfluenceDiagram& influence() const { return diagram_; }
  const JointTrainingStats& stats(int joint) const { return stats_.at(joint); }
  const TrainingSettings& settings() const { return settings_; }

  // Vocabulary size of `joint`, 0 for unmodelled joints.
  int stateCount(int joint) const;
  // Nearest state of `joint` to q (q and -q give the same state); kUnmodelledState for an
  // unmodelled joint.
  int snap(int joint, const Eigen::Quaterniond& q) const;
  // One state per skeleton joint. Throws std::invalid_argument if the posture has a different
  // joint count.
  std::vector<int> snapPosture(const Posture& posture) const;
  // The quaternion of a state (unit, w >= 0). Throws std::out_of_range.
  const Eigen::Quaterniond& stateRotation(int joint, int state) const;
  // Rotations of a body state; unmodelled joints (state -1) get `fallback`'s rotation, or
  // identity when `fallback` is null. Translations are copied from `fallback` or the offsets.
  Posture postureOf(std::span<const int> bodyState, const Posture* fallback = nullptr) const;

  // Total edges over all joints' graphs.
  long long edgeCount() const;

 private:
  Skeleton skeleton_;
  JointMask mask_;
  std::vector<Vocabulary> vocabularies_;
  std::vector<TransitionGraph> graphs_;
  InfluenceDiagram diagram_;
  std::vector<JointTrainingStats> stats_;
  TrainingSettings settings_;
  std::vector<int> modelledJoints_;
};

}  // namespace chaoreo
