#include "core/inbetween/exemplar_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/inbetween/leg_ik.h"

namespace chaoreo {

namespace {

using Quat = Eigen::Quaterniond;
using Vec = Eigen::Vector3d;

constexpr int kRoot = 0;
// A joint whose start state's neighbourhood holds more corpus frames than this is matched on
// every k-th of them (k chosen to stay under the cap): the cost of a fill stays bounded.
constexpr std::size_t kCandidateCap = 4000;
constexpr int kCoordinationSamples = 5;
// Walks are matched in two stages: every candidate start frame by what does not depend on the
// time warp (start pose and velocity, the root's step; for the root's body cost, the other
// joints' start poses), then the best kShortlist frames in full, at every warp.
constexpr std::size_t kShortlist = 96;

double angleBetween(const Quat& a, const Quat& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

Quat alignedTo(const Quat& q, const Quat& reference) {
  return q.dot(reference) < 0.0 ? Quat(-q.coeffs()) : q;
}

// Rotation per frame from a to b, in the parent's frame (b = step * a).
Vec stepOf(const Quat& a, const Quat& b) {
  return rotationStep(a, b);
}

// q^t for a residual q kept sign-continuous over the gap: the rotation by t times q's angle
// about q's axis while that angle is at most half a turn (Identity().slerp(t, q) then), and by
// t times (a whole turn less the angle) past it. Slerp takes the shorter of q and -q, so a
// residual that passes half a turn mid-gap jumped by t turns there (a hand flicked out in one
// frame on modern dance); scaled along its own arc it would end a gap whose walk turns a limb a
// whole turn more than the line at t turns, not at the known frame. Folded, it is continuous
// and vanishes at both ends.
Quat foldedPower(const Quat& q, double t) {
  const Vec v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return Quat::Identity();
  const double angle = 2.0 * std::atan2(s, q.w());  // in [0, 2 pi]: q's sign is kept
  const double half = 0.5 * t * std::min(angle, 2.0 * std::numbers::pi - angle);
  const Vec axis = v / s * std::sin(half);
  return Quat(std::cos(half), axis.x(), axis.y(), axis.z());
}

Quat sampleAt(const std::vector<Quat>& r, double x) {
  const int last = static_cast<int>(r.size()) - 1;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, std::max(0, last - 1));
  if (last <= 0) return r.front();
  return r[i].slerp(std::clamp(x - i, 0.0, 1.0), r[i + 1]);
}

Vec sampleAt(const std::vector<Vec>& p, double x) {
  const int last = static_cast<int>(p.size()) - 1;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, std::max(0, last - 1));
  if (last <= 0) return p.front();
  const double u = std::clamp(x - i, 0.0, 1.0);
  return (1.0 - u) * p[i] + u * p[i + 1];
}

struct Walk {
  int take = -1;
  int frame = 0;
  double length = 0.0;  // corpus frames played over the gap
  double cost = std::numeric_limits<double>::infinity();
  Quat align = Quat::Identity();  // the root's walk is turned to the fill's heading
  bool valid() const { return take >= 0; }
};

// What a joint's walk must fit: the frames around the gap.
struct JointContext {
  Quat before = Quat::Identity();
  Quat after = Quat::Identity();  // sign-aligned to `before`
  Vec velocity = Vec::Zero();     // per frame, into `before`
  bool hasVelocity = false;
  bool moving = false;  // the root, or a modelled joint that is not static
};

// The root's travel around the gap, in units of the skeleton's rest height.
struct RootContext {
  bool known = false;
  double unit = 1.0;
  Vec step = Vec::Zero();    // translation per frame into the frame before the gap
  Vec across = Vec::Zero();  // from the frame before the gap to the frame after
  bool hasStep = false;
};

struct WalkMatcher {
  const GrammarModel& model;
  const std::vector<JointContext>& context;
  const RootContext& root;
  const ExemplarLibrary& library;
  const ExemplarFillOptions& options;
  const std::vector<Walk>& chosen;  // walks of the joints done so far
  double span = 0.0;                // gap.after - gap.before, in the fill's frames
  double rate = 1.0;                // corpus frames per fill frame

