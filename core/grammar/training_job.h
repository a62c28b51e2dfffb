#pragma once
// Trains a GrammarModel from clips of one skeleton: per modelled joint, learn (or take) a
// vocabulary, snap every frame, count transitions; then count the influence tables.
// The clips are read one at a time from a ClipSource (or a Corpus in memory), so a library of
// any size trains in bounded memory: first pass, a seeded uniform sample of at most
// options.sampleFrames frames (posture_sample.h) for the vocabularies; second pass, only when
// the corpus has more frames than that, every frame snapped and counted clip by clip
// (corpus_tally.h). A corpus that fits the sample is read once and trained on whole.
// Joints are independent, so the vocabulary stage runs on `threads` worker threads, each joint
// with its own seed derived from options.vocabulary.seed and the joint index; the passes read
// clips on the same number of threads. The result does not depend on the thread count.

#include <functional>
#include <string>
#include <vector>

#include "core/grammar/clip_source.h"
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
  // The vocabularies (and static joints) are learned from at most this many frames, a seeded
  // uniform sample of the corpus; memory is sampleFrames x modelled joints x 32 bytes
  // (100,000 frames of 43 joints: 138 MB), 14 minutes at 120 fps. A corpus with no more
  // frames is used whole. The quantization error of a larger corpus is measured on the sample.
  long long sampleFrames = 100'000;
};

// A clip training left out, and why.
struct SkippedClip {
  std::string clip;  // its label (the file's path)
  std::string reason;
};

struct TrainingResult {
  GrammarModel model;
  double seconds = 0;                      // wall time of run()
  std::vector<LostLabel> lostLabels;       // of options.carriedLabels, by joint name
  long long frames = 0;                    // of the clips trained on
  long long sampledFrames = 0;             // frames the vocabularies were learned from
  bool streamed = false;                   // the corpus did not fit the sample: read twice
  std::vector<SkippedClip> otherSkeleton;  // unlike the first readable clip's skeleton
  std::vector<SkippedClip> unreadable;     // could not be read: the problem, file and line
};

// What TrainingJob::onClip hears after each clip: pass 1 samples, pass 2 counts.
struct ClipProgress {
  int pass = 1;
  std::size_t clipsDone = 0;   // in this pass
  std::size_t clipCount = 0;   // to read in this pass
  long long framesDone = 0;    // in this pass
  std::size_t index = 0;       // the clip just done
  const Clip* clip = nullptr;  // pass 1, when read: its warnings are the caller's to show
};

// Reports progress stages "reading" (pass 1), "vocabulary" (fraction of joints done),
// "counting" (pass 2), "influence". Throws std::invalid_argument for bad options (unknown
// masked or fixed joint names, a fixed vocabulary for a masked joint, invalid topology,
// sampleFrames < 1), std::runtime_error when no clip can be trained on (the message lists
// every clip's problem), Cancelled when cancelled (workers stop within one clip or one Lloyd
// iteration). A clip that cannot be read, or whose skeleton differs from the first readable
// clip's, is left out and listed in the result.
struct TrainingJob {
  const Corpus* corpus = nullptr;  // clips in memory, or (when null) `source`
  TrainingOptions options;
  Progress progress;
  const ClipSource* source = nullptr;                         // clips read when needed
  std::function<void(const ClipProgress&)> onClip = nullptr;  // may be null; one call at a time

  TrainingResult run() const;
};

}  // namespace chaoreo
