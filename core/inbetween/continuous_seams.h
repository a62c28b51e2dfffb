#pragma once
// Continuous seams (docs/search.md, "Seams"): after any method has filled a gap so that it
// meets both known frames in value, an offset that is zero at both ends is added to every
// rotation and translation so that the fill also leaves the frame before the gap with the
// context's velocity (and, where frames follow the target, arrives with theirs). The offset
// is an inertialization (Bollo 2018) of the velocity mismatch with a critically damped
// decay of half-life h, tapered by (1 - t/T)^2 so that it vanishes, with its slope, at the
// far end (algorithms.md section 7). The profile is scaled so that the fill's first frame step
// equals the context's exactly (the discrete velocity is continuous).

#include "core/inbetween/gap.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct SeamOptions {
  // Half-life of the decaying velocity offset, seconds (<= 0 turns seams off).
  double halfLifeSeconds = 0.4;  // chosen by cross-validation (docs/search.md)
};

// The offset's profile for a unit velocity mismatch at t = 0 over a gap of length `span`
// (same unit as t): p(0) = 0, p'(0) = 1, p(span) = 0, p'(span) = 0, decaying with `decay`
// = 2 ln 2 / half-life: p(t) = t e^(-decay t) (1 - t / span)^2.
double seamProfile(double t, double span, double decay);

// Adds the seam offsets to frames gap.before+1 .. gap.after-1 of every joint (rotations, as
// rotation vectors left-multiplied in the parent's frame; translations as vectors). The
// velocity mismatch at the start seam is (frame before - the one before it) - (first fill
// frame - frame before); at the end seam it is measured the same way against the frame after
// the target, when there is one. Nothing is done at a seam without a context frame beyond
// it. Throws std::invalid_argument for a gap outside the motion.
void applyContinuousSeams(Motion& motion, const Gap& gap, const SeamOptions& options = {});

}  // namespace chaoreo
