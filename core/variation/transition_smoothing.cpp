#include "core/variation/transition_smoothing.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "core/inbetween/baseline_fill.h"
#include "core/inbetween/gap.h"
#include "core/search/body_state_search.h"
#include "core/variation/variation_generation.h"

namespace chaoreo {

namespace {

// The floor velocity of the root at a seam t, per frame: the mean of the nearest step into it
// and the nearest step out of it that stay inside one run. A step that ends on a cut (t, or
// another chosen transition in `cuts`) is skipped: it is a jump between runs, and after an
// earlier insert it also carries that insert's shift, which measured as speed would send the
// dancer off at many times its pace when two seams are a frame apart.
Eigen::Vector3d seamFloorVelocity(const Motion& motion, int t, std::span<const int> cuts) {
  constexpr int kReach = 4;  // frames looked at on each side for a step inside one run
  const auto root = motion.translations(0);
  const int frames = motion.frameCount();
  const auto isCut = [&](int f) {
    return f == t || std::binary_search(cuts.begin(), cuts.end(), f);
  };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int f = t - 1; f >= std::max(1, t - kReach); --f) {  // step f-1 -> f, before the seam
    if (isCut(f)) continue;
    sum += root[f] - root[f - 1];
    ++count;
    break;
  }
  for (int f = t + 1; f < std::min(frames, t + 1 + kReach); ++f) {  // step f-1 -> f, after it
    if (isCut(f)) break;  // the run after t ends here: what follows is another run
    sum += root[f] - root[f - 1];
    ++count;
    break;
  }
  if (count == 0) return Eigen::Vector3d::Zero();
  Eigen::Vector3d v = sum / count;
  v.y() = 0.0;
  return v;
}

// A seam's velocity is read from the context frame beyond each known frame of a fill (the one
// before gap.before, the one after gap.after). Across a cut that frame belongs to another run,
// and its jump is no velocity of the dancer's: matched at the seam, a 0.4-unit jump of the
// root made the fill's last frames dash (and the root-step lengthening, seeing that dash, took
// a 51-frame fill to 995 frames, over 24 other transitions). There the context frame is
// replaced by the known frame moved on by the run's own step on its other side, read in
// `played`, or held (no velocity) when that step is a cut too. `playedAfter` is gap.after's
// frame in `played` (they differ in insert mode); isCut(f): the step into played frame f is a
// cut.
template <typename IsCut>
void keepContextInRuns(Motion& motion, const Motion& played, const Gap& gap, int playedAfter,
                       const IsCut& isCut) {
  const int playedFrames = played.frameCount();
  // Sets motion frame `to` to motion frame `from` moved by played's step `stepFrom` ->
  // `stepTo` (nothing: a hold, when `hold`).
  const auto extrapolate = [&](int to, int from, int stepFrom, int stepTo, bool hold) {
    for (int j = 0; j < motion.jointCount(); ++j) {
      const auto pr = played.rotations(j);
      auto r = motion.rotations(j);
      const Eigen::Quaterniond step =
          hold ? Eigen::Quaterniond::Identity() : pr[stepTo] * pr[stepFrom].conjugate();
      r[to] = (step * r[from]).normalized();
      if (!motion.hasTranslation(j)) continue;
      const auto pt = played.translations(j);
      auto t = motion.translations(j);
      t[to] =
          t[from] + (hold ? Eigen::Vector3d::Zero() : Eigen::Vector3d(pt[stepTo] - pt[stepFrom]));
    }
  };
  const int b = gap.before;
  if (b >= 1 && isCut(b)) {  // frame b-1 lies in the run before b's
    const bool hold = b + 1 >= playedFrames || isCut(b + 1);
    extrapolate(b - 1, b, hold ? b : b + 1, b, hold);  // b-1 = b moved back by b -> b+1
  }
  const int a = gap.after;
  if (a + 1 < motion.frameCount() && playedAfter + 1 < playedFrames && isCut(playedAfter + 1)) {
    const bool hold = playedAfter < 1 || isCut(playedAfter);
    extrapolate(a + 1, a, hold ? playedAfter : playedAfter - 1, playedAfter, hold);
  }
}

}  // namespace

std::string_view fillMethodName(FillMethod method) {
  return method == FillMethod::Exemplar ? "exemplar" : "state-path";
}

std::optional<FillMethod> fillMethodFromName(std::string_view name) {
  if (name == "exemplar") return FillMethod::Exemplar;
  if (name == "state-path") return FillMethod::StatePath;
  return std::nullopt;
}

