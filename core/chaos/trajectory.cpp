#include "core/chaos/trajectory.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace chaoreo {

std::optional<std::string> IntegrationSettings::validate() const {
  if (!(step > 0.0) || !std::isfinite(step)) return fmt::format("step {} must be > 0", step);
  if (transientSteps < 0) return fmt::format("transient {} must be >= 0", transientSteps);
  if (stride < 1) return fmt::format("stride {} must be >= 1", stride);
  return std::nullopt;
}

IntegrationSettings defaultIntegrationSettings(ChaoticSystemKind kind) {
  if (kind == ChaoticSystemKind::Lorenz)
    return {.step = 0.005, .transientSteps = 5000, .stride = 2};
  return {.step = 0.01, .transientSteps = 5000, .stride = 10};
}

namespace {

// One RK4 step of `flow(parameters, state)`; a template so the flow inlines into the loop.
template <class Flow>
Eigen::Vector3d rk4StepOf(Flow flow, const std::array<double, 3>& p, const Eigen::Vector3d& state,
                          double h) {
  const Eigen::Vector3d k1 = flow(p, state);
  const Eigen::Vector3d k2 = flow(p, state + 0.5 * h * k1);
  const Eigen::Vector3d k3 = flow(p, state + 0.5 * h * k2);
  const Eigen::Vector3d k4 = flow(p, state + h * k3);
  return state + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

template <class Flow>
Eigen::Vector3d advanceOf(Flow flow, const std::array<double, 3>& p, Eigen::Vector3d state,
                          double h, int steps) {
  for (int i = 0; i < steps; ++i) state = rk4StepOf(flow, p, state, h);
  return state;
}

constexpr auto kRossler = [](const std::array<double, 3>& p, const Eigen::Vector3d& s) {
  return rosslerFlow(p, s);
};
constexpr auto kLorenz = [](const std::array<double, 3>& p, const Eigen::Vector3d& s) {
  return lorenzFlow(p, s);
};

}  // namespace

Eigen::Vector3d rk4Step(const ChaoticSystem& system, const Eigen::Vector3d& state, double h) {
  return system.kind == ChaoticSystemKind::Rossler
             ? rk4StepOf(kRossler, system.parameters, state, h)
             : rk4StepOf(kLorenz, system.parameters, state, h);
}

Eigen::Vector3d advance(const ChaoticSystem& system, Eigen::Vector3d state, double step,
                        int steps) {
  return system.kind == ChaoticSystemKind::Rossler
             ? advanceOf(kRossler, system.parameters, state, step, steps)
             : advanceOf(kLorenz, system.parameters, state, step, steps);
}

std::vector<Eigen::Vector3d> sampleTrajectory(const ChaoticSystem& system,
                                              const Eigen::Vector3d& start,
                                              const IntegrationSettings& settings, int count) {
  if (auto problem = settings.validate()) throw std::invalid_argument(*problem);
  if (count < 0) throw std::invalid_argument(fmt::format("sample count {} must be >= 0", count));
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(static_cast<std::size_t>(count));
  Eigen::Vector3d state = start;
  for (int i = 0; i < count; ++i) {
    if (!state.allFinite() || state.cwiseAbs().maxCoeff() > 1e12) {
      throw std::runtime_error(fmt::format(
          "the {} trajectory diverged at sample {} (parameters outside a bounded regime?)",
          chaoticSystemName(system.kind), i));
    }
    samples.push_back(state);
    if (i + 1 < count) state = advance(system, state, settings.step, settings.stride);
  }
  return samples;
}

}  // namespace chaoreo
