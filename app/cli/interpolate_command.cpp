// chaoreo-cli interpolate --model MODEL --from FILE:FRAME --to FILE:FRAME [--frames K]
// [--strategy greedy|astar|wastar] [--weight W] [--beam B] [--max-nodes N] [--max-expansions E]
// [--time-ms T] -o OUT.bvh [--json]: fills the gap between two postures by searching the
// model's grammar (docs/search.md) and writes from-frame, the in-betweens and to-frame as BVH.

#include <fmt/format.h>

#include <charconv>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "app/cli/search_options.h"
#include "core/grammar/model_file.h"
#include "core/inbetween/state_path_fill.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_writer.h"
#include "core/io/output_budget.h"
#include "core/search/body_state_search.h"

namespace chaoreo::cli {

namespace {

struct InterpolateArgs {
  std::string model;
  std::string from;
  std::string to;
  int frames = -1;
  bool freeLength = false;
  SearchOptions search;
  std::string output;
  bool json = false;
  bool force = false;
  PositionOption positions;
};

struct FrameRef {
  std::string file;
  int frame = 0;
};

FrameRef parseFrameRef(const std::string& text, const char* option) {
  const auto colon = text.rfind(':');
  FrameRef ref;
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw std::runtime_error(fmt::format("{} '{}': expected FILE:FRAME", option, text));
  }
  ref.file = text.substr(0, colon);
  const char* begin = text.data() + colon + 1;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, ref.frame);
  if (ec != std::errc() || ptr != end || ref.frame < 0) {
    throw std::runtime_error(fmt::format("{} '{}': the frame must be a non-negative integer", option, text));
  }
  return ref;
}

Clip loadChecked(const FrameRef& ref, const GrammarModel& model, const PositionOption& positions) {
  requireBvhInput(ref.file, "interpolate");
  Clip clip = loadBvh(ref.file, {.positionConvention = positions.convention()});
  printWarnings(clip);
  if (ref.frame >= clip.motion.frameCount()) {
    throw std::runtime_error(fmt::format("{}: frame {} is out of range (the clip has frames 0..{})",
                                         ref.file, ref.frame, clip.motion.frameCount() - 1));
  }
  if (const auto difference = firstDifference(clip.skeleton, model.skeleton())) {
    throw std::runtime_error(
        fmt::format("{}: the skeleton differs from the model's: {}", ref.file, *difference));
  }
  return clip;
}

void run(InterpolateArgs& args) {
  const FrameRef fromRef = parseFrameRef(args.from, "--from");
  const FrameRef toRef = parseFrameRef(args.to, "--to");
  refuseOverwritingInputs({args.output}, {args.model, fromRef.file, toRef.file}, args.force);
  const GrammarModel model = loadGrammarModel(args.model);
  const Clip from = loadChecked(fromRef, model, args.positions);
  const Clip to = loadChecked(toRef, model, args.positions);
  const Skeleton& skeleton = from.skeleton;

  BodyStateSearch search{.model = &model,
                         .start = model.snapPosture(from.motion.posture(skeleton, fromRef.frame)),
                         .goal = model.snapPosture(to.motion.posture(skeleton, toRef.frame)),
                         .settings = args.search.resolved()};
  if (args.frames >= 0) {
    checkClipOutputSize(skeleton, std::int64_t{args.frames} + 4,
                        fmt::format("--frames {}", args.frames));
  }
  if (args.frames >= 0 && !args.freeLength) {
    checkExactSearchSize(model, args.frames + 1, fmt::format("--frames {}", args.frames));
    search.settings.exactSteps = args.frames + 1;
  }
  const SearchResult result = search.run();
  const int frames = args.frames >= 0 ? args.frames : result.naturalFrames();

  // Neighbours of both ends, where they exist, give the root its velocity (RootPath::Hermite).
  const bool hasBefore = fromRef.frame > 0;
  const bool hasAfter = toRef.frame + 1 < to.motion.frameCount();
  const int first = hasBefore ? 1 : 0;
  Motion motion(skeleton, first + frames + 2 + (hasAfter ? 1 : 0), from.motion.frameTime());
  if (hasBefore) motion.setPosture(0, from.motion.posture(skeleton, fromRef.frame - 1));
  motion.setPosture(first, from.motion.posture(skeleton, fromRef.frame));
  const Gap gap{.before = first, .after = first + frames + 1};
  motion.setPosture(gap.after, to.motion.posture(skeleton, toRef.frame));
  if (hasAfter) motion.setPosture(gap.after + 1, to.motion.posture(skeleton, toRef.frame + 1));
  motion.makeSignContinuous();
  fillGapFromStatePath(model, result.path, motion, gap);

  Clip whole;
  whole.name = "interpolation";
  whole.skeleton = skeleton;
  whole.motion = std::move(motion);
  const Clip out = sliceClip(whole, gap.before, gap.after + 1);
  saveBvh(args.output, out);

  if (args.json) {
    std::cout << nlohmann::json{{"reached_goal", result.reachedGoal},
                                {"stop", searchStopName(result.stop)},
                                {"reason", result.reason},
                                {"frames", frames},
                                {"natural_frames", result.naturalFrames()},
                                {"exact_length", result.exactLength},
                                {"relaxed_influence", result.relaxedInfluence},
                                {"path_states", result.path.size()},
                                {"cost", result.cost},
                                {"remaining_heuristic", result.remainingHeuristic},
                                {"expansions", result.expansions},
                                {"generated", result.generated},
                                {"forgotten", result.forgotten},
                                {"peak_nodes", result.peakNodes},
                                {"ms", result.milliseconds},
                                {"output", args.output}}
                     .dump(2)
              << "\n";
    return;
  }
  fmt::print("{}: {} ({}), {} in-between frames (natural {}), cost {:.3f}, {} expansions, "
             "peak {} nodes, {:.1f} ms; wrote {}\n",
             result.reachedGoal ? "reached the goal" : "did not reach the goal",
             searchStopName(result.stop), result.reason, frames, result.naturalFrames(),
             result.cost, result.expansions, result.peakNodes, result.milliseconds, args.output);
}

}  // namespace

void addInterpolateCommand(CLI::App& app) {
  auto args = std::make_shared<InterpolateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "interpolate", "Fill the gap between two postures by searching a trained grammar");
  cmd->add_option("--model", args->model, "Grammar model file (chaoreo-cli train)")->required();
  cmd->add_option("--from", args->from, "Start posture, FILE:FRAME (frames from 0)")->required();
  cmd->add_option("--to", args->to, "Goal posture, FILE:FRAME")->required();
  cmd->add_option("--frames", args->frames,
                  "In-between frames to write (default: the path's natural length)")
      ->check(CLI::Range(0, kMaxInbetweenFrames));
  cmd->add_flag("--free-length", args->freeLength,
                "With --frames: let the search choose the path length and resample it");
  args->search.addTo(*cmd, "per search");
  cmd->add_option("-o,--output", args->output, "BVH file to write")->required();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  cmd->add_flag("--force", args->force, "Write the output even when it is one of the inputs");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