BridgeUse countBridgeUse(const GrammarModel& model, std::span<const std::vector<int>> path) {
  BridgeUse use;
  for (std::size_t s = 1; s < path.size(); ++s) {
    bool bridged = false;
    for (int j = 0; j < model.jointCount() && j < static_cast<int>(path[s].size()); ++j) {
      const int from = path[s - 1][j];
      const int to = path[s][j];
      if (from == to || from == kUnmodelledState || to == kUnmodelledState) continue;
      if (model.graph(j).count(from, to) == 0) bridged = true;
    }
    ++(bridged ? use.bridgedSteps : use.observedSteps);
  }
  return use;
}

TransitionSmoothingResult TransitionSmoothingJob::run() const {
  if (!model || !played) throw std::invalid_argument("smoothing needs a model and a clip");
  const Skeleton& skeleton = played->skeleton;
  if (model->jointCount() != skeleton.jointCount()) {
    throw std::invalid_argument(fmt::format("the model has {} joints, the clip {}",
                                            model->jointCount(), skeleton.jointCount()));
  }
  if (auto problem = options.length.validate()) throw std::invalid_argument(*problem);
  const bool exemplar = options.method == FillMethod::Exemplar;
  if (exemplar && (!options.exemplars || options.exemplars->empty())) {
    throw std::invalid_argument("the exemplar fill needs the clips the grammar was trained on");
  }
  const int frames = played->motion.frameCount();
  const int t = transitionIndex;
  if (t < 1 || t >= frames) {
    throw std::invalid_argument(
        fmt::format("transition at frame {} leaves no frames to fill", transitionIndex));
  }
  if (options.mode == SmoothingMode::KeepLength &&
      (t < std::max(1, earliestFrame) || t > latestFrame)) {
    throw std::invalid_argument(
        fmt::format("transition at frame {} lies inside an earlier fill", transitionIndex));
  }
  const auto search = [&](const Motion& motion, int before, int after, int exactSteps) {
    progress.check();
    BodyStateSearch bodySearch;
    bodySearch.model = model;
    bodySearch.start = model->snapPosture(motion.posture(skeleton, before));
    bodySearch.goal = model->snapPosture(motion.posture(skeleton, after));
    bodySearch.settings = options.search;
    bodySearch.settings.exactSteps = exactSteps;
    bodySearch.progress = progress;
    SearchResult result = bodySearch.run();
    progress.check();
    return result;
  };

  TransitionSmoothingResult out;
  SearchResult naturalSearch;
  const bool natural = options.length.unit == FillLength::Unit::Natural;
  if (natural) {
    naturalSearch = search(played->motion, t - 1, t, 0);
    out.naturalFrames = naturalSearch.naturalFrames();
  }
  int length = options.length.framesFor(played->motion.frameTime(), out.naturalFrames);
  if (length > kMaxFillFrames) {
    throw std::invalid_argument(
        fmt::format("a fill of {} ({} frames) is over the limit of {} frames",
                    options.length.describe(), length, kMaxFillFrames));
  }

  // One fill of `frames` frames: the window (or the insertion), the search, the motion.
  // `worstStep` is the largest frame-to-frame root step from the known frame before the fill
  // to the known frame after it.
  const auto attempt = [&](int fillFrames, double& worstStep) {
    TransitionSmoothingResult attemptOut;
    attemptOut.naturalFrames = out.naturalFrames;
    Motion motion;
    Gap gap;
    ProjectFill& fill = attemptOut.fill;
    fill.transitionIndex = t;
    if (options.mode == SmoothingMode::KeepLength) {
      // One known frame stays on each side: the window lies in [lo, hi).
      const int lo = std::max(1, earliestFrame);
      const int hi = std::min(frames - 1, latestFrame);
      if (hi - lo < 1) {
        throw std::invalid_argument(
            fmt::format("transition at frame {} leaves no frames to fill", transitionIndex));
      }
      int begin = std::max(lo, t - fillFrames / 2);
      int end = begin + fillFrames;
      if (end > hi) {
        end = hi;
        begin = std::max(lo, end - fillFrames);
      }
      motion = played->motion;
      gap = {.before = begin - 1, .after = end};
      fill.begin = begin;
      fill.end = end;
    } else {
      // The fill goes between frames t-1 and t; what follows moves on by `fillFrames` steps.
      motion = Motion(skeleton, frames + fillFrames, played->motion.frameTime());
      const bool rootMoves = played->motion.hasTranslation(0);
      if (options.carryFloor && rootMoves) {
        fill.shift = seamFloorVelocity(played->motion, t, cuts) * static_cast<double>(fillFrames);
      }
      for (int f = 0; f < frames; ++f) {
        Posture posture = played->motion.posture(skeleton, f);
        if (f >= t && rootMoves) posture.translations[0] += fill.shift;
        motion.setPosture(f < t ? f : f + fillFrames, posture);
      }
      gap = {.before = t - 1, .after = t + fillFrames};
      fill.begin = t;
      fill.end = t;
    }
    const bool keep = options.mode == SmoothingMode::KeepLength;
    keepContextInRuns(motion, played->motion, gap, keep ? gap.after : t, [&](int f) {
      if (f == t) return true;
      // Keep-length: the fills that bound the window joined their known frames smoothly.
      if (keep && (f <= earliestFrame || f >= latestFrame)) return false;
      return std::binary_search(cuts.begin(), cuts.end(), f);
    });

    if (exemplar) {
      // Observed walks need no path: the natural-length search (if any) is what was searched.
      attemptOut.search = naturalSearch;
      attemptOut.searched = natural;
      const auto started = std::chrono::steady_clock::now();
      const ExemplarFillResult made =
          fillGapFromExemplars(*model, *options.exemplars, motion, gap, options.exemplarFill);
      progress.check();
      fill.method = "exemplar";
      // Every step of a walk is an observed transition; joints without a fitting walk are
      // SLERPed (made.unmatchedJoints), never bridged.
      fill.observedSteps = static_cast<int>(made.observedSteps);
      fill.bridgedSteps = static_cast<int>(made.bridgeSteps);
      fill.reachedGoal = made.unmatchedJoints == 0;
      fill.cost = naturalSearch.cost;
      fill.expansions = naturalSearch.expansions;
      fill.milliseconds =
          naturalSearch.milliseconds +
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
              .count();
      attemptOut.exemplar = made;
    } else {
      attemptOut.search = search(motion, gap.before, gap.after, gap.length() + 1);
      attemptOut.searched = true;
      if (attemptOut.naturalFrames == 0)
        attemptOut.naturalFrames = attemptOut.search.naturalFrames();
      if (attemptOut.search.path.size() < 2) {
        // No path at all (a joint whose graph cannot reach its goal, a model without
        // bridges): the seam is still filled, by interpolation, and the fill says so.
        fillInterpolation(motion, gap);
        fill.method = "interpolation";
      } else {
        fillGapFromStatePath(*model, attemptOut.search.path, motion, gap, options.pathFill);
        fill.method = "search";
        const BridgeUse use = countBridgeUse(*model, attemptOut.search.path);
        fill.observedSteps = use.observedSteps;
        fill.bridgedSteps = use.bridgedSteps;
      }
      fill.reachedGoal = attemptOut.search.reachedGoal;
      fill.cost = attemptOut.search.cost;
      fill.expansions = attemptOut.search.expansions;
      fill.milliseconds = attemptOut.search.milliseconds;
    }
    for (int f = gap.before + 1; f < gap.after; ++f) {
      Posture posture = motion.posture(skeleton, f);
      fill.rotations.push_back(std::move(posture.rotations));
      fill.translations.push_back(std::move(posture.translations));
    }
    worstStep = 0.0;
    if (motion.hasTranslation(0)) {
      const auto root = motion.translations(0);
      for (int f = gap.before + 1; f <= gap.after; ++f)
        worstStep = std::max(worstStep, (root[f] - root[f - 1]).norm());
    }
    return attemptOut;
  };

  double worstStep = 0.0;
  out = attempt(length, worstStep);
  // A natural fill takes as long as the dancer needs: when its root would move faster than
  // the dancer ever does (a cut from standing to crouching), it is lengthened in proportion
  // and made again (at most twice), to at most twice the length the fill-length rule gave: a
  // fill is the seam's transition, and a window much longer would swallow the dance around
  // it. A longer attempt is kept only when it steps less.
  const int longest = std::min(kMaxFillFrames, 2 * length);
  for (int tries = 0; natural && options.rootStepLimit > 0.0 && tries < 2; ++tries) {
    if (worstStep <= options.rootStepLimit) break;
    const int longer =
        std::min(longest, std::max(length + 1, static_cast<int>(std::ceil(length * 1.1 * worstStep /
                                                                          options.rootStepLimit))));
    if (longer <= length) break;
    length = longer;
    double step = 0.0;
    TransitionSmoothingResult next = attempt(length, step);
    if (step < worstStep) {
      out = std::move(next);
      worstStep = step;
    }
  }
  return out;
}

