#include "core/chaos/trajectory.h"

#include <emmintrin.h>
#include <fmt/format.h>

#include <algorithm>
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

namespace {

// Two doubles in one SSE2 register: lane 0 for trajectory A, lane 1 for B. Each operator is one
// IEEE operation per lane, so a lane computes exactly what the scalar code computes.
struct Lanes {
  __m128d v;
};
inline Lanes operator+(Lanes a, Lanes b) {
  return {_mm_add_pd(a.v, b.v)};
}
Lanes operator-(Lanes a, Lanes b) {
  return {_mm_sub_pd(a.v, b.v)};
}
Lanes operator*(Lanes a, Lanes b) {
  return {_mm_mul_pd(a.v, b.v)};
}
Lanes operator-(Lanes a) {
  return {_mm_xor_pd(a.v, _mm_set1_pd(-0.0))};
}  // exact negation
Lanes broadcast(double x) {
  return {_mm_set1_pd(x)};
}

struct LanePoint {
  Lanes x, y, z;
};

// rosslerFlow and lorenzFlow (chaotic_system.h) term for term, in the same order; lambdas so
// that they inline into the loop.
constexpr auto kRosslerLanes = [](const std::array<Lanes, 3>& p, const LanePoint& s) {
  return LanePoint{-s.y - s.z, s.x + p[0] * s.y, p[1] + s.z * (s.x - p[2])};
};
constexpr auto kLorenzLanes = [](const std::array<Lanes, 3>& p, const LanePoint& s) {
  return LanePoint{p[0] * (s.y - s.x), s.x * (p[1] - s.z) - s.y, s.x * s.y - p[2] * s.z};
};

LanePoint plusScaled(const LanePoint& s, Lanes c, const LanePoint& k) {
  return {s.x + c * k.x, s.y + c * k.y, s.z + c * k.z};
}

// rk4StepOf with the same evaluation order as its Eigen expressions: state + (0.5 h) k1, ...,
// state + (h / 6) (((k1 + 2 k2) + 2 k3) + k4).
template <class Flow>
LanePoint advanceLanes(Flow flow, const std::array<Lanes, 3>& p, LanePoint s, double h, int steps) {
  const Lanes halfStep = broadcast(0.5 * h), step = broadcast(h), sixth = broadcast(h / 6.0),
              two = broadcast(2.0);
  for (int i = 0; i < steps; ++i) {
    const LanePoint k1 = flow(p, s);
    const LanePoint k2 = flow(p, plusScaled(s, halfStep, k1));
    const LanePoint k3 = flow(p, plusScaled(s, halfStep, k2));
    const LanePoint k4 = flow(p, plusScaled(s, step, k3));
    s = {s.x + sixth * (((k1.x + two * k2.x) + two * k3.x) + k4.x),
         s.y + sixth * (((k1.y + two * k2.y) + two * k3.y) + k4.y),
         s.z + sixth * (((k1.z + two * k2.z) + two * k3.z) + k4.z)};
  }
  return s;
}

Eigen::Vector3d lane(const LanePoint& s, int which) {
  alignas(16) double x[2], y[2], z[2];
  _mm_store_pd(x, s.x.v);
  _mm_store_pd(y, s.y.v);
  _mm_store_pd(z, s.z.v);
  return {x[which], y[which], z[which]};
}

bool bounded(const Eigen::Vector3d& state) {
  return state.allFinite() && state.cwiseAbs().maxCoeff() <= 1e12;
}

}  // namespace

std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>> sampleTrajectoryPair(
    const ChaoticSystem& system, const Eigen::Vector3d& startA, int countA,
    const Eigen::Vector3d& startB, int countB, const IntegrationSettings& settings) {
  if (auto problem = settings.validate()) throw std::invalid_argument(*problem);
  const auto separately = [&] {
    auto a = sampleTrajectory(system, startA, settings, countA);
    return std::make_pair(std::move(a), sampleTrajectory(system, startB, settings, countB));
  };
  if (countA < 0 || countB < 0) return separately();  // its error
  const std::array<Lanes, 3> p = {broadcast(system.parameters[0]), broadcast(system.parameters[1]),
                                  broadcast(system.parameters[2])};
  const auto advancePair = [&](const LanePoint& s) {
    return system.kind == ChaoticSystemKind::Rossler
               ? advanceLanes(kRosslerLanes, p, s, settings.step, settings.stride)
               : advanceLanes(kLorenzLanes, p, s, settings.step, settings.stride);
  };
  std::vector<Eigen::Vector3d> a, b;
  a.reserve(static_cast<std::size_t>(countA));
  b.reserve(static_cast<std::size_t>(countB));
  LanePoint state{{_mm_set_pd(startB.x(), startA.x())},
                  {_mm_set_pd(startB.y(), startA.y())},
                  {_mm_set_pd(startB.z(), startA.z())}};
  const int both = std::min(countA, countB);
  for (int i = 0; i < both; ++i) {
    const Eigen::Vector3d sa = lane(state, 0), sb = lane(state, 1);
    // A diverging trajectory: let the one-at-a-time code find it and word the error.
    if (!bounded(sa) || !bounded(sb)) return separately();
    a.push_back(sa);
    b.push_back(sb);
    if (i + 1 < both) state = advancePair(state);
  }
  // The longer one goes on alone, from its last sample, as sampleTrajectory would.
  const bool aLonger = countA > countB;
  std::vector<Eigen::Vector3d>& rest = aLonger ? a : b;
  const int count = aLonger ? countA : countB;
  if (static_cast<int>(rest.size()) < count) {
    Eigen::Vector3d s = rest.empty() ? (aLonger ? startA : startB)
                                     : advance(system, rest.back(), settings.step, settings.stride);
    for (int i = static_cast<int>(rest.size()); i < count; ++i) {
      if (!bounded(s)) return separately();
      rest.push_back(s);
      if (i + 1 < count) s = advance(system, s, settings.step, settings.stride);
    }
  }
  return {std::move(a), std::move(b)};
}

}  // namespace chaoreo
