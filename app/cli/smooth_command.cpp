// chaoreo-cli smooth VARIATION --model MODEL [--transitions all|jarring|i[:LEN],...]
// [--mode keep-length|insert] [--fill-frames N | --fill-seconds S] [--fill-method
// exemplar|state-path] [search and exemplar fill options] -o OUT.bvh [--json]: fills abrupt
// transitions of a variation (chaoreo-cli vary) with motion from a trained grammar and the
// clips it was trained on, through the same core path as the editor's Smooth
// (core/variation/transition_smoothing.h, docs/chaos.md "Smoothing").

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "app/cli/fill_options.h"
#include "app/cli/search_options.h"
#include "core/grammar/model_file.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_writer.h"
#include "core/io/output_budget.h"
#include "core/variation/smoothing_exemplars.h"
#include "core/variation/transition_smoothing.h"
#include "core/variation/variation.h"
#include "core/variation/variation_generation.h"
#include "core/variation/variation_record.h"

namespace chaoreo::cli {

namespace {

struct SmoothArgs {
  std::string variation;
  std::string model;
  std::string transitions = "jarring";
  std::string mode = "keep-length";
  std::optional<double> fillSeconds;
  std::optional<int> fillFrames;
  SearchOptions search;
  std::string fillMethod = "exemplar";
  FillOptions fill;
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

struct Chosen {
  std::vector<AbruptTransition> transitions;
  std::vector<std::pair<int, FillLength>> lengths;  // per transition, where given (i:LEN)
};

// Transitions to fill, by the `index` (output frame) each has in the variation, each with an
// optional length of its own: "i:24" (frames) or "i:0.5s" (seconds).
Chosen chooseTransitions(const VariationRecord& record, const std::string& which) {
  Chosen chosen;
  if (which == "all") {
    chosen.transitions = record.transitions;
    return chosen;
  }
  if (which == "jarring") {
    for (const auto& t : record.transitions) {
      if (t.jarring) chosen.transitions.push_back(t);
    }
    return chosen;
  }
  std::map<int, AbruptTransition> byIndex;
  for (const auto& t : record.transitions) byIndex[t.index] = t;
  std::map<int, std::optional<FillLength>> wanted;
  std::string_view rest = which;
  const auto bad = [&] {
    return std::runtime_error(fmt::format(
        "--transitions '{}': expected all, jarring or output frame indices i,j,... each with an "
        "optional length i:FRAMES or i:SECONDSs",
        which));
  };
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    const std::size_t colon = item.find(':');
    const std::string_view indexText = item.substr(0, colon);
    int index = 0;
    const auto [next, ec] =
        std::from_chars(indexText.data(), indexText.data() + indexText.size(), index);
    if (ec != std::errc() || next != indexText.data() + indexText.size()) throw bad();
    std::optional<FillLength> length;
    if (colon != std::string_view::npos) {
      length = parseFillLength(item.substr(colon + 1));
      if (!length) {
        throw std::runtime_error(
            fmt::format("--transitions: '{}' is not a fill length (FRAMES, 1..{}, or SECONDSs)",
                        item.substr(colon + 1), kMaxFillFrames));
      }
    }
    if (!byIndex.contains(index)) {
      throw std::runtime_error(
          fmt::format("--transitions: the variation has no abrupt transition at frame {}", index));
    }
    wanted[index] = length;
  }
  for (const auto& [index, length] : wanted) {
    chosen.transitions.push_back(byIndex[index]);
    if (length) chosen.lengths.emplace_back(index, *length);
  }
  return chosen;
}

FillLength defaultLength(const SmoothArgs& args) {
  if (args.fillFrames && args.fillSeconds) {
    throw UsageError("--fill-frames and --fill-seconds: give one of them");
  }
  FillLength length;
  if (args.fillFrames) length = FillLength::frames(*args.fillFrames);
  if (args.fillSeconds) length = FillLength::seconds(*args.fillSeconds);
  // Bad usage (exit 2), like CLI11's own range checks (docs/cli.md, "Exit codes").
  if (auto problem = length.validate()) {
    throw UsageError(fmt::format("{}: {} (docs/limits.md)",
                                 args.fillFrames ? "--fill-frames" : "--fill-seconds", *problem));
  }
  return length;
}

// Refuses fills over kMaxFillFrames at the variation's rate (a length in seconds is only
// checked here, at the rate) and, in insert mode, an output the inserted fills would take over
// the output limit (docs/limits.md) before anything is searched. A natural fill counts at its
// shortest here; the real lengths are checked again before the splice.
void checkFillLengths(const VariationRecord& record, const Chosen& chosen,
                      const SmoothingOptions& options, const Clip& source,
                      const GrammarModel& model) {
  const double frameTime = source.motion.frameTime();
  const int shortestNatural = FillLength::natural().framesFor(frameTime, 0);
  std::map<int, FillLength> own(chosen.lengths.begin(), chosen.lengths.end());
  std::int64_t total = static_cast<std::int64_t>(record.order.size());
  int longestGiven = 0;  // the longest fill whose length is given, not natural
  for (const AbruptTransition& t : chosen.transitions) {
    const auto it = own.find(t.index);
    const FillLength& length = it == own.end() ? options.length : it->second;
    const int frames =
        length.unit == FillLength::Unit::Natural ? shortestNatural : length.framesFor(frameTime, 0);
    if (frames > kMaxFillFrames) {
      throw std::runtime_error(fmt::format(
          "the fill at frame {}: {} is {} frames at {:g} fps, over the limit of {} frames "
          "(docs/limits.md)",
          t.index, length.describe(), frames, 1.0 / frameTime, kMaxFillFrames));
    }
    if (options.mode == SmoothingMode::Insert) total += frames;
    if (length.unit != FillLength::Unit::Natural) longestGiven = std::max(longestGiven, frames);
  }
  // A state-path fill of a given length is an exact-length search (its heuristic table grows
  // with the model's states times the steps); the exemplar fill searches only at the natural
  // length.
  if (longestGiven > 0 && options.method == FillMethod::StatePath) {
    checkExactSearchSize(model, longestGiven + 1, fmt::format("a fill of {} frames", longestGiven));
  }
  checkClipOutputSize(source.skeleton, total,
                      fmt::format("the variation's {} frames plus {} inserted fills",
                                  record.order.size(), chosen.transitions.size()));
}

void run(SmoothArgs& args) {
  SmoothingOptions options;
  options.mode = *smoothingModeFromName(args.mode);
  options.length = defaultLength(args);
  options.search = args.search.resolved();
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
  {
    // The clips the model was trained on are read too (the exemplar fill's candidates).
    std::vector<std::filesystem::path> training(model.settings().sourceFiles.begin(),
                                                model.settings().sourceFiles.end());
    refuseOverwritingInputs({args.output}, training, args.force);
  }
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
  const Chosen chosen = chooseTransitions(record, args.transitions);
  const Clip varied = playOrder(source, record.order, record.settings.placement);
  options.carryFloor = record.settings.placement == Placement::Travel;
  options.rootStepLimit = largestRootStep(source.motion);
  options.method = *fillMethodFromName(args.fillMethod);
  options.exemplarFill = args.fill.exemplar;
  // The exemplar fill's candidates: the source clip, already loaded, stands for its own path;
  // the model's other source files are read from disk, as the editor does for those not open.
  std::vector<const Clip*> candidates{&source};
  const std::vector<Clip> training = loadMissingTrainingClips(
      model, candidates,
      {.positionConvention = args.positions.convention(), .framesPerSecond = {}});
  for (const Clip& clip : training) candidates.push_back(&clip);
  const ExemplarCorpus exemplarCorpus = chooseExemplarCorpus(model, candidates, source);
  if (options.method == FillMethod::Exemplar) {
    options.exemplars = makeExemplarLibrary(model, exemplarCorpus);
  }
  nlohmann::json exemplarClips = nlohmann::json::array();
  for (const Clip* clip : exemplarCorpus.clips) exemplarClips.push_back(clip->sourcePath);
  checkFillLengths(record, chosen, options, source, model);

  // The same path as the editor's Smooth (core/variation/transition_smoothing.h).
  std::vector<int> indices;
  for (const auto& t : chosen.transitions) indices.push_back(t.index);
  std::vector<int> otherCuts;  // no seam reads its velocity across one
  for (const auto& t : record.transitions) otherCuts.push_back(t.index);
  const std::vector<SmoothedTransition> smoothed =
      smoothTransitions(model, varied, indices, options, chosen.lengths, {}, {}, otherCuts);
  std::vector<ProjectFill> fills;
  std::int64_t splicedFrames = varied.motion.frameCount();
  for (const auto& s : smoothed) {
    if (!s.result) continue;
    fills.push_back(s.result->fill);
    splicedFrames += fills.back().frameCount() - (fills.back().end - fills.back().begin);
  }
  checkClipOutputSize(
      source.skeleton, splicedFrames,
      fmt::format("the variation's {} frames with {} fills", record.order.size(), fills.size()));
  Clip out = spliceFills(varied, fills);
  out.name = source.name + "-smoothed";
  saveBvh(args.output, out);

  std::map<int, AbruptTransition> byIndex;
  for (const auto& t : chosen.transitions) byIndex[t.index] = t;
  int reached = 0;
  int interpolated = 0;
  int filled = 0;
  int covered = 0;      // inside another transition's keep-length window: smoothed by that fill
  int shiftFrames = 0;  // frames the fills so far added before the current one
  nlohmann::json perTransition = nlohmann::json::array();
  for (const SmoothedTransition& s : smoothed) {
    const AbruptTransition& t = byIndex.at(s.transitionIndex);
    nlohmann::json entry{{"index", t.index},     {"from", t.from},
                         {"to", t.to},           {"score", t.difference.score},
                         {"jarring", t.jarring}, {"filled", s.result.has_value()}};
    if (!s.result) {
      entry["problem"] = s.problem;
      if (s.coveredBy >= 0) {
        entry["covered_by"] = s.coveredBy;
        ++covered;
      }
      perTransition.push_back(std::move(entry));
      continue;
    }
    const TransitionSmoothingResult& r = *s.result;
    const ProjectFill& f = r.fill;
    ++filled;
    reached += f.reachedGoal ? 1 : 0;
    interpolated += f.method == "interpolation" ? 1 : 0;
    entry.update(
        {{"mode", f.inserts() ? "insert" : "keep-length"},
         {"output_frame", f.begin + shiftFrames},
         {"begin", f.begin},
         {"end", f.end},
         {"frames", f.frameCount()},
         {"seconds", f.frameCount() * source.motion.frameTime()},
         {"method", f.method},
         {"steps_observed", f.observedSteps},
         {"steps_bridged", f.bridgedSteps},
         {"shift", {f.shift.x(), f.shift.y(), f.shift.z()}},
         {"natural_frames", r.naturalFrames},
         {"reached_goal", f.reachedGoal},
         {"stop", r.searched ? nlohmann::json(searchStopName(r.search.stop)) : nlohmann::json()},
         {"reason", r.search.reason},
         {"cost", f.cost},
         {"expansions", f.expansions},
         {"peak_nodes", r.search.peakNodes},
         {"ms", f.milliseconds}});
    if (r.exemplar) {
      entry.update({{"exemplar_joints", r.exemplar->exemplarJoints},
                    {"inherited_joints", r.exemplar->inheritedJoints},
                    {"interpolated_joints", r.exemplar->interpolatedJoints},
                    {"unmatched_joints", r.exemplar->unmatchedJoints},
                    {"widened_joints", r.exemplar->widenedJoints}});
    }
    shiftFrames += f.frameCount() - (f.end - f.begin);
    perTransition.push_back(std::move(entry));
  }
  const int total = out.motion.frameCount();
  const int notFilled = static_cast<int>(smoothed.size()) - filled - covered;
  if (args.json) {
    std::cout << nlohmann::json{{"variation", sidecar.string()},
                                {"model", args.model},
                                {"source", record.sourcePath},
                                {"selection", args.transitions},
                                {"mode", smoothingModeName(options.mode)},
                                {"fill_length", options.length.describe()},
                                {"fill_method", fillMethodName(options.method)},
                                {"exemplar_clips", exemplarClips},
                                {"exemplar_missing", exemplarCorpus.missing},
                                {"exemplar_source_only", exemplarCorpus.sourceOnly},
                                {"placement", placementName(record.settings.placement)},
                                {"chosen", smoothed.size()},
                                {"filled", filled},
                                {"covered", covered},
                                {"not_filled", notFilled},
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
      "{}: {} frames ({} in the variation), {} mode, fill length {}, {} fill; filled {} of {} "
      "transitions ({} more inside another's fill, {} not filled), {} reached the goal{}, {} "
      "interpolated\n",
      args.output, total, record.order.size(), smoothingModeName(options.mode),
      options.length.describe(), fillMethodName(options.method), filled, smoothed.size(), covered,
      notFilled, reached,
      options.method == FillMethod::Exemplar ? " with a corpus walk for every moving joint"
                                             : " by search",
      interpolated);
  if (options.method == FillMethod::Exemplar) {
    fmt::print("  exemplar corpus: {} clip(s){}{}\n", exemplarCorpus.clips.size(),
               exemplarCorpus.sourceOnly ? " (the variation's source alone: none of the "
                                           "model's training files was found)"
                                         : "",
               exemplarCorpus.missing.empty() || exemplarCorpus.sourceOnly
                   ? ""
                   : fmt::format(", {} training file(s) not found", exemplarCorpus.missing.size()));
  }
  for (const SmoothedTransition& s : smoothed) {
    const AbruptTransition& t = byIndex.at(s.transitionIndex);
    if (!s.result) {
      fmt::print("  frame {:6}: {:6} -> {:6}  {}: {}\n", t.index, t.from, t.to,
                 s.coveredBy >= 0 ? "covered" : "not filled", s.problem);
      continue;
    }
    const ProjectFill& f = s.result->fill;
    fmt::print(
        "  frame {:6}: {:6} -> {:6}  {} frames [{}, {}), {} ({}), {} observed / {} "
        "bridged steps, {:.1f} ms\n",
        t.index, t.from, t.to, f.frameCount(), f.begin, f.end,
        f.method == "exemplar"
            ? (f.reachedGoal ? "corpus walks" : "corpus walks, some joints interpolated")
        : f.method == "interpolation" ? "interpolated"
        : f.reachedGoal               ? "search reached"
                                      : "search, goal not reached",
        s.result->searched ? searchStopName(s.result->search.stop) : "no search", f.observedSteps,
        f.bridgedSteps, f.milliseconds);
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
         "all, jarring, or the output frame indices (the JSON 'index') of transitions, each "
         "with an optional fill length of its own: i,j:24,k:0.5s")
      ->capture_default_str();
  cmd->add_option("--mode", args->mode,
                  "keep-length: replace a window of frames around each seam (the dance keeps "
                  "its length and its music); insert: insert the fill at the seam")
      ->check(CLI::IsMember({"keep-length", "insert"}))
      ->capture_default_str();
  cmd->add_option("--fill-frames,--frames", args->fillFrames,
                  fmt::format("Frames per fill, 1..{} (default: the search's natural length, at "
                              "least {:.2f} s)",
                              kMaxFillFrames, kMinimumNaturalFillSeconds));
  cmd->add_option("--fill-seconds", args->fillSeconds,
                  "Seconds per fill (rounded to frames at the variation's rate)");
  cmd->add_option("--fill-method", args->fillMethod,
                  "exemplar: observed corpus walks per joint from the clips the model was "
                  "trained on (found by the paths the model records; the variation's source "
                  "when none is found); state-path: the search's path of vocabulary states")
      ->check(CLI::IsMember({"exemplar", "state-path"}))
      ->capture_default_str();
  args->search.addTo(*cmd, "per transition");
  args->fill.addTo(*cmd);
  cmd->add_option("-o,--output", args->output, "BVH file to write")->required();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  cmd->add_flag("--force", args->force, "Write the output even when it is one of the inputs");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
