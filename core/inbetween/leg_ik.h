#pragma once
// Keeping planted feet still across a filled gap: which joints form a leg, and an analytic
// two-bone IK that puts the ankle on a target while the foot keeps its world orientation.

#include <Eigen/Geometry>
#include <vector>

#include "core/inbetween/gap.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct LegChain {
  int hip = -1;    // the thigh joint (rotates the whole leg)
  int knee = -1;   // the shin joint, child of hip
  int ankle = -1;  // the foot joint, child of knee
};

// Joints whose name contains "foot" or "ankle" (case-insensitive, not "toe", "twist" or
// "share", which name helper bones) with a parent and grandparent: one chain per foot found.
std::vector<LegChain> findLegChains(const Skeleton& skeleton);

// Rewrites the local rotations of chain.hip and chain.knee in `posture` so that the ankle lies
// at `target` (as near as the bone lengths allow), bending in the plane the leg already bends
// in; the ankle joint's world rotation is kept. Returns false, leaving the posture as it was,
// when the leg is straight and the bend plane is undefined while the target needs a bend.
bool solveLegIk(const Skeleton& skeleton, const LegChain& chain, const Eigen::Vector3d& target,
                Posture& posture);

// For each leg whose ankle is within `tolerance` (world units) of the same place at
// gap.before and gap.after, pins the ankle of every gap frame to the straight line between
// the two by leg IK, so a foot planted at both ends does not slide. Returns how many legs were
// pinned. Requires 0 <= before < after < frameCount.
int pinPlantedFeet(const Skeleton& skeleton, Motion& motion, const Gap& gap, double tolerance);

}  // namespace chaoreo
