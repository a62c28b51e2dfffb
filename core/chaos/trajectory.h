#pragma once
// Fixed-step fourth-order Runge–Kutta sampling of a chaotic flow. Fixed steps (not adaptive)
// so that the same inputs give the same samples bit for bit on every run.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/chaos/chaotic_system.h"

namespace chaoreo {

struct IntegrationSettings {
  double step = 0.01;         // RK4 time step
  int transientSteps = 5000;  // steps discarded before the first sample (settle on the attractor)
  int stride = 10;            // RK4 steps between consecutive samples

  // A sentence naming the first bad field, or nullopt when usable.
  std::optional<std::string> validate() const;
};

// Defaults that suit each system's time scale (docs/chaos.md): Rössler step 0.01, stride 10
// (0.1 time units between samples, about 60 samples per loop); Lorenz, which turns about ten
// times faster, step 0.005, stride 2. Both discard 5000 steps of transient.
IntegrationSettings defaultIntegrationSettings(ChaoticSystemKind kind);

// One RK4 step of length `h` from `state`.
Eigen::Vector3d rk4Step(const ChaoticSystem& system, const Eigen::Vector3d& state, double h);

// Advances `state` by `steps` RK4 steps.
Eigen::Vector3d advance(const ChaoticSystem& system, Eigen::Vector3d state, double step, int steps);

// `count` samples, `stride` steps apart, starting at `start` itself (sample 0 is `start`; no
// transient is applied here). Throws std::invalid_argument on bad settings or a negative count,
// std::runtime_error if the flow leaves the finite range (parameters outside the chaotic regime).
std::vector<Eigen::Vector3d> sampleTrajectory(const ChaoticSystem& system,
                                              const Eigen::Vector3d& start,
                                              const IntegrationSettings& settings, int count);

// The same as sampleTrajectory(start_a, count_a) and sampleTrajectory(start_b, count_b), bit for
// bit (errors included), integrating both at once: a variation's reference and perturbed
// trajectories share the system and settings, so the two run in the lanes of one SSE2 register.
std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>> sampleTrajectoryPair(
    const ChaoticSystem& system, const Eigen::Vector3d& startA, int countA,
    const Eigen::Vector3d& startB, int countB, const IntegrationSettings& settings);

}  // namespace chaoreo