  int stateAt(int take, int joint, double x) const {
    const auto& states = library.takes()[take].states[joint];
    return states[std::clamp(static_cast<int>(std::lround(x)), 0,
                             static_cast<int>(states.size()) - 1)];
  }

  // Distance of one joint's corpus frames [frame, frame + length] to its context: squared
  // angles to both known frames and squared velocity difference at the start.
  double fit(int joint, const ExemplarTake& take, int frame, double length,
             const Quat& align) const {
    const JointContext& c = context[joint];
    const auto& r = take.rotations[joint];
    const double a0 = angleBetween(align * r[frame], c.before);
    const double a1 = angleBetween(align * sampleAt(r, frame + length), c.after);
    double cost = options.endWeight * (a0 * a0 + a1 * a1);
    if (c.hasVelocity) {
      cost +=
          options.velocityWeight * (align * take.steps[joint][frame] - c.velocity).squaredNorm();
    }
    return cost;
  }

  // The root's walk also answers for the body: the other moving joints' fit at the same
  // corpus frames, weighted by bodyWeight (0 = the root alone).
  double bodyFit(const ExemplarTake& take, int frame, double length, double budget) const {
    double cost = 0.0;
    for (int j = 1; j < static_cast<int>(context.size()) && cost < budget; ++j) {
      if (context[j].moving)
        cost += options.bodyWeight * fit(j, take, frame, length, Quat::Identity());
    }
    return cost;
  }

  // The warp-independent part of a candidate's cost (a lower bound of what consider adds).
  // Every term is >= 0, so a candidate whose cost reaches `budget` is costed no further: first
  // by a bound without acos (angle^2 >= 8 (1 - cos(angle / 2)), as x >= sin x), which rules
  // out most candidates, then exactly for the rest (the same sums, in the same order).
  double startCost(int joint, const ExemplarFrame& c,
                   double budget = std::numeric_limits<double>::infinity()) const {
    const ExemplarTake& take = library.takes()[c.take];
    if (c.frame < 1) return std::numeric_limits<double>::infinity();
    const auto& r = take.rotations[joint];
    const JointContext& jc = context[joint];
    Quat align = Quat::Identity();
    if (joint == kRoot) {
      align = Quat(Eigen::AngleAxisd(headingOf(jc.before) - take.heading[c.frame], Vec::UnitY()));
    }
    const Quat start = align * r[c.frame];
    const double velocityCost =
        jc.hasVelocity ? options.velocityWeight *
                             (align * take.steps[joint][c.frame] - jc.velocity).squaredNorm()
                       : 0.0;
    double travelCost = -1.0;  // none
    if (joint == kRoot && root.known && root.hasStep && options.travelWeight > 0.0) {
      const auto& p = take.root;
      const Vec step = align * (p[c.frame] - p[c.frame - 1]) / root.unit;
      travelCost = options.travelWeight * span * span * (step - root.step).squaredNorm();
    }
    const bool body = joint == kRoot && options.bodyWeight > 0.0;
    const auto bodyVelocityCost = [&](int j) {
      return context[j].hasVelocity
                 ? options.velocityWeight *
                       (take.steps[j][c.frame] - context[j].velocity).squaredNorm()
                 : 0.0;
    };
    if (std::isfinite(budget)) {
      const double d = std::min(1.0, std::abs(start.dot(jc.before)));
      double lower = options.endWeight * 8.0 * (1.0 - d) + velocityCost + std::max(0.0, travelCost);
      if (lower >= budget) return lower;
      for (int j = 1; body && j < static_cast<int>(context.size()); ++j) {
        if (!context[j].moving) continue;
        const double dj =
            std::min(1.0, std::abs(take.rotations[j][c.frame].dot(context[j].before)));
        lower += options.bodyWeight * (options.endWeight * 8.0 * (1.0 - dj) + bodyVelocityCost(j));
        if (lower >= budget) return lower;
      }
    }
    const double a0 = angleBetween(start, jc.before);
    double cost = options.endWeight * a0 * a0;
    cost += velocityCost;
    if (travelCost >= 0.0) cost += travelCost;
    for (int j = 1; body && j < static_cast<int>(context.size()) && cost < budget; ++j) {
      if (!context[j].moving) continue;
      const double aj = angleBetween(take.rotations[j][c.frame], context[j].before);
      double cj = options.endWeight * aj * aj;
      cj += bodyVelocityCost(j);
      cost += options.bodyWeight * cj;
    }
    return cost;
  }

