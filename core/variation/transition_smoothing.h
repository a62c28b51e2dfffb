#pragma once
// Smoothing abrupt transitions of a variation: the one path the editor and chaoreo-cli smooth
// both take (docs/chaos.md, "Smoothing"). By default a fill is made of observed corpus motion
// (fillGapFromExemplars: one walk per joint from the clips the grammar was trained on, bent
// onto both known frames, continuous seams) from the known frame before the fill to the
// known frame after it; the grammar search still decides a natural-length fill's length.
// FillMethod::StatePath keeps the older fill: the search runs for exactly the fill's frames
// and fillGapFromStatePath turns its states into motion; when it returns no path the fill is
// made by SLERP/LERP interpolation instead and says so. The result is a ProjectFill the
// editor previews and accepts with insertFill, and the CLI splices in with spliceFills.
//
// Modes (fill_length.h): KeepLength replaces a window of the fill's length around the seam
// (about half before, half after; moved, never shortened, when it meets the clip's ends or an
// earlier fill); Insert puts the fill between the seam's two frames.

#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/inbetween/exemplar_fill.h"
#include "core/inbetween/exemplar_library.h"
#include "core/inbetween/state_path_fill.h"
#include "core/motion/motion.h"
#include "core/project/project.h"
#include "core/search/search_result.h"
#include "core/search/search_settings.h"
#include "core/util/progress.h"
#include "core/variation/fill_length.h"

namespace chaoreo {

// How a fill's frames are made.
enum class FillMethod {
  Exemplar,   // observed corpus walks per joint (exemplar_fill.h): what eval-inbetween's
              // "chaoreo" row measures, and the default
  StatePath,  // the search's path of vocabulary states (state_path_fill.h)
};
std::string_view fillMethodName(FillMethod method);  // "exemplar", "state-path"
std::optional<FillMethod> fillMethodFromName(std::string_view name);

struct SmoothingOptions {
  SmoothingMode mode = SmoothingMode::KeepLength;
  FillLength length;  // default: the search's natural length, at least 1/3 s
  SearchSettings search;
  FillMethod method = FillMethod::Exemplar;
  // The corpus the exemplar fill reads, built once per smoothing call (smoothing_exemplars.h);
  // required for FillMethod::Exemplar (the job throws without one).
  std::shared_ptr<const ExemplarLibrary> exemplars;
  ExemplarFillOptions exemplarFill;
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
  ProjectFill fill;  // also when the goal was not reached (the best partial path, blended in)
  // State path: the search for the fill's frames; exemplar: the natural-length search (none
  // ran, searched == false, for a length the dancer chose). Why it stopped, path, counts.
  SearchResult search;
  bool searched = false;
  int naturalFrames = 0;  // the search's own length between the seam's two frames
  std::optional<ExemplarFillResult> exemplar;  // what an exemplar fill was made of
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
  // The variation's other cuts (output frames of `played`, sorted): no seam's velocity is
  // read across one of them (the frame beyond a known frame there belongs to another run), nor
  // the floor speed an insert carries on.
  std::span<const int> cuts;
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
  // Keep-length: the transition whose fill's window holds this one (its frames were replaced
  // by that fill, so its cut is smoothed too); -1 when it has a fill of its own or failed.
  int coveredBy = -1;
};

// Smooths `transitions` (output frames, any order; each with its own length where `lengths`
// has an entry for it, else options.length) one after another on a working copy of `played`,
// so that each fill starts from the frames the fills before it left: a keep-length window
// begins no earlier than the previous fill's end, and a transition inside an earlier fill is
// reported as covered by it. `accepted` are keep-length fills already in `played` (sorted):
// windows stay clear of them too. `otherCuts` are the variation's transitions that are not
// smoothed now (output frames, any order): a seam's velocity is never read across one.
// Cancelled propagates; other errors are reported per transition.
std::vector<SmoothedTransition> smoothTransitions(
    const GrammarModel& model, const Clip& played, std::vector<int> transitions,
    const SmoothingOptions& options, std::span<const std::pair<int, FillLength>> lengths = {},
    const Progress& progress = {}, std::span<const ProjectFill> accepted = {},
    std::span<const int> otherCuts = {});

}  // namespace chaoreo
