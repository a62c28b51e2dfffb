#pragma once
// The two naive in-betweening baselines of the LaFAN1 benchmark (Harvey et al. 2020).

#include "core/inbetween/gap.h"
#include "core/motion/motion.h"

namespace chaoreo {

// Zero velocity: every frame of the gap repeats frame `gap.before` (rotations and translations).
// Requires 0 <= gap.before < gap.after <= frameCount (the `after` frame is not read).
void fillZeroVelocity(Motion& motion, const Gap& gap);

// Interpolation: translations LERP and local rotations SLERP (shortest arc) from frame
// `gap.before` to frame `gap.after`, with weight (f - before) / (after - before) for frame f,
// i.e. linspace(0, 1, n + 2) without its end points. Requires 0 <= before < after < frameCount.
void fillInterpolation(Motion& motion, const Gap& gap);

}  // namespace chaoreo
