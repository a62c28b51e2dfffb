#pragma once
// The chaotic variation job (Bradley & Stuart 1998, after Dabby 1996): map the N postures of a
// clip onto N samples of a reference trajectory, follow a second trajectory from a perturbed
// state, and play, for each of its samples, the posture whose cell it falls in.
//
// The reference trajectory starts from `initialCondition`, runs `transientSteps` RK4 steps to
// settle on the attractor, then takes N samples `stride` steps apart: reference point i is
// posture i. The variation trajectory starts from reference sample 0 plus `perturbation` (the
// perturbation is applied after the transient, so a small one keeps the opening intact and
// diverges later, as Dabby's variations do) and takes `length` samples the same way.
// A zero perturbation therefore replays the source order exactly.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/chaos/cell_lookup.h"
#include "core/chaos/chaotic_system.h"
#include "core/chaos/trajectory.h"
#include "core/motion/motion.h"
#include "core/util/frame_span.h"
#include "core/variation/abrupt_transition.h"
#include "core/variation/run_placement.h"

namespace chaoreo {

struct VariationSettings {
  ChaoticSystem system = rosslerBradleyStuart();
  Eigen::Vector3d initialCondition = Eigen::Vector3d(1.0, 1.0, 1.0);
  Eigen::Vector3d perturbation = Eigen::Vector3d(0.05, 0.0, 0.0);
  IntegrationSettings integration;  // use defaultIntegrationSettings(system.kind) for Lorenz
  CellMapping mapping = CellMapping::Nearest3d;
  Projection projection = Projection::XY;  // for Nearest2d
  std::optional<int> length;               // output frames; nullopt: the source's frame count
  TransitionScoring scoring;
  // Where each run is played on the floor (run_placement.h); does not change the order.
  Placement placement = Placement::Travel;

  // A sentence naming the first bad field, or nullopt when usable.
  std::optional<std::string> validate() const;
};

struct Variation {
  std::vector<Eigen::Vector3d> reference;   // one point per source posture
  std::vector<Eigen::Vector3d> trajectory;  // one point per output frame
  std::vector<int> order;                   // source posture played at each output frame
  std::vector<AbruptTransition> transitions;
};

// The order only (no scoring): reference and variation trajectories and the cell of each
// variation sample. Throws std::invalid_argument on bad settings or postureCount < 1.
Variation variationOrder(int postureCount, const VariationSettings& settings);

// variationOrder over the clip's frames, then its abrupt transitions scored on the clip.
Variation makeVariation(const Clip& clip, const VariationSettings& settings);

// A clip that plays `order` of `source`'s frames; name gets a "-variation" suffix and
// sourcePath is kept. With Placement::Travel each run's root continues on the floor from where
// the previous run ended (runPlacements); with Absolute every root is copied as captured.
// Requires every entry to be a frame of `source` (std::out_of_range).
Clip playOrder(const Clip& source, const std::vector<int>& order,
               Placement placement = Placement::Travel);

// The output frames whose source frames run consecutively (order[i] = order[i-1] + 1 inside),
// each as a half-open FrameSpan: the coherent subsequences between abrupt transitions, in
// output order, covering every output frame once.
std::vector<FrameSpan> consecutiveRuns(const std::vector<int>& order);

}  // namespace chaoreo
