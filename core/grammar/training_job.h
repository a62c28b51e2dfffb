#pragma once
// Trains a GrammarModel from a Corpus: per modelled joint, learn (or take) a vocabulary, snap
// every frame, count transitions; then count the influence tables. Joints are independent,
// so the vocabulary and snapping stages run on `threads` worker threads (std::thread), each
// joint with its own seed derived from options.vocabulary.seed and the joint index, so the
// result does not depend on the thread count or scheduling.

#include <string>
#include <vector>

#include "core/grammar/corpus.h"
#include "core/grammar/grammar_model.h"
#include "core/grammar/influence_diagram.h"
#include "core/grammar/label_carry.h"
#include "core/grammar/vocabulary_file.h"
#include "core/util/progress.h"

namespace chaoreo {

struct TrainingOptions {
  VocabularyLearningOptions vocabulary;
  TransitionPolicy transitions;
  std::vector<std::string> maskedJoints;  // names; unknown names are an error
  // A joint whose samples all lie within this angle of their mean orientation is static: it
  // gets a one-state vocabulary (that mean) with a self-loop, whatever the error bound says.
  double staticThresholdDeg = 0.5;
  // Joints named here keep the given vocabulary (a dancer's library) instead of learning one.
  VocabularySet fixedVocabularies;
  // The dancer's labels to keep across a retraining (the previous model's vocabularies): each
  // goes to the learned state nearest its orientation, within vocabulary.errorBoundDeg
  // (label_carry.h). Fixed vocabularies keep their own labels and take none from here.
  VocabularySet carriedLabels;
  // Replaces InfluenceTopology::fromSkeleton when non-empty (validated).
  InfluenceTopology topology;
  int threads = 0;  // 0 = std::thread::hardware_concurrency(), at least 1
};

struct TrainingResult {
  GrammarModel model;
  double seconds = 0;                 // wall time of run()
  std::vector<LostLabel> lostLabels;  // of options.carriedLabels, by joint name
};

// Reports progress stages "vocabulary" (fraction of joints done), "graphs", "influence".
// Throws std::invalid_argument for bad options (unknown masked or fixed joint names, a fixed
// vocabulary for a masked joint, invalid topology), Cancelled when cancelled (workers stop
// within one Lloyd iteration).
struct TrainingJob {
  const Corpus* corpus = nullptr;
  TrainingOptions options;
  Progress progress;

  TrainingResult run() const;
};

}  // namespace chaoreo
