#pragma once
// Planted feet stay planted through a filled gap (issue 13, "Root and feet"; docs/search.md,
// "Foot lock"). A fill made of SLERP lines and a tenth of a corpus walk slides a supporting
// foot along the floor; this finds where each foot is in contact and holds it there by leg IK
// (leg_ik.h), blending the lock in and out so that the foot never pops.
//
// Contact is read from the motion itself, never from frames the fill replaced: at the known
// frames (the context before the gap and the frames from the target on) a foot is in contact
// when its ankle is low (near the floor, the lowest ankle of the known frames) and slow; inside
// the gap, when the fill's ankle is low and not moving fast. Each run of contact frames is one
// plant: a plant that touches the known frame before the gap is held where that frame has the
// foot, one that touches the target where the target has it (a run through the whole gap from
// one place to another is split in two, the foot stepping across the middle), and a plant
// inside the gap where the fill has the foot at the run's middle frame. Between plants the
// foot's offset from the fill eases (smoothstep) from one plant's to the next, and to zero at
// the known frames, which are never changed.

#include "core/inbetween/gap.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct FootLockOptions {
  // Off by default: measured (docs/search.md, "Foot lock") it lowers foot skate on salsa at
  // every gap length and on modern dance at 5 and 15 frames, but raises it on modern dance at
  // 30 and 45 (the truth plants where the fill's foot is in the air), and without
  // releaseDistance it crossed the legs of a salsa fill. eval-inbetween --foot-lock turns it on.
  bool enabled = false;
  // A known frame's foot is in contact when its ankle is at most `contactHeight` body heights
  // above the floor and moves horizontally slower than `contactSpeed` heights per second (the
  // thresholds eval-inbetween's foot-skate metric uses on the ground truth).
  double contactHeight = 0.03;
  double contactSpeed = 0.2;
  // Inside the gap the fill's own speed is what the lock removes, so the bound is looser: a
  // low foot moving faster than this (heights per second) is swinging, not sliding.
  double fillSpeed = 0.5;  // 1.0 cost salsa 6 % L2P at 30 frames (docs/search.md, ablation)
  // Contact breaks shorter than this (seconds) join the plants either side into one.
  double mergeSeconds = 0.15;
  // A plant lets go where the fill's foot is further than this (body heights, horizontally)
  // from it: the body has moved on and the foot steps after it.
  double releaseDistance = 0.05;
  // Known frames read on each side of the gap for the floor and the contacts.
  int contextFrames = 10;
  // A plant through the whole gap whose ends are further apart than this (body heights,
  // horizontally) is split in two: the foot steps from one to the other.
  double stepTolerance = 0.03;
};

// What the lock did, for tests and the CLI's JSON.
struct FootLockResult {
  int plants = 0;        // runs of contact frames held
  int lockedFrames = 0;  // (foot, gap frame) pairs moved onto a plant
};

// Locks the planted feet of frames gap.before+1 .. gap.after-1 (already filled) of `motion`.
// Feet are the legs findLegChains finds; a skeleton without legs is left as it is. Requires
// 0 <= gap.before < gap.after < motion.frameCount().
FootLockResult lockPlantedFeet(const Skeleton& skeleton, Motion& motion, const Gap& gap,
                               const FootLockOptions& options = {});

}  // namespace chaoreo