  // The kShortlist candidates of least startCost (in corpus order). A candidate is costed
  // only up to the worst of the best kShortlist so far: it cannot enter the list beyond that.
  std::vector<ExemplarFrame> shortlist(int joint, std::vector<ExemplarFrame> frames) const {
    if (frames.size() <= kShortlist) return frames;
    std::vector<std::pair<double, std::size_t>> best;  // a max-heap on cost
    best.reserve(kShortlist);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const bool full = best.size() == kShortlist;
      const double cost = startCost(
          joint, frames[i], full ? best.front().first : std::numeric_limits<double>::infinity());
      if (!full) {
        best.emplace_back(cost, i);
        std::push_heap(best.begin(), best.end());
      } else if (cost < best.front().first) {
        std::pop_heap(best.begin(), best.end());
        best.back() = {cost, i};
        std::push_heap(best.begin(), best.end());
      }
    }
    std::sort(best.begin(), best.end(),
              [](const auto& a, const auto& b) { return a.second < b.second; });
    std::vector<ExemplarFrame> kept;
    kept.reserve(kShortlist);
    for (const auto& [cost, i] : best) kept.push_back(frames[i]);
    return kept;
  }

  void consider(int joint, const ExemplarFrame& c, Walk& best, double factor = 1.0) const {
    const ExemplarTake& take = library.takes()[c.take];
    const auto& r = take.rotations[joint];
    const Quat& before = context[joint].before;
    const Quat& after = context[joint].after;
    const Vec* velocity = context[joint].hasVelocity ? &context[joint].velocity : nullptr;
    if (c.frame < 1) return;
    // What does not depend on the warp, once per candidate.
    Quat align = Quat::Identity();
    if (joint == kRoot) {
      align = Quat(Eigen::AngleAxisd(headingOf(before) - take.heading[c.frame], Vec::UnitY()));
    }
    const double startAngle = angleBetween(align * r[c.frame], before);
    for (double warp : options.warps) {
      const double length = span * warp * rate;
      if (c.frame + length > take.frames - 1) continue;
      double cost = options.endWeight * startAngle * startAngle;
      if (factor * cost >= best.cost) continue;
      const Quat s0 = align * r[c.frame];
      const Quat s1 = align * sampleAt(r, c.frame + length);
      const double endAngle = angleBetween(s1, after);
      cost += options.endWeight * endAngle * endAngle;
      if (joint == kRoot && options.shortTurns) {
        // The walk's own turn from s0 to s1 and the short one from before to after agree in
        // sign only if both take the same side of the half turn.
        if ((s0.conjugate() * s1).w() * (before.conjugate() * after).w() < 0.0) continue;
      }
      if (options.straightWeight > 0.0) {
        const Quat startOffset = before * s0.conjugate();
        const Quat endOffset = alignedTo(alignedTo(after, s1) * s1.conjugate(), startOffset);
        double sum = 0.0;
        for (double w : {0.25, 0.5, 0.75}) {
          const Quat bent =
              startOffset.slerp(w, endOffset) * (align * sampleAt(r, c.frame + w * length));
          const double a = angleBetween(bent, before.slerp(w, after));
          sum += a * a;
        }
        cost += options.straightWeight * sum / 3.0;
      }
      if (velocity != nullptr) {
        const Vec v = align * take.steps[joint][c.frame];
        cost += options.velocityWeight * (v - *velocity).squaredNorm();
      }
      if (cost >= best.cost) continue;
      if (options.likelihoodWeight > 0.0 && model.isModelled(joint)) {
        const auto& w = take.walkWeight[joint];
        const int end = std::min(static_cast<int>(std::floor(c.frame + length)), take.frames - 1);
        cost += options.likelihoodWeight * (w[end] - w[c.frame]) / length;
      }
      if (options.coordinationWeight > 0.0 && model.isModelled(joint)) {
        const int parent = model.influence().parentOf(joint);
        if (parent >= 0 && chosen[parent].valid() && model.isModelled(parent)) {
          const Walk& p = chosen[parent];
          double sum = 0.0;
          for (int k = 0; k < kCoordinationSamples; ++k) {
            const double x = static_cast<double>(k) / (kCoordinationSamples - 1);
            const double prob = model.influence().probability(
                joint, stateAt(p.take, parent, p.frame + x * p.length),
                stateAt(c.take, joint, c.frame + x * length));
            sum -= std::log(std::max(prob, 1e-4));
          }
          cost += options.coordinationWeight * sum / kCoordinationSamples;
        }
      }
      if (joint == kRoot && root.known && options.travelWeight > 0.0) {
        const auto& p = take.root;
        const Vec across = align * (sampleAt(p, c.frame + length) - p[c.frame]) / root.unit;
        cost += options.travelWeight * (across - root.across).squaredNorm();
        if (root.hasStep) {
          const Vec step = align * (p[c.frame] - p[c.frame - 1]) / root.unit;
          cost += options.travelWeight * span * span * (step - root.step).squaredNorm();
        }
      }
      if (joint == kRoot && options.bodyWeight > 0.0 && cost < best.cost) {
        cost += bodyFit(take, c.frame, length, best.cost - cost);
      }
      cost *= factor;
      if (cost < best.cost) best = Walk{c.take, c.frame, length, cost, align};
    }
  }
};

