#pragma once
// The grammar's fill of a gap from observed motion (docs/search.md, "Exemplar fill"). Joint by
// joint in the influence diagram's order, each joint's frames come from one observed walk of
// that joint in the corpus: a run of corpus frames that starts in the joint's start state or
// one grammar edge from it, time-warped to the gap. The walk is chosen by a cost that knows
// where the motion is going: distance to both known frames, agreement with the context's
// velocity, the walk's -log P under the joint's grammar and the influence diagram's
// P(child | parent) against the parent's chosen walk. Each joint picks its own walk, so a
// fill is a new combination, not a pasted whole pose. The walk is then bent onto both known
// frames (offsets blended across the gap), mixed with the SLERP line by `detailGain` (the
// residual form), and continuous seams (continuous_seams.h) match the context's velocity.

#include "core/grammar/grammar_model.h"
#include "core/inbetween/continuous_seams.h"
#include "core/inbetween/exemplar_library.h"
#include "core/inbetween/foot_lock.h"
#include "core/inbetween/gap.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct ExemplarFillOptions {
  // Time warps tried: a walk of warp x span corpus frames is played over the gap's span.
  std::vector<double> warps{0.8, 1.0, 1.25};
  double endWeight = 1.0;           // squared angle (rad) to the frame before and after
  double velocityWeight = 100.0;    // squared per-frame angular velocity difference at the start
  double likelihoodWeight = 0.0;    // the walk's mean -log P per frame under the joint's graph
  double coordinationWeight = 0.0;  // mean -log P(child state | parent's walk's state)
  // Squared angle (rad) between the walk bent onto both ends and the SLERP line, at a quarter,
  // half and three quarters of the gap: of walks that fit the ends alike, the calmer one.
  double straightWeight = 0.0;
  // The root's walk is chosen for the whole body: the other moving joints' end and velocity
  // costs at the same corpus frames, times this, join the root's (0 = the root alone).
  double bodyWeight = 3.0;
  // The root's walk should travel as the context does: squared differences, in rest heights,
  // of its displacement across the gap and (times the gap's frames) of its start velocity.
  double travelWeight = 100.0;
  // A joint may keep its parent's walk (same corpus frames) at this factor times its cost:
  // 1 = no preference, smaller = a walk of its own must fit that much better to be taken.
  double parentWalkFactor = 0.5;
  // The root's walk must end on the side of the target that the shortest turn reaches (it may
  // still turn more than half a turn when the context spins, but not the other way round).
  bool shortTurns = false;
  // Residual form: 0 = SLERP line, 1 = the bent walk. The root's rotation has its own gain
  // (turns: a SLERP root turns the short way round).
  // Defaults chosen by cross-validation inside the salsa training clips (docs/search.md); the
  // root's gain was 0.3 while the grid started there, and is 0.1 since the grid reaches 0.
  double detailGain = 0.1;
  double rootGain = 0.1;
  // >= 0: the root's turn about the vertical (its heading) has this gain instead of rootGain,
  // which then applies to the rest of the root's residual (tilt, bounce); < 0: rootGain for all.
  double rootYawGain = -1.0;
  // Longer gaps trust the walk less: both gains are divided by (1 + gap frames / this); <= 0 = off.
  double gainFalloffFrames = 0.0;
  // Root translation: 0 = LERP, 1 = the walk's own travel (turned to the fill's heading,
  // bent onto the target).
  double rootTravelGain = 0.5;
  SeamOptions seams{};
  // Planted feet held still through the fill (foot_lock.h). With the lock off, ankles planted
  // at both ends are pinned (pinPlantedFeet) within plantTolerance (fraction of rest height;
  // <= 0 = off).
  FootLockOptions footLock{};
  double plantTolerance = 0.03;
};

// What a fill was made of (the CLI's JSON reports it).
struct ExemplarFillResult {
  int exemplarJoints = 0;      // joints realised from an observed walk
  int inheritedJoints = 0;     // unmodelled joints that follow their nearest ancestor's walk
  int interpolatedJoints = 0;  // joints SLERPed (unmodelled, static, or no walk fits the gap)
  int unmatchedJoints = 0;     // moving joints (root included) for which no walk fits the gap
  // Exemplar joints whose walk starts outside their state's grammar neighbourhood: no walk from
  // there fitted the gap, so any corpus frame could start it.
  int widenedJoints = 0;
  int sameWalkAsParent =
      0;  // exemplar joints whose walk is their parent's (same take, frame, warp)
  long long observedSteps = 0;  // state changes along the chosen walks (all observed transitions)
  long long bridgeSteps = 0;    // kinematic-bridge steps used (always 0 here: walks are observed)
};

// Fills frames gap.before+1 .. gap.after-1 of `motion` (the model's skeleton). Frames before
// and after the gap are read as context (the velocity at the start seam needs gap.before >= 1).
// Throws std::invalid_argument for a gap outside the motion or another skeleton.
ExemplarFillResult fillGapFromExemplars(const GrammarModel& model, const ExemplarLibrary& library,
                                        Motion& motion, const Gap& gap,
                                        const ExemplarFillOptions& options = {});

}  // namespace chaoreo
