// chaoreo-cli eval-inbetween --train FILES... --test FILES... [--lengths 5,15,30,45] [--fps 30]
// [--source-fps F] [search and training options] [--json]: the LaFAN1 in-betweening protocol
// (docs/search.md) on any one-skeleton corpus: trains a grammar on the training clips and scores
// zero-velocity, interpolation (SLERP) and Chaoreo's search with L2Q, L2P and NPSS.

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "app/cli/fill_options.h"
#include "app/cli/search_options.h"
#include "core/grammar/corpus.h"
#include "core/grammar/training_job.h"
#include "core/inbetween/baseline_fill.h"
#include "core/inbetween/continuous_seams.h"
#include "core/inbetween/exemplar_fill.h"
#include "core/inbetween/inbetween_evaluation.h"
#include "core/inbetween/resample_clip.h"
#include "core/inbetween/state_path_fill.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_writer.h"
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
  FillOptions fill;
  std::vector<std::string> methods{"zero-velocity", "interpolation", "interpolation+seams",
                                   "chaoreo", "chaoreo-state-path"};
  bool json = false;
  PositionOption positions;
  int writeWindow = -1;  // --write-window: BVH of this test window's fills, for figures
  std::string writeDir = ".";
};

std::vector<Clip> loadAt(const std::vector<std::string>& files, const EvalArgs& args) {
  std::vector<Clip> clips;
  for (const std::string& path : files) {
    Clip clip = loadBvh(path, {.positionConvention = args.positions.convention()});
    clips.push_back(
        resampleClip(clip, args.fps, args.sourceFps > 0.0 ? 1.0 / args.sourceFps : 0.0));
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
      throw std::runtime_error(fmt::format("{}: the skeleton differs from the training clips': {}",
                                           clip.sourcePath, *difference));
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
  // The default fill: observed corpus walks per joint (exemplar_fill.h).
  const ExemplarLibrary library(model, training);
  ExemplarFillOptions exemplarOptions = args.fill.exemplar;
  exemplarOptions.plantTolerance = args.plantTolerance;
  ExemplarFillResult madeOf;  // summed over every chaoreo fill: what the fills were made of
  const auto exemplarFill = [&](Motion& motion, const Gap& gap) {
    const ExemplarFillResult made =
        fillGapFromExemplars(model, library, motion, gap, exemplarOptions);
    madeOf.exemplarJoints += made.exemplarJoints;
    madeOf.inheritedJoints += made.inheritedJoints;
    madeOf.interpolatedJoints += made.interpolatedJoints;
    madeOf.unmatchedJoints += made.unmatchedJoints;
    madeOf.widenedJoints += made.widenedJoints;
    madeOf.sameWalkAsParent += made.sameWalkAsParent;
    madeOf.observedSteps += made.observedSteps;
    madeOf.bridgeSteps += made.bridgeSteps;
    return made.unmatchedJoints == 0;
  };
  const SeamOptions seams = args.fill.exemplar.seams;
  const std::map<std::string, InbetweenMethod> available{
      {"zero-velocity",
       {"zero-velocity",
        [](Motion& m, const Gap& g) {
          fillZeroVelocity(m, g);
          return true;
        }}},
      {"interpolation",
       {"interpolation",
        [](Motion& m, const Gap& g) {
          fillInterpolation(m, g);
          return true;
        }}},
      {"interpolation+seams",
       {"interpolation+seams",
        [seams](Motion& m, const Gap& g) {
          fillInterpolation(m, g);
          applyContinuousSeams(m, g, seams);
          return true;
        }}},
      {"chaoreo", {"chaoreo", exemplarFill}},
      {"chaoreo-state-path", {"chaoreo-state-path", chaoreoFill}}};
  InbetweenEvaluation evaluation{.training = &training, .test = &test};
  evaluation.settings.lengths = args.lengths;
  for (const std::string& name : args.methods) evaluation.methods.push_back(available.at(name));
  if (args.writeWindow >= 0) {
    evaluation.observe = [&](int window, int length, const std::string& method,
                             const Motion& filled, const Motion& truth) {
      if (window != args.writeWindow) return;
      Clip clip;
      clip.name = method;
      clip.skeleton = model.skeleton();
      clip.motion = filled;
      saveBvh(fmt::format("{}/{}_{}.bvh", args.writeDir, method, length), clip);
      clip.motion = truth;
      saveBvh(fmt::format("{}/truth_{}.bvh", args.writeDir, length), clip);
    };
  }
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
                     {"ms_per_window", r.windows > 0 ? r.milliseconds / r.windows : 0.0},
                     {"foot_skate", r.dancer.footSkate},
                     {"seam_velocity_jump", r.dancer.seamVelocityJump},
                     {"jerk", r.dancer.jerk},
                     {"nearest_training_deg", r.dancer.nearestTrainingDeg},
                     {"truth",
                      {{"foot_skate", r.truthDancer.footSkate},
                       {"seam_velocity_jump", r.truthDancer.seamVelocityJump},
                       {"jerk", r.truthDancer.jerk},
                       {"nearest_training_deg", r.truthDancer.nearestTrainingDeg}}},
                     {"planted_foot_frames", r.dancer.plantedFootFrames}});
    }
    std::cout << nlohmann::json{{"fps", args.fps},
                                {"train", args.train},
                                {"test", args.test},
                                {"training_seconds", trained.seconds},
                                {"modelled_joints", model.mask().modelledCount()},
                                {"strategy", args.search.strategy},
                                {"search_expansions", expansions},
                                {"search_peak_nodes", peakNodes},
                                {"chaoreo_fill",
                                 {{"exemplar_joints", madeOf.exemplarJoints},
                                  {"inherited_joints", madeOf.inheritedJoints},
                                  {"interpolated_joints", madeOf.interpolatedJoints},
                                  {"unmatched_joints", madeOf.unmatchedJoints},
                                  {"widened_joints", madeOf.widenedJoints},
                                  {"same_walk_as_parent", madeOf.sameWalkAsParent},
                                  {"observed_steps", madeOf.observedSteps},
                                  {"bridge_steps", madeOf.bridgeSteps}}},
                                {"rows", out}}
                     .dump(2)
              << "\n";
    return;
  }
  fmt::print("LaFAN1 protocol at {} fps: {} test windows; grammar trained in {:.2f} s\n", args.fps,
             rows.empty() ? 0 : rows.front().windows, trained.seconds);
  fmt::print("{:<20} {:>4} {:>8} {:>8} {:>8} {:>10} {:>10} {:>7} {:>7} {:>8} {:>6}\n", "method",
             "n", "L2Q", "L2P", "NPSS", "complete", "ms/window", "skate", "seam", "jerk", "NN°");
  const auto dancerColumns = [](const DancerScores& d) {
    return fmt::format("{:>7.3f} {:>7.3f} {:>8.1f} {:>6.2f}", d.footSkate, d.seamVelocityJump,
                       d.jerk, d.nearestTrainingDeg);
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    fmt::print("{:<20} {:>4} {:>8.3f} {:>8.3f} {:>8.4f} {:>5}/{:<4} {:>10.2f} {}\n", r.method,
               r.length, r.scores.l2q, r.scores.l2p, r.scores.npss, r.complete, r.windows,
               r.windows > 0 ? r.milliseconds / r.windows : 0.0, dancerColumns(r.dancer));
    // After each length's methods, the ground truth's own figures on the same frames.
    if (i + 1 == rows.size() || rows[i + 1].length != r.length) {
      fmt::print("{:<20} {:>4} {:>8} {:>8} {:>8} {:>10} {:>10} {}\n", "(ground truth)", r.length,
                 "", "", "", "", "", dancerColumns(r.truthDancer));
    }
  }
  fmt::print(
      "skate: ankle speed while planted in the truth, body heights/s; seam: velocity jump at the "
      "two seams, heights/s; jerk: heights/s^3; NN°: RMS joint angle to the nearest training "
      "posture (docs/search.md)\n");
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
  args->fill.addTo(*cmd);
  cmd->add_option("--methods", args->methods, "Rows to score, in order")
      ->delimiter(',')
      ->check(CLI::IsMember({"zero-velocity", "interpolation", "interpolation+seams", "chaoreo",
                             "chaoreo-state-path"}))
      ->capture_default_str();
  cmd->add_option("--write-window", args->writeWindow,
                  "Write this test window's fills as BVH (METHOD_N.bvh, truth_N.bvh; -1 = none)");
  cmd->add_option("--write-dir", args->writeDir, "Folder for --write-window's files")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