// Corpus frames a joint's walk may start from: its start state and the states one grammar edge
// (observed or bridge) away; every frame for the root (its states hold the heading in the room,
// which the walk is turned to) and for a joint the grammar does not model.
std::vector<ExemplarFrame> startFrames(const GrammarModel& model, const ExemplarLibrary& library,
                                       int joint, const Quat& before, bool anyFrame = false) {
  std::vector<ExemplarFrame> frames;
  if (anyFrame || joint == kRoot || !model.isModelled(joint)) {
    for (int t = 0; t < static_cast<int>(library.takes().size()); ++t) {
      for (int f = 0; f < library.takes()[t].frames; ++f) frames.push_back({t, f});
    }
  } else {
    const int start = model.snap(joint, before);
    const auto own = library.framesIn(joint, start);
    frames.assign(own.begin(), own.end());
    for (const Transition& e : model.graph(joint).successors(start)) {
      if (e.to == start) continue;
      const auto more = library.framesIn(joint, e.to);
      frames.insert(frames.end(), more.begin(), more.end());
    }
  }
  if (frames.size() > kCandidateCap) {
    const std::size_t stride = (frames.size() + kCandidateCap - 1) / kCandidateCap;
    std::vector<ExemplarFrame> kept;
    for (std::size_t i = 0; i < frames.size(); i += stride) kept.push_back(frames[i]);
    frames.swap(kept);
  }
  return frames;
}

}  // namespace

