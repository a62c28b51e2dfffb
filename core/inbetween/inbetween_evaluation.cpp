#include "core/inbetween/inbetween_evaluation.h"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "core/inbetween/global_motion.h"

namespace chaoreo {

namespace {

std::vector<EvaluationWindow> windowsOf(const std::vector<Clip>& clips, const WindowSettings& s,
                                        int joints) {
  std::vector<EvaluationWindow> windows;
  for (const Clip& clip : clips) {
    if (clip.skeleton.jointCount() != joints) {
      throw std::invalid_argument(
          fmt::format("in-betweening evaluation: {} has {} joints, the first clip {}", clip.name,
                      clip.skeleton.jointCount(), joints));
    }
    auto more = extractWindows(clip, s);
    windows.insert(windows.end(), std::make_move_iterator(more.begin()),
                   std::make_move_iterator(more.end()));
  }
  return windows;
}

}  // namespace

std::vector<EvaluationRow> InbetweenEvaluation::run() const {
  if (training == nullptr || test == nullptr || training->empty() || test->empty()) {
    throw std::invalid_argument("in-betweening evaluation: no training or no test clips");
  }
  const Skeleton& skeleton = training->front().skeleton;
  const int joints = skeleton.jointCount();
  const auto trainingWindows = windowsOf(*training, settings.statistics, joints);
  const auto testWindows = windowsOf(*test, settings.test, joints);
  if (trainingWindows.empty() || testWindows.empty()) {
    throw std::invalid_argument(fmt::format(
        "in-betweening evaluation: the clips are too short for a window ({} training, {} test "
        "windows)",
        trainingWindows.size(), testWindows.size()));
  }
  const int context = settings.test.contextFrames;
  for (int n : settings.lengths) {
    // The target and one frame after it (the truth's step past the seam) must fit.
    if (n < 1 || context < 2 || context + n + 2 > settings.test.length) {
      throw std::invalid_argument(fmt::format(
          "in-betweening evaluation: a transition of {} frames does not fit a {}-frame window "
          "with {} context frames (context, gap, target and one frame after it)",
          n, settings.test.length, context));
    }
  }

  std::vector<GlobalMotion> trainingGlobals;
  trainingGlobals.reserve(trainingWindows.size());
  for (const auto& w : trainingWindows) {
    trainingGlobals.push_back(globalMotion(skeleton, w.motion, 0, w.motion.frameCount()));
  }
  const PositionStatistics statistics = positionStatistics(trainingGlobals);
  const NearestPostureIndex nearest(*training);
  const double fps = 1.0 / testWindows.front().motion.frameTime();

  std::vector<EvaluationRow> rows;
  const double total = static_cast<double>(settings.lengths.size() * methods.size());
  int done = 0;
  for (int n : settings.lengths) {
    const Gap gap{.before = context - 1, .after = context + n};
    std::vector<GlobalMotion> truths;
    std::vector<GlobalMotion> truthWindows;  // frames 0 .. target + 1, for the dancer metrics
    truths.reserve(testWindows.size());
    for (const auto& w : testWindows) {
      truths.push_back(globalMotion(skeleton, w.motion, context, context + n));
      truthWindows.push_back(globalMotion(skeleton, w.motion, 0, gap.after + 2));
    }
    for (const InbetweenMethod& method : methods) {
      progress.check();
      progress.report(done++ / total, fmt::format("{} at {} frames", method.name, n));
      EvaluationRow row;
      row.method = method.name;
      row.length = n;
      InbetweenScoreAccumulator scores(statistics);
      DancerMetricAccumulator dancer(skeleton, fps, &nearest, settings.dancer);
      for (std::size_t i = 0; i < testWindows.size(); ++i) {
        // Only the context and the target are shown to the method.
        Clip holder;
        holder.skeleton = skeleton;
        holder.motion = testWindows[i].motion;
        Motion visible = sliceClip(holder, 0, gap.after + 1).motion;
        const auto began = std::chrono::steady_clock::now();
        const bool complete = method.fill(visible, gap);
        row.milliseconds +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began)
                .count();
        if (complete) ++row.complete;
        if (observe) observe(static_cast<int>(i), n, method.name, visible, testWindows[i].motion);
        scores.add(globalMotion(skeleton, visible, context, context + n), truths[i]);
        dancer.add(globalMotion(skeleton, visible, 0, gap.after + 1), truthWindows[i], visible,
                   testWindows[i].motion, gap);
        ++row.windows;
      }
      row.scores = scores.scores();
      row.dancer = dancer.predicted();
      row.truthDancer = dancer.truth();
      rows.push_back(std::move(row));
    }
  }
  progress.report(1.0, "done");
  return rows;
}

}  // namespace chaoreo
