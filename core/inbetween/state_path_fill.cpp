#include "core/inbetween/state_path_fill.h"

#include <cmath>
#include <stdexcept>

#include "core/inbetween/leg_ik.h"

namespace chaoreo {

namespace {

Eigen::Quaterniond alignedTo(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference) {
  return q.dot(reference) < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
}

// Key rotations of one joint along the path, sign-continuous and starting on q_before's side.
std::vector<Eigen::Quaterniond> keyRotations(const GrammarModel& model,
                                             std::span<const std::vector<int>> path, int joint,
                                             const Eigen::Quaterniond& before, int passes) {
  std::vector<Eigen::Quaterniond> keys;
  keys.reserve(path.size());
  Eigen::Quaterniond previous = before;
  for (const auto& body : path) {
    previous = alignedTo(model.stateRotation(joint, body[joint]), previous);
    keys.push_back(previous);
  }
  for (int pass = 0; pass < passes && keys.size() > 2; ++pass) {
    std::vector<Eigen::Quaterniond> smoothed = keys;
    for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
      smoothed[k].coeffs() =
          (0.25 * keys[k - 1].coeffs() + 0.5 * keys[k].coeffs() + 0.25 * keys[k + 1].coeffs())
              .normalized();
    }
    keys.swap(smoothed);
  }
  return keys;
}

// The path's rotation at fraction `alpha` of the way: SLERP between the two keys around it.
Eigen::Quaterniond sampleKeys(const std::vector<Eigen::Quaterniond>& keys, double alpha) {
  if (keys.size() == 1) return keys.front();
  const double at = alpha * static_cast<double>(keys.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(std::floor(at)), keys.size() - 2);
  return keys[i].slerp(at - static_cast<double>(i), keys[i + 1]);
}

Eigen::Vector3d hermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                        const Eigen::Vector3d& p1, const Eigen::Vector3d& v1, double t) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * v0 + (-2 * t3 + 3 * t2) * p1 +
         (t3 - t2) * v1;
}

void fillRoot(Motion& motion, const Gap& gap, RootPath mode) {
  constexpr int kRoot = 0;
  if (!motion.hasTranslation(kRoot)) return;
  auto t = motion.translations(kRoot);
  const Eigen::Vector3d p0 = t[gap.before];
  const Eigen::Vector3d p1 = t[gap.after];
  const double span = gap.after - gap.before;
  // Tangents in "per gap" units: velocity per frame times the gap's frames.
  Eigen::Vector3d v0 = p1 - p0;
  Eigen::Vector3d v1 = p1 - p0;
  if (mode == RootPath::Hermite) {
    if (gap.before > 0) v0 = (t[gap.before] - t[gap.before - 1]) * span;
    if (gap.after + 1 < motion.frameCount()) v1 = (t[gap.after + 1] - t[gap.after]) * span;
  }
  for (int f = gap.before + 1; f < gap.after; ++f) {
    const double w = gap.weight(f);
    t[f] = mode == RootPath::Hermite ? hermite(p0, v0, p1, v1, w) : Eigen::Vector3d(p0 + w * (p1 - p0));
  }
}

}  // namespace

void fillGapFromStatePath(const GrammarModel& model, std::span<const std::vector<int>> path,
                          Motion& motion, const Gap& gap, const PathFillOptions& options) {
  if (path.empty()) throw std::invalid_argument("fillGapFromStatePath: the path is empty");
  if (gap.before < 0 || gap.after <= gap.before || gap.after >= motion.frameCount()) {
    throw std::invalid_argument("fillGapFromStatePath: the gap lies outside the motion");
  }
  if (motion.jointCount() != model.jointCount()) {
    throw std::invalid_argument("fillGapFromStatePath: the motion's skeleton is not the model's");
  }
  for (const auto& body : path) {
    if (static_cast<int>(body.size()) != model.jointCount()) {
      throw std::invalid_argument("fillGapFromStatePath: a body state has the wrong joint count");
    }
  }
  for (int j = 0; j < motion.jointCount(); ++j) {
    auto rotations = motion.rotations(j);
    const Eigen::Quaterniond before = rotations[gap.before];
    // Joints the path leaves out (unmodelled, or the root when it was not searched) interpolate.
    if (!model.isModelled(j) || path.front()[j] == kUnmodelledState) {
      const Eigen::Quaterniond after = rotations[gap.after];
      for (int f = gap.before + 1; f < gap.after; ++f) {
        rotations[f] = before.slerp(gap.weight(f), after);
      }
    } else {
      const auto keys = keyRotations(model, path, j, before, options.smoothingPasses);
      const Eigen::Quaterniond after = alignedTo(rotations[gap.after], keys.back());
      const Eigen::Quaterniond startOffset = before * keys.front().conjugate();
      const Eigen::Quaterniond endOffset = after * keys.back().conjugate();
      for (int f = gap.before + 1; f < gap.after; ++f) {
        const double w = gap.weight(f);
        rotations[f] = (startOffset.slerp(w, endOffset) * sampleKeys(keys, w)).normalized();
      }
    }
    for (int f = gap.before + 1; f < gap.after; ++f) {
      rotations[f] = alignedTo(rotations[f], rotations[f - 1]);
    }
    if (j != 0 && motion.hasTranslation(j)) {
      auto t = motion.translations(j);
      for (int f = gap.before + 1; f < gap.after; ++f) {
        t[f] = t[gap.before] + gap.weight(f) * (t[gap.after] - t[gap.before]);
      }
    }
  }
  fillRoot(motion, gap, options.root);
  if (options.plantTolerance > 0.0) {
    pinPlantedFeet(model.skeleton(), motion, gap,
                   options.plantTolerance * model.skeleton().restHeight());
  }
}

}  // namespace chaoreo
