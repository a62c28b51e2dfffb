#include "core/inbetween/exemplar_library.h"

#include <cmath>
#include <stdexcept>

namespace chaoreo {

double headingOf(const Eigen::Quaterniond& rootRotation) {
  const Eigen::Vector3d forward = rootRotation * Eigen::Vector3d::UnitZ();
  return std::atan2(forward.x(), forward.z());
}

Eigen::Vector3d rotationStep(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond q = b * a.conjugate();
  const Eigen::Quaterniond u = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  const double s = u.vec().norm();
  if (s < 1e-12) return 2.0 * u.vec();
  return 2.0 * std::atan2(s, u.w()) / s * u.vec();
}

namespace {

std::vector<const Clip*> pointersTo(std::span<const Clip> clips) {
  std::vector<const Clip*> out;
  out.reserve(clips.size());
  for (const Clip& clip : clips) out.push_back(&clip);
  return out;
}

}  // namespace

ExemplarLibrary::ExemplarLibrary(const GrammarModel& model, std::span<const Clip> clips)
    : ExemplarLibrary(model, std::span<const Clip* const>(pointersTo(clips))) {}

ExemplarLibrary::ExemplarLibrary(const GrammarModel& model, std::span<const Clip* const> clips) {
  const int joints = model.jointCount();
  byState_.resize(static_cast<std::size_t>(joints));
  for (int j = 0; j < joints; ++j)
    byState_[j].resize(static_cast<std::size_t>(model.stateCount(j)));
  if (!clips.empty()) frameTime_ = clips.front()->motion.frameTime();
  for (const Clip* pointer : clips) {
    const Clip& clip = *pointer;
    if (clip.motion.jointCount() != joints) {
      throw std::invalid_argument("ExemplarLibrary: " + clip.name +
                                  " has another skeleton than the model");
    }
    Motion motion = clip.motion;
    motion.makeSignContinuous();
    ExemplarTake take;
    take.frames = motion.frameCount();
    take.rotations.resize(static_cast<std::size_t>(joints));
    take.states.resize(static_cast<std::size_t>(joints));
    take.steps.resize(static_cast<std::size_t>(joints));
    take.walkWeight.resize(static_cast<std::size_t>(joints));
    const int index = static_cast<int>(takes_.size());
    for (int j = 0; j < joints; ++j) {
      const auto r = motion.rotations(j);
      take.rotations[j].assign(r.begin(), r.end());
      auto& steps = take.steps[j];
      steps.assign(static_cast<std::size_t>(take.frames), Eigen::Vector3d::Zero());
      for (int f = 1; f < take.frames; ++f) steps[f] = rotationStep(r[f - 1], r[f]);
      auto& states = take.states[j];
      auto& weight = take.walkWeight[j];
      states.assign(static_cast<std::size_t>(take.frames), kUnmodelledState);
      weight.assign(static_cast<std::size_t>(take.frames), 0.0);
      if (!model.isModelled(j)) continue;
      const TransitionGraph& graph = model.graph(j);
      for (int f = 0; f < take.frames; ++f) {
        states[f] = model.snap(j, r[f]);
        byState_[j][states[f]].push_back({index, f});
        if (f > 0) {
          const double w = graph.weight(states[f - 1], states[f]);
          weight[f] = weight[f - 1] + (w == kNoEdge ? 0.0 : w);
        }
      }
    }
    take.heading.resize(static_cast<std::size_t>(take.frames), 0.0);
    if (joints > 0) {
      for (int f = 0; f < take.frames; ++f) take.heading[f] = headingOf(take.rotations[0][f]);
    }
    take.root.resize(static_cast<std::size_t>(take.frames), Eigen::Vector3d::Zero());
    if (motion.hasTranslation(0)) {
      const auto t = motion.translations(0);
      take.root.assign(t.begin(), t.end());
    }
    frameCount_ += take.frames;
    takes_.push_back(std::move(take));
  }
}

std::span<const ExemplarFrame> ExemplarLibrary::framesIn(int joint, int state) const {
  if (joint < 0 || joint >= static_cast<int>(byState_.size())) return {};
  const auto& perState = byState_[joint];
  if (state < 0 || state >= static_cast<int>(perState.size())) return {};
  return perState[state];
}

}  // namespace chaoreo
