// chaoreo-cli smooth VARIATION --model MODEL [--transitions all|jarring|i,j,...] [search options]
// -o OUT.bvh [--json]: fills abrupt transitions of a variation (chaoreo-cli vary) with motion
// searched from a trained grammar (docs/search.md), inserting the in-between frames at each seam.

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "app/cli/search_options.h"
#include "core/chaos/variation.h"
#include "core/grammar/model_file.h"
#include "core/inbetween/baseline_fill.h"
#include "core/inbetween/state_path_fill.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_writer.h"
#include "core/io/output_budget.h"
#include "core/search/body_state_search.h"
#include "core/variation/variation_record.h"

namespace chaoreo::cli {

namespace {

struct SmoothArgs {
  std::string variation;
  std::string model;
  std::string transitions = "jarring";
  int frames = -1;
  int fallbackFrames = -1;
  SearchOptions search;
  std::string output;
  bool json = false;
  bool force = false;
  PositionOption positions;
};

// The sidecar itself, or the sidecar beside a variation's BVH.
std::filesystem::path sidecarOf(const std::string& path) {
  if (path.ends_with(".json")) return path;
  return variationSidecarPath(path);
}

// Transitions to fill, by the `index` (output frame) each has in the variation.
std::vector<AbruptTransition> chooseTransitions(const VariationRecord& record,
                                                const std::string& which) {
  if (which == "all") return record.transitions;
  std::vector<AbruptTransition> chosen;
  if (which == "jarring") {
    for (const auto& t : record.transitions) {
      if (t.jarring) chosen.push_back(t);
    }
    return chosen;
  }
  std::map<int, AbruptTransition> byIndex;
  for (const auto& t : record.transitions) byIndex[t.index] = t;
  std::set<int> wanted;
  const char* p = which.data();
  const char* end = which.data() + which.size();
  while (p < end) {
    int index = 0;
    const auto [next, ec] = std::from_chars(p, end, index);
    if (ec != std::errc() || (next != end && *next != ',')) {
      throw std::runtime_error(fmt::format(
          "--transitions '{}': expected all, jarring or output frame indices i,j,...", which));
    }
    if (!byIndex.contains(index)) {
      throw std::runtime_error(
          fmt::format("--transitions: the variation has no abrupt transition at frame {}", index));
    }
    wanted.insert(index);
    p = next + 1;
  }
  for (int index : wanted) chosen.push_back(byIndex[index]);
  return chosen;
}

struct Fill {
  AbruptTransition transition;
  SearchResult result;
  std::vector<Posture> frames;  // the in-betweens, in order
  bool interpolated = false;    // the search gave no path; filled by SLERP/LERP instead
};

// Searches from output frame index-1 to index of `varied` and fills the gap between them, with
// the frames around them as context for the root's velocity.
Fill fillTransition(const GrammarModel& model, const Clip& varied, const AbruptTransition& t,
                    const SmoothArgs& args) {
  const Skeleton& skeleton = varied.skeleton;
  const int last = varied.motion.frameCount() - 1;
  Fill fill{.transition = t, .result = {}, .frames = {}};
  BodyStateSearch search{.model = &model,
                         .start = model.snapPosture(varied.motion.posture(skeleton, t.index - 1)),
                         .goal = model.snapPosture(varied.motion.posture(skeleton, t.index)),
                         .settings = args.search.resolved()};
  fill.result = search.run();
  int frames = args.frames >= 0 ? args.frames : fill.result.naturalFrames();
  // A joint whose graph cannot reach its goal leaves no path; the seam is then still filled,
  // by interpolation, so that every chosen transition is smoothed (the JSON says which way).
  fill.interpolated = fill.result.path.size() < 2 || (!fill.result.reachedGoal && frames == 0);
  if (fill.interpolated && frames == 0) {
    frames = args.fallbackFrames >= 0
                 ? args.fallbackFrames
                 : std::max(1, static_cast<int>(std::lround(0.25 / varied.motion.frameTime())));
  }
  if (frames == 0) return fill;

  const bool hasBefore = t.index - 2 >= 0;
  const bool hasAfter = t.index + 1 <= last;
  const int first = hasBefore ? 1 : 0;
  Motion motion(skeleton, first + frames + 2 + (hasAfter ? 1 : 0), varied.motion.frameTime());
  if (hasBefore) motion.setPosture(0, varied.motion.posture(skeleton, t.index - 2));
  motion.setPosture(first, varied.motion.posture(skeleton, t.index - 1));
  const Gap gap{.before = first, .after = first + frames + 1};
  motion.setPosture(gap.after, varied.motion.posture(skeleton, t.index));
  if (hasAfter) motion.setPosture(gap.after + 1, varied.motion.posture(skeleton, t.index + 1));
  motion.makeSignContinuous();
  if (fill.interpolated) {
    fillInterpolation(motion, gap);
  } else {
    fillGapFromStatePath(model, fill.result.path, motion, gap);
  }
  for (int f = gap.before + 1; f < gap.after; ++f)
    fill.frames.push_back(motion.posture(skeleton, f));
  return fill;
}

void run(SmoothArgs& args) {
  const std::filesystem::path sidecar = sidecarOf(args.variation);
  if (args.transitions.empty())
    throw UsageError("--transitions '': expected all, jarring or i,j,...");
  const VariationRecord record = loadVariationRecord(sidecar);
  const std::filesystem::path variationBvh =
      sidecar.string().ends_with(".variation.json")
          ? sidecar.string().substr(0, sidecar.string().size() - 15)
          : std::string();
  refuseOverwritingInputs({args.output}, {sidecar, variationBvh, args.model, record.sourcePath},
                          args.force);
  if (auto mismatch = variationFilesMismatch(record, variationBvh))
    throw std::runtime_error(*mismatch);
  const GrammarModel model = loadGrammarModel(args.model);
  const Clip source =
      loadBvh(record.sourcePath, {.positionConvention = args.positions.convention()});
  if (source.motion.frameCount() != record.sourceFrames) {
    throw std::runtime_error(fmt::format("{}: has {} frames but the variation {} was made from {}",
                                         record.sourcePath, source.motion.frameCount(),
                                         sidecar.string(), record.sourceFrames));
  }
  if (const auto difference = firstDifference(source.skeleton, model.skeleton())) {
    throw std::runtime_error(fmt::format("{}: the skeleton differs from the model's: {}",
                                         record.sourcePath, *difference));
  }
  const std::vector<AbruptTransition> chosen = chooseTransitions(record, args.transitions);
  const Clip varied = playOrder(source, record.order);
  if (const int most = std::max(args.frames, args.fallbackFrames); most > 0) {
    checkClipOutputSize(source.skeleton,
                        static_cast<std::int64_t>(record.order.size()) +
                            static_cast<std::int64_t>(chosen.size()) * most,
                        fmt::format("{} transitions of up to {} frames", chosen.size(), most));
  }

  std::vector<Fill> fills;
  fills.reserve(chosen.size());
  for (const auto& t : chosen) fills.push_back(fillTransition(model, varied, t, args));

  // The variation's frames with each fill inserted before the frame that ends its seam.
  std::size_t total = record.order.size();
  for (const auto& f : fills) total += f.frames.size();
  Clip out;
  out.name = source.name + "-smoothed";
  out.sourcePath = source.sourcePath;
  out.skeleton = source.skeleton;
  out.motion = Motion(source.skeleton, static_cast<int>(total), source.motion.frameTime());
  std::vector<int> fillStarts(fills.size());
  std::size_t nextFill = 0;
  int written = 0;
  for (int i = 0; i < varied.motion.frameCount(); ++i) {
    if (nextFill < fills.size() && fills[nextFill].transition.index == i) {
      fillStarts[nextFill] = written;
      for (const auto& p : fills[nextFill].frames) out.motion.setPosture(written++, p);
      ++nextFill;
    }
    out.motion.setPosture(written++, varied.motion.posture(varied.skeleton, i));
  }
  out.motion.makeSignContinuous();
  saveBvh(args.output, out);

  int reached = 0;
  int interpolated = 0;
  nlohmann::json perTransition = nlohmann::json::array();
  for (std::size_t k = 0; k < fills.size(); ++k) {
    const Fill& f = fills[k];
    reached += f.result.reachedGoal ? 1 : 0;
    interpolated += f.interpolated ? 1 : 0;
    perTransition.push_back({{"index", f.transition.index},
                             {"from", f.transition.from},
                             {"to", f.transition.to},
                             {"score", f.transition.difference.score},
                             {"jarring", f.transition.jarring},
                             {"output_frame", fillStarts[k]},
                             {"frames", f.frames.size()},
                             {"method", f.interpolated ? "interpolation" : "search"},
                             {"natural_frames", f.result.naturalFrames()},
                             {"reached_goal", f.result.reachedGoal},
                             {"stop", searchStopName(f.result.stop)},
                             {"reason", f.result.reason},
                             {"cost", f.result.cost},
                             {"expansions", f.result.expansions},
                             {"peak_nodes", f.result.peakNodes},
                             {"ms", f.result.milliseconds}});
  }
  if (args.json) {
    std::cout << nlohmann::json{{"variation", sidecar.string()},
                                {"model", args.model},
                                {"source", record.sourcePath},
                                {"selection", args.transitions},
                                {"filled", fills.size()},
                                {"reached_goal", reached},
                                {"interpolated", interpolated},
                                {"frames", total},
                                {"variation_frames", record.order.size()},
                                {"transitions", perTransition},
                                {"output", args.output}}
                     .dump(2)
              << "\n";
    return;
  }
  fmt::print(
      "{}: {} frames ({} from the variation, {} in-betweens); filled {} transitions, {} "
      "reached the goal by search, {} interpolated\n",
      args.output, total, record.order.size(), total - record.order.size(), fills.size(), reached,
      interpolated);
  for (const auto& f : fills) {
    fmt::print("  frame {:6}: {:6} -> {:6}  {} frames, {} ({}), {:.1f} ms\n", f.transition.index,
               f.transition.from, f.transition.to, f.frames.size(),
               f.interpolated         ? "interpolated"
               : f.result.reachedGoal ? "search reached"
                                      : "search, goal not reached",
               searchStopName(f.result.stop), f.result.milliseconds);
  }
}

}  // namespace

void addSmoothCommand(CLI::App& app) {
  auto args = std::make_shared<SmoothArgs>();
  CLI::App* cmd = app.add_subcommand(
      "smooth", "Fill abrupt transitions of a variation (chaoreo-cli vary) by searching a grammar");
  cmd->add_option(
         "variation", args->variation,
         "The variation: its OUT.bvh.variation.json, or OUT.bvh with the sidecar beside it")
      ->required();
  cmd->add_option("--model", args->model, "Grammar model file (chaoreo-cli train)")->required();
  cmd->add_option(
         "--transitions", args->transitions,
         "all, jarring, or the output frame indices (the JSON 'index') of transitions: i,j,...")
      ->capture_default_str();
  cmd->add_option("--frames", args->frames,
                  "In-between frames per transition (default: each path's natural length)")
      ->check(CLI::Range(0, kMaxInbetweenFrames));
  cmd->add_option("--fallback-frames", args->fallbackFrames,
                  "Frames for a transition the search cannot connect, filled by interpolation "
                  "(default: 0.25 s)")
      ->check(CLI::Range(0, kMaxInbetweenFrames));
  args->search.addTo(*cmd, "per transition");
  cmd->add_option("-o,--output", args->output, "BVH file to write")->required();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  cmd->add_flag("--force", args->force, "Write the output even when it is one of the inputs");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
