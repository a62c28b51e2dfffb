// chaoreo-cli eval-inbetween --train FILES... --test FILES... [--lengths 5,15,30,45] [--fps 30]
// [--source-fps F] [search and training options] [--json]: the LaFAN1 in-betweening protocol
// (docs/search.md) on any one-skeleton corpus: trains a grammar on the training clips and scores
// zero-velocity, interpolation (SLERP) and Chaoreo's search with L2Q, L2P and NPSS.

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "app/cli/search_options.h"
#include "core/grammar/corpus.h"
#include "core/grammar/training_job.h"
#include "core/inbetween/baseline_fill.h"
#include "core/inbetween/inbetween_evaluation.h"
#include "core/inbetween/resample_clip.h"
#include "core/inbetween/state_path_fill.h"
#include "core/io/bvh_import.h"
#include "core/io/output_budget.h"
#include "core/search/body_state_search.h"

namespace chaoreo::cli {

namespace {

struct EvalArgs {
  std::vector<std::string> train;
  std::vector<std::string> test;
  std::vector<int> lengths{5, 15, 30, 45};
  double fps = 30.0;
  double sourceFps = 0.0;
  SearchOptions search;
  std::string root = "hermite";
  bool freeLength = false;
  double plantTolerance = PathFillOptions{}.plantTolerance;
  int smoothingPasses = PathFillOptions{}.smoothingPasses;
  TrainingOptions training;
  bool json = false;
  PositionOption positions;
};

std::vector<Clip> loadAt(const std::vector<std::string>& files, const EvalArgs& args) {
  std::vector<Clip> clips;
  for (const std::string& path : files) {
    Clip clip = loadBvh(path, {.positionConvention = args.positions.convention()});
    clips.push_back(resampleClip(clip, args.fps, args.sourceFps > 0.0 ? 1.0 / args.sourceFps : 0.0));
  }
  return clips;
}

void run(EvalArgs& args) {
  const std::vector<Clip> training = loadAt(args.train, args);
  const std::vector<Clip> test = loadAt(args.test, args);
  const Corpus corpus(training);
  const TrainingResult trained = TrainingJob{&corpus, args.training, {}}.run();
  const GrammarModel& model = trained.model;
  for (const Clip& clip : test) {
    if (const auto difference = firstDifference(clip.skeleton, model.skeleton())) {
      throw std::runtime_error(
          fmt::format("{}: the skeleton differs from the training clips': {}", clip.sourcePath, *difference));
    }
  }

  if (!args.freeLength && !args.lengths.empty()) {
    const int longest = *std::max_element(args.lengths.begin(), args.lengths.end());
    checkExactSearchSize(model, longest + 1, fmt::format("--lengths {}", longest));
  }
  PathFillOptions fillOptions;
  fillOptions.root = args.root == "linear" ? RootPath::Linear : RootPath::Hermite;
  fillOptions.plantTolerance = args.plantTolerance;
  fillOptions.smoothingPasses = args.smoothingPasses;
  long expansions = 0;
  int peakNodes = 0;
  const auto chaoreoFill = [&](Motion& motion, const Gap& gap) {
    const Skeleton& skeleton = model.skeleton();
    BodyStateSearch search{.model = &model,
                           .start = model.snapPosture(motion.posture(skeleton, gap.before)),
                           .goal = model.snapPosture(motion.posture(skeleton, gap.after)),
                           .settings = args.search.resolved()};
    // The model was trained at the evaluation's rate: one step per frame, target included.
    if (!args.freeLength) search.settings.exactSteps = gap.length() + 1;
    const SearchResult result = search.run();
    expansions += result.expansions;
    peakNodes = std::max(peakNodes, result.peakNodes);
    fillGapFromStatePath(model, result.path, motion, gap, fillOptions);
    return result.reachedGoal;
  };
  InbetweenEvaluation evaluation{.training = &training, .test = &test};
  evaluation.settings.lengths = args.lengths;
  evaluation.methods = {
      {"zero-velocity", [](Motion& m, const Gap& g) { fillZeroVelocity(m, g); return true; }},
      {"interpolation", [](Motion& m, const Gap& g) { fillInterpolation(m, g); return true; }},
      {"chaoreo", chaoreoFill}};
  const std::vector<EvaluationRow> rows = evaluation.run();

  if (args.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows) {
      out.push_back({{"method", r.method},
                     {"length", r.length},
                     {"l2q", r.scores.l2q},
                     {"l2p", r.scores.l2p},
                     {"npss", r.scores.npss},
                     {"windows", r.windows},
                     {"complete", r.complete},
                     {"ms_per_window", r.windows > 0 ? r.milliseconds / r.windows : 0.0}});
    }
    std::cout << nlohmann::json{{"fps", args.fps},
                                {"train", args.train},
                                {"test", args.test},
                                {"training_seconds", trained.seconds},
                                {"modelled_joints", model.mask().modelledCount()},
                                {"strategy", args.search.strategy},
                                {"search_expansions", expansions},
                                {"search_peak_nodes", peakNodes},
                                {"rows", out}}
                     .dump(2)
              << "\n";
    return;
  }
  fmt::print("LaFAN1 protocol at {} fps: {} test windows; grammar trained in {:.2f} s\n", args.fps,
             rows.empty() ? 0 : rows.front().windows, trained.seconds);
  fmt::print("{:<14} {:>4} {:>8} {:>8} {:>8} {:>10} {:>12}\n", "method", "n", "L2Q", "L2P", "NPSS",
             "complete", "ms/window");
  for (const auto& r : rows) {
    fmt::print("{:<14} {:>4} {:>8.3f} {:>8.3f} {:>8.4f} {:>5}/{:<4} {:>12.2f}\n", r.method, r.length,
               r.scores.l2q, r.scores.l2p, r.scores.npss, r.complete, r.windows,
               r.windows > 0 ? r.milliseconds / r.windows : 0.0);
  }
}

}  // namespace

void addEvalInbetweenCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval-inbetween", "Score zero-velocity, SLERP and Chaoreo in-betweening (LaFAN1 protocol)");
  cmd->add_option("--train", args->train, "Training BVH clips (one skeleton)")->required();
  cmd->add_option("--test", args->test, "Test BVH clips (the same skeleton)")->required();
  cmd->add_option("--lengths", args->lengths, "Transition lengths in frames")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(1, kMaxInbetweenFrames));
  cmd->add_option("--fps", args->fps, "Rate to resample every clip to")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--source-fps", args->sourceFps,
                  "True capture rate of the files when their Frame Time is wrong (0 = trust it)")
      ->capture_default_str();
  args->search.addTo(*cmd, "per search");
  cmd->add_option("--root", args->root, "Root translation across the gap: hermite|linear")
      ->check(CLI::IsMember({"hermite", "linear"}))
      ->capture_default_str();
  cmd->add_option("--plant-tolerance", args->plantTolerance,
                  "Pin feet planted at both ends within this fraction of body height (0 = off)")
      ->capture_default_str();
  cmd->add_option("--smoothing-passes", args->smoothingPasses,
                  "Passes of the [1/4, 1/2, 1/4] filter over the path's key rotations")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--free-length", args->freeLength,
                "Let the search choose the path length (default: exactly the gap's frames)");
  cmd->add_option("--error-deg", args->training.vocabulary.errorBoundDeg,
                  "Vocabulary error bound for training, degrees")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
