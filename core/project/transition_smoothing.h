#pragma once
// Smoothing abrupt transitions of a variation: the one path the editor and chaoreo-cli smooth
// both take (docs/chaos.md, "Smoothing"). The grammar search runs from the known frame before
// the fill to the known frame after it, for exactly the fill's frames (fillGapFromStatePath
// turns its states into motion, with the frames around as context); when it returns no path
// the fill is made by SLERP/LERP interpolation instead and says so. The result is a ProjectFill
// the editor previews and accepts with insertFill, and the CLI splices in with spliceFills.
//
// Modes (fill_length.h): KeepLength replaces a window of the fill's length around the seam
// (about half before, half after; moved, never shortened, when it meets the clip's ends or an
// earlier fill); Insert puts the fill between the seam's two frames.

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/inbetween/state_path_fill.h"
#include "core/motion/motion.h"
#include "core/project/fill_length.h"
#include "core/project/project.h"
#include "core/search/search_result.h"
#include "core/search/search_settings.h"
#include "core/util/progress.h"

namespace chaoreo {

struct SmoothingOptions {
  SmoothingMode mode = SmoothingMode::KeepLength;
  FillLength length;  // default: the search's natural length, at least 1/3 s
  SearchSettings search;
  PathFillOptions pathFill;
  // Insert mode only: move every frame after the seam along the floor by the distance the
  // dancer covers during the fill at the seam's speed, so it keeps its pace (travel placement);
  // false leaves the later frames where they are (absolute placement).
  bool carryFloor = true;
  // > 0: a natural-length fill whose root would step further than this between two frames
  // (world units) is lengthened until it does not (up to twice, in proportion): the dancer
  // gets there at no more than its own top speed. Callers pass largestRootStep(source clip).
  // Lengths the dancer chose are kept as chosen.
  double rootStepLimit = 0.0;
};

// The largest frame-to-frame step of the root (joint 0) translation; 0 without one.
double largestRootStep(const Motion& motion);

struct TransitionSmoothingResult {
  ProjectFill fill;       // also when the goal was not reached (the best partial path, blended in)
  SearchResult search;    // why it stopped (search.reason), its path and its counts
  int naturalFrames = 0;  // the search's own length between the seam's two frames
};

struct TransitionSmoothingJob {
  const GrammarModel* model = nullptr;  // trained on the clip's skeleton
  const Clip* played = nullptr;  // the variation as it plays now, one frame per output frame of
                                 // the unfilled order (keep-length fills only)
  int transitionIndex = 0;       // output frame that starts the new run
  SmoothingOptions options;
  // A keep-length window replaces frames in [earliestFrame, latestFrame) only (fills already
  // made before and after it).
  int earliestFrame = 0;
  int latestFrame = std::numeric_limits<int>::max();
  Progress progress;  // cancelling stops the search (run() then throws Cancelled)

  // Throws std::invalid_argument for a missing model or clip, a skeleton the model does not
  // fit, a bad length, or a transition too close to either end (or to earliestFrame) to fill.
  TransitionSmoothingResult run() const;
};

// Path steps (consecutive body states) in which every joint that changed state took an edge
// observed in the corpus, and those in which some joint took a kinematic bridge.
struct BridgeUse {
  int observedSteps = 0;
  int bridgedSteps = 0;
};
BridgeUse countBridgeUse(const GrammarModel& model, std::span<const std::vector<int>> path);

// One chosen transition's outcome in smoothTransitions.
struct SmoothedTransition {
  int transitionIndex = 0;
  std::optional<TransitionSmoothingResult> result;  // nullopt: not filled, see `problem`
  std::string problem;  // why not ("inside the fill of frame N", the job's error)
};

// Smooths `transitions` (output frames, any order; each with its own length where `lengths`
// has an entry for it, else options.length) one after another on a working copy of `played`,
// so that each fill starts from the frames the fills before it left: a keep-length window
// begins no earlier than the previous fill's end, and a transition inside an earlier fill is
// reported as covered by it. `accepted` are keep-length fills already in `played` (sorted):
// windows stay clear of them too. Cancelled propagates; other errors are reported per
// transition.
std::vector<SmoothedTransition> smoothTransitions(
    const GrammarModel& model, const Clip& played, std::vector<int> transitions,
    const SmoothingOptions& options, std::span<const std::pair<int, FillLength>> lengths = {},
    const Progress& progress = {}, std::span<const ProjectFill> accepted = {});

}  // namespace chaoreo