ExemplarFillResult fillGapFromExemplars(const GrammarModel& model, const ExemplarLibrary& library,
                                        Motion& motion, const Gap& gap,
                                        const ExemplarFillOptions& options) {
  if (gap.before < 0 || gap.after <= gap.before || gap.after >= motion.frameCount()) {
    throw std::invalid_argument("fillGapFromExemplars: the gap lies outside the motion");
  }
  if (motion.jointCount() != model.jointCount()) {
    throw std::invalid_argument("fillGapFromExemplars: the motion's skeleton is not the model's");
  }
  ExemplarFillResult result;
  if (gap.length() < 1) return result;
  const int joints = motion.jointCount();
  const double span = gap.after - gap.before;
  std::vector<Walk> chosen(static_cast<std::size_t>(joints));
  const double rate = library.frameTime() > 0.0 ? motion.frameTime() / library.frameTime() : 1.0;
  std::vector<JointContext> context(static_cast<std::size_t>(joints));
  for (int j = 0; j < joints; ++j) {
    const auto r = motion.rotations(j);
    JointContext& c = context[j];
    c.before = r[gap.before];
    c.after = alignedTo(r[gap.after], c.before);
    c.hasVelocity = gap.before >= 1;
    if (c.hasVelocity) c.velocity = stepOf(r[gap.before - 1], c.before);
    c.moving = j == kRoot || (model.isModelled(j) && !model.stats(j).isStatic);
  }
  RootContext root;
  if (motion.hasTranslation(kRoot)) {
    const auto t = motion.translations(kRoot);
    root.known = true;
    root.unit = std::max(1e-9, model.skeleton().restHeight());
    root.across = (t[gap.after] - t[gap.before]) / root.unit;
    root.hasStep = gap.before >= 1;
    if (root.hasStep) root.step = (t[gap.before] - t[gap.before - 1]) / root.unit;
  }
  const WalkMatcher matcher{model, context, root, library, options, chosen, span, rate};

  // The root first, then the modelled joints parents before children, then the rest.
  std::vector<int> order{kRoot};
  for (int j : model.modelledJoints()) {
    if (j != kRoot) order.push_back(j);
  }
  for (int j = 0; j < joints; ++j) {
    if (j != kRoot && !model.isModelled(j)) order.push_back(j);
  }

  for (int j : order) {
    auto r = motion.rotations(j);
    const Quat before = r[gap.before];
    const Quat after = context[j].after;
    Walk walk;
    const bool wanted = context[j].moving;
    if (!library.empty() && wanted) {
      for (const ExemplarFrame& c : matcher.shortlist(j, startFrames(model, library, j, before))) {
        matcher.consider(j, c, walk);
      }
      // The parent's walk, at the same corpus frames, is always a candidate: with
      // parentWalkFactor < 1 the joint keeps it unless a walk of its own fits clearly better.
      const int parent = model.isModelled(j) ? model.influence().parentOf(j) : -1;
      if (parent >= 0 && chosen[parent].valid() && options.parentWalkFactor < 1.0) {
        const Walk& p = chosen[parent];
        const double warp = p.length / (span * rate);
        ExemplarFillOptions one = options;
        one.warps = {warp};
        const WalkMatcher single{model, context, root, library, one, chosen, span, rate};
        single.consider(j, {p.take, p.frame}, walk, options.parentWalkFactor);
      }
      // No walk from the joint's state or one grammar edge away fits the gap (every such frame
      // lies too near the end of its take): any corpus frame may start the walk then, chosen
      // by the same cost, rather than SLERP. The result counts these joints.
      if (!walk.valid() && j != kRoot && model.isModelled(j)) {
        for (const ExemplarFrame& c :
             matcher.shortlist(j, startFrames(model, library, j, before, true))) {
          matcher.consider(j, c, walk);
        }
        if (walk.valid()) ++result.widenedJoints;
      }
    }
    // A joint the grammar leaves out (fingers, helper joints) that still moves follows the
    // corpus frames of its nearest ancestor's walk: the grammar has nothing better to offer.
    bool inherited = false;
    if (!walk.valid() && !wanted && !model.isModelled(j)) {
      for (int a = model.skeleton().joints[j].parent; a >= 0;
           a = model.skeleton().joints[a].parent) {
        if (chosen[a].valid()) {
          walk = chosen[a];
          walk.align = Quat::Identity();
          inherited = true;
          break;
        }
      }
    }
    chosen[j] = walk;
    if (inherited) ++result.inheritedJoints;
    if (!walk.valid()) {
      for (int f = gap.before + 1; f < gap.after; ++f) r[f] = before.slerp(gap.weight(f), after);
      ++result.interpolatedJoints;
      if (wanted) ++result.unmatchedJoints;
    } else {
      if (!inherited) ++result.exemplarJoints;
      const ExemplarTake& take = library.takes()[walk.take];
      const auto& source = take.rotations[j];
      const Quat s0 = walk.align * source[walk.frame];
      const Quat s1 = walk.align * sampleAt(source, walk.frame + walk.length);
      const Quat startOffset = before * s0.conjugate();
      const Quat endOffset = alignedTo(alignedTo(after, s1) * s1.conjugate(), startOffset);
      const double falloff =
          options.gainFalloffFrames > 0.0 ? 1.0 + gap.length() / options.gainFalloffFrames : 1.0;
      const double gain = (j == kRoot ? options.rootGain : options.detailGain) / falloff;
      const double yawGain =
          j == kRoot && options.rootYawGain >= 0.0 ? options.rootYawGain / falloff : gain;
      // The residual from the SLERP line to the bent walk, sign-continuous over the gap (it
      // starts at the identity at the known frame before), scaled by foldedPower: it never
      // jumps where it passes half a turn.
      Quat delta = Quat::Identity();
      for (int f = gap.before + 1; f < gap.after; ++f) {
        const double w = gap.weight(f);
        const Quat s = walk.align * sampleAt(source, walk.frame + w * walk.length);
        const Quat bent = (startOffset.slerp(w, endOffset) * s).normalized();
        const Quat line = before.slerp(w, after);
        delta = alignedTo((bent * line.conjugate()).normalized(), delta);
        if (gain >= 1.0 && yawGain == gain) {
          r[f] = bent;
        } else if (yawGain == gain) {
          r[f] = (foldedPower(delta, gain) * line).normalized();
        } else {
          // The root's residual split about the vertical: its turn (twist about y, the
          // heading) and the rest (swing: tilt, bounce), each with its own gain.
          Quat twist(delta.w(), 0.0, delta.y(), 0.0);
          twist = twist.norm() < 1e-12 ? Quat::Identity() : twist.normalized();
          const Quat swing = delta * twist.conjugate();
          r[f] = (foldedPower(swing, gain) * foldedPower(twist, yawGain) * line).normalized();
        }
      }
      const auto& states = take.states[j];
      if (model.isModelled(j)) {
        const int end = std::min(static_cast<int>(walk.frame + walk.length), take.frames - 1);
        for (int f = walk.frame + 1; f <= end; ++f)
          result.observedSteps += states[f] != states[f - 1];
      }
      const int parent = model.isModelled(j) ? model.influence().parentOf(j) : -1;
      if (parent >= 0 && chosen[parent].valid() && chosen[parent].take == walk.take &&
          chosen[parent].frame == walk.frame && chosen[parent].length == walk.length) {
        ++result.sameWalkAsParent;
      }
    }
    for (int f = gap.before + 1; f < gap.after; ++f) r[f] = alignedTo(r[f], r[f - 1]);
    if (j != kRoot && motion.hasTranslation(j)) {
      auto t = motion.translations(j);
      for (int f = gap.before + 1; f < gap.after; ++f) {
        t[f] = t[gap.before] + gap.weight(f) * (t[gap.after] - t[gap.before]);
      }
    }
  }

  if (motion.hasTranslation(kRoot)) {
    auto t = motion.translations(kRoot);
    const Vec p0 = t[gap.before];
    const Vec p1 = t[gap.after];
    const Walk& walk = chosen[kRoot];
    for (int f = gap.before + 1; f < gap.after; ++f) {
      const double w = gap.weight(f);
      Vec p = p0 + w * (p1 - p0);
      const double falloff =
          options.gainFalloffFrames > 0.0 ? 1.0 + gap.length() / options.gainFalloffFrames : 1.0;
      if (walk.valid() && options.rootTravelGain != 0.0) {
        const auto& path = library.takes()[walk.take].root;
        const Vec origin = path[walk.frame];
        const Vec travel = walk.align * (sampleAt(path, walk.frame + w * walk.length) - origin);
        const Vec whole = walk.align * (sampleAt(path, walk.frame + walk.length) - origin);
        p += options.rootTravelGain / falloff * (travel - w * whole);
      }
      t[f] = p;
    }
  }
  applyContinuousSeams(motion, gap, options.seams);
  if (options.footLock.enabled) {
    lockPlantedFeet(model.skeleton(), motion, gap, options.footLock);
  } else if (options.plantTolerance > 0.0) {
    pinPlantedFeet(model.skeleton(), motion, gap,
                   options.plantTolerance * model.skeleton().restHeight());
  }
  return result;
}

}  // namespace chaoreo