double largestRootStep(const Motion& motion) {
  if (motion.jointCount() == 0 || !motion.hasTranslation(0)) return 0.0;
  const auto root = motion.translations(0);
  double largest = 0.0;
  for (std::size_t f = 1; f < root.size(); ++f)
    largest = std::max(largest, (root[f] - root[f - 1]).norm());
  return largest;
}

std::vector<SmoothedTransition> smoothTransitions(
    const GrammarModel& model, const Clip& played, std::vector<int> transitions,
    const SmoothingOptions& options, std::span<const std::pair<int, FillLength>> lengths,
    const Progress& progress, std::span<const ProjectFill> accepted,
    std::span<const int> otherCuts) {
  std::sort(transitions.begin(), transitions.end());
  transitions.erase(std::unique(transitions.begin(), transitions.end()), transitions.end());
  const std::map<int, FillLength> lengthOf(lengths.begin(), lengths.end());
  Clip working = played;
  std::vector<SmoothedTransition> out;
  int earliest = 0;       // the end of the last keep-length fill
  int coveringFill = -1;  // its transition
  // Insert mode: `working` is `played` with the inserts made so far spliced in, so that the
  // next fill's context frames are what plays (an earlier fill and its shift, not a cut across
  // them: seams a frame apart otherwise read the jump as the dancer's speed). `inserted`
  // frames come before the current transition; `cuts` are the transitions in `working`.
  std::vector<ProjectFill> inserts;
  int inserted = 0;
  std::vector<int> cuts = transitions;
  cuts.insert(cuts.end(), otherCuts.begin(), otherCuts.end());
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    const int t = transitions[i];
    progress.check();
    progress.report(static_cast<double>(i) / static_cast<double>(transitions.size()),
                    fmt::format("transition {}", t));
    SmoothedTransition entry{
        .transitionIndex = t, .result = std::nullopt, .problem = {}, .coveredBy = -1};
    if (options.mode == SmoothingMode::KeepLength && t < earliest) {
      entry.problem = fmt::format("inside the fill of frame {}", coveringFill);
      entry.coveredBy = coveringFill;
      out.push_back(std::move(entry));
      continue;
    }
    // Accepted fills around t bound the window.
    int acceptedBefore = 0;
    int acceptedAfter = std::numeric_limits<int>::max();
    for (const ProjectFill& f : accepted) {
      if (f.inserts()) continue;
      if (f.end <= t) acceptedBefore = std::max(acceptedBefore, f.end);
      if (f.begin >= t) acceptedAfter = std::min(acceptedAfter, f.begin);
      if (f.begin < t && t < f.end) {
        entry.problem = fmt::format("inside the accepted fill of frame {}", f.transitionIndex);
      }
    }
    if (!entry.problem.empty()) {
      out.push_back(std::move(entry));
      continue;
    }
    TransitionSmoothingJob job;
    job.model = &model;
    job.played = &working;
    job.transitionIndex = t + inserted;
    job.options = options;
    if (auto it = lengthOf.find(t); it != lengthOf.end()) job.options.length = it->second;
    job.earliestFrame = std::max(earliest, acceptedBefore);
    job.latestFrame = acceptedAfter;
    job.cuts = cuts;
    job.progress = progress;
    try {
      TransitionSmoothingResult result = job.run();
      ProjectFill& fill = result.fill;
      if (fill.inserts()) {
        // Back to the unfilled order's frames, which spliceFills and the project use.
        fill.transitionIndex = fill.begin = fill.end = t;
        const int at = t + inserted;
        for (int& c : cuts) c += c >= at ? fill.frameCount() : 0;
        inserted += fill.frameCount();
        inserts.push_back(fill);
        working = spliceFills(played, inserts);
      } else {
        for (int f = fill.begin; f < fill.end; ++f) {
          working.motion.setPosture(
              f, Posture{fill.rotations[f - fill.begin], fill.translations[f - fill.begin]});
        }
        earliest = fill.end;
        coveringFill = t;
      }
      entry.result = std::move(result);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& error) {
      entry.problem = error.what();
    }
    out.push_back(std::move(entry));
  }
  progress.report(1.0, "done");
  return out;
}

}  // namespace chaoreo
