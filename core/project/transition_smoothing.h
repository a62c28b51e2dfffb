#pragma once
// Smoothing one abrupt transition of a variation: the frames around it are replaced by motion
// the grammar search finds from the posture before the window to the posture after it
// (BodyStateSearch, then fillGapFromStatePath). The result is a ProjectFill the editor previews
// and, when accepted, splices in with insertFill.

#include "core/grammar/grammar_model.h"
#include "core/motion/motion.h"
#include "core/project/project.h"
#include "core/search/search_result.h"
#include "core/search/search_settings.h"
#include "core/util/progress.h"

namespace chaoreo {

struct TransitionSmoothingResult {
  ProjectFill fill;     // also when the goal was not reached (the best partial path, blended in)
  SearchResult search;  // why it stopped (search.reason), its path and its counts
};

struct TransitionSmoothingJob {
  const GrammarModel* model = nullptr;  // trained on the clip's skeleton
  const Clip* played = nullptr;         // the variation as it plays now (playVariation), no fill
                                        // may cover the window
  int transitionIndex = 0;              // output frame that starts the new run
  int halfWindow = 6;                   // frames replaced on each side of the seam
  SearchSettings search;
  Progress progress;  // cancelling stops the search (run() then throws Cancelled)

  // Window [begin, end) = [index - halfWindow, index + halfWindow) clamped so that one known
  // frame stays on each side. Throws std::invalid_argument for a missing model or clip, a
  // skeleton the model does not fit, or a transition too close to either end to fill.
  TransitionSmoothingResult run() const;
};

}  // namespace chaoreo
