// chaoreo-cli vary FILE.bvh -o OUT.bvh: a chaotic variation of a clip (docs/chaos.md). Writes
// OUT.bvh and its sidecar OUT.bvh.variation.json (source, parameters, order, transitions),
// which `smooth` reads to fill the transitions.

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "core/audio/audio_decoder.h"
#include "core/audio/beat_grid.h"
#include "core/audio/beat_tracking.h"
#include "core/io/bvh_document.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/io/finite_check.h"
#include "core/io/output_budget.h"
#include "core/io/text_file.h"
#include "core/util/checksum.h"
#include "core/variation/beat_aligned_order.h"
#include "core/variation/variation.h"
#include "core/variation/variation_record.h"

namespace chaoreo::cli {

namespace {

struct VaryArgs {
  std::string file;
  std::string output;
  std::string system = "rossler";
  std::string params;  // "a,b,c" or a preset name; empty: the system's default preset
  std::string initialCondition = "1,1,1";
  std::string perturbation = fmt::format("{},{},{}", VariationSettings{}.perturbation.x(),
                                         VariationSettings{}.perturbation.y(),
                                         VariationSettings{}.perturbation.z());
  std::string mapping = "nearest3d";
  std::string projection = "xy";
  std::string placement = "travel";
  std::optional<double> step;
  std::optional<int> transient;
  std::optional<int> stride;
  std::optional<int> length;
  double jarringThreshold = TransitionScoring{}.jarringThreshold;
  double rotationWeight = PostureDistanceSettings{}.rotationWeight;
  bool json = false;
  bool force = false;
  PositionOption positions;
  // Music (docs/music.md): cut only on its beats.
  std::string audio;
  std::string cutOn = "beat";
  double offset = 0.0;
  int minRunCounts = 0;
};

// "x,y,z" with three finite numbers, or a clear error naming the option.
Eigen::Vector3d parseTriple(const std::string& text, const char* option) {
  Eigen::Vector3d v;
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    const auto [next, ec] = std::from_chars(p, end, v[i]);
    const bool separatorOk = i < 2 ? (next < end && *next == ',') : next == end;
    if (ec != std::errc() || !separatorOk || !std::isfinite(v[i])) {
      throw std::runtime_error(
          fmt::format("{} '{}': expected three comma-separated numbers x,y,z", option, text));
    }
    p = next + 1;
  }
  return v;
}

VariationSettings settingsFrom(const VaryArgs& args) {
  VariationSettings s;
  const auto kind = chaoticSystemFromName(args.system);
  if (!kind)
    throw std::runtime_error(fmt::format("--system '{}': expected rossler or lorenz", args.system));
  s.system = defaultChaoticSystem(*kind);
  if (!args.params.empty()) {
    if (auto preset = chaoticSystemPreset(*kind, args.params)) {
      s.system = *preset;
    } else if (!args.params.empty() && (std::isdigit(static_cast<unsigned char>(args.params[0])) ||
                                        args.params[0] == '-' || args.params[0] == '.')) {
      const Eigen::Vector3d p = parseTriple(args.params, "--params");
      s.system.parameters = {p.x(), p.y(), p.z()};
    } else {
      throw std::runtime_error(fmt::format(
          "--params '{}': expected a,b,c or a preset of {} ({})", args.params, args.system,
          *kind == ChaoticSystemKind::Rossler ? "bradley-stuart, classic" : "classic"));
    }
  }
  s.initialCondition = parseTriple(args.initialCondition, "--ic");
  s.perturbation = parseTriple(args.perturbation, "--perturb");
  s.integration = defaultIntegrationSettings(*kind);
  if (args.step) s.integration.step = *args.step;
  if (args.transient) s.integration.transientSteps = *args.transient;
  if (args.stride) s.integration.stride = *args.stride;
  s.mapping = *cellMappingFromName(args.mapping);
  s.projection = *projectionFromName(args.projection);
  s.length = args.length;
  s.placement = *placementFromName(args.placement);
  s.scoring.jarringThreshold = args.jarringThreshold;
  s.scoring.distance.rotationWeight = args.rotationWeight;
  if (auto problem = s.validate()) throw std::runtime_error(*problem);
  return s;
}

// vary --audio: the attractor's cuts moved onto the music's beats (beat_aligned_order.h).
nlohmann::json alignToMusic(const VaryArgs& args, const Clip& clip, Variation& variation,
                            const TransitionScoring& scoring) {
  const auto cutOn = CutOn::parse(args.cutOn);
  if (!cutOn)
    throw std::runtime_error(
        fmt::format("--cut-on '{}': expected beat, count1 or counts:N (N 1..64)", args.cutOn));
  const DecodedAudio audio = decodeAudioFile(args.audio);
  const BeatAnalysis beats = trackBeats(audio.samples, audio.sampleRate);
  BeatGrid grid{.beatTimes = beats.beatTimes, .offsetSeconds = args.offset, .oneBeat = 0};
  const double frameTime = clip.motion.frameTime();
  const int length = static_cast<int>(variation.order.size());
  const std::vector<BeatFrame> all = beatFrames(grid, frameTime, length);
  if (all.empty())
    throw std::runtime_error(fmt::format(
        "{}: no beat of the music falls within the variation's {:.2f} s (offset {} s; {} beats "
        "found)",
        args.audio, length * frameTime, args.offset, beats.beatTimes.size()));
  grid.oneBeat = all.front().beat;  // count 1 is the first beat the dance hears
  BeatAlignment alignment;
  alignment.minRunBeats = args.minRunCounts;
  alignment.openingBeat = all.front().beat;
  for (const BeatFrame& b : cutFrames(grid, *cutOn, frameTime, length))
    if (b.frame > 0) alignment.cuts.push_back({b.frame, b.beat});
  variation.order = alignCutsToBeats(variation.order, clip.motion.frameCount(), alignment);
  variation.transitions = findAbruptTransitions(clip, variation.order, scoring);

  nlohmann::json beatFrameList = nlohmann::json::array();
  for (const BeatFrame& b : all) beatFrameList.push_back(b.frame);
  nlohmann::json cutFrameList = nlohmann::json::array();
  for (const CutPoint& c : alignment.cuts) cutFrameList.push_back(c.frame);
  return {{"audio", std::filesystem::absolute(args.audio).lexically_normal().string()},
          {"cut_on", cutOn->name()},
          {"offset", args.offset},
          {"min_run_counts", args.minRunCounts},
          {"tempo_bpm", beats.tempoBpm},
          {"confidence", beats.confidence},
          {"beat_frames", beatFrameList},
          {"cut_frames", cutFrameList}};
}

void run(const VaryArgs& args) {
  const VariationSettings settings = settingsFrom(args);
  const std::filesystem::path sidecar = variationSidecarPath(args.output);
  refuseOverwritingInputs({args.output, sidecar}, {args.file, args.audio}, args.force);
  requireBvhInput(args.file, "vary");
  const std::string sourceBytes = readWholeFile(args.file);
  Clip clip = clipFromBvh(parseBvh(sourceBytes, args.file),
                          {.positionConvention = args.positions.convention()});
  clip.name = std::filesystem::path(args.file).stem().string();
  clip.sourcePath = args.file;
  printWarnings(clip);
  if (clip.motion.frameCount() < 1)
    throw std::runtime_error(args.file + ": the clip has no frames");
  // Sizes are checked before the trajectory or the output is allocated (docs/limits.md).
  const std::int64_t length = settings.length.value_or(clip.motion.frameCount());
  const std::int64_t steps =
      settings.integration.transientSteps + length * std::int64_t{settings.integration.stride};
  if (steps > kMaxIntegrationSteps) {
    throw UsageError(fmt::format(
        "--transient {} + --length {} x --stride {} is {} integration steps, over the limit "
        "of {} (docs/limits.md)",
        settings.integration.transientSteps, length, settings.integration.stride, steps,
        kMaxIntegrationSteps));
  }
  checkClipOutputSize(clip.skeleton, length, fmt::format("--length {}", length),
                      kVariationRecordBytesPerFrame);
  Variation variation = makeVariation(clip, settings);
  nlohmann::json music;
  if (!args.audio.empty()) music = alignToMusic(args, clip, variation, settings.scoring);

  VariationRecord record;
  record.sourcePath = std::filesystem::absolute(args.file).lexically_normal().string();
  record.sourceFrames = clip.motion.frameCount();
  record.frameTime = clip.motion.frameTime();
  record.settings = settings;
  record.settings.length = static_cast<int>(variation.order.size());
  record.order = variation.order;
  record.transitions = variation.transitions;
  record.sourceChecksum = fnv1a64(sourceBytes);
  record.music = music;

  const Clip varied = playOrder(clip, variation.order, settings.placement);
  requireFiniteClip(varied);
  saveVariationWithBvh(args.output, formatBvh(bvhFromClip(varied)), record);

  if (args.json) {
    nlohmann::json out = variationToJson(record);
    out["output"] = args.output;
    out["sidecar"] = sidecar.string();
    std::cout << out.dump(2) << "\n";
    return;
  }
  int jarring = 0;
  for (const auto& t : variation.transitions) jarring += t.jarring ? 1 : 0;
  fmt::print("{}: {} frames from {} source frames, {} runs, {} abrupt transitions ({} jarring)\n",
             args.output, variation.order.size(), clip.motion.frameCount(),
             consecutiveRuns(variation.order).size(), variation.transitions.size(), jarring);
  for (const auto& t : variation.transitions) {
    fmt::print("  frame {:6}: {:6} -> {:6}  score {:.4f}{}\n", t.index, t.from, t.to,
               t.difference.score, t.jarring ? "  jarring" : "");
  }
  fmt::print("sidecar: {}\n", sidecar.string());
}

}  // namespace

void addVaryCommand(CLI::App& app) {
  auto args = std::make_shared<VaryArgs>();
  CLI::App* cmd = app.add_subcommand("vary",
                                     "Chaotic variation of a clip (Rössler/Lorenz mapping); writes "
                                     "OUT.bvh and OUT.bvh.variation.json");
  cmd->add_option("file", args->file, "Source BVH file")->required();
  cmd->add_option("-o,--output", args->output, "Output BVH (the sidecar goes beside it)")
      ->required();
  cmd->add_option("--system", args->system, "rossler or lorenz")
      ->check(CLI::IsMember({"rossler", "lorenz"}))
      ->capture_default_str();
  cmd->add_option("--params", args->params,
                  "a,b,c, or a preset: rossler bradley-stuart (0.398,2,4; default) or classic "
                  "(0.2,0.2,5.7); lorenz classic (10,28,8/3; default)");
  cmd->add_option("--ic", args->initialCondition, "Initial condition x,y,z (before the transient)")
      ->capture_default_str();
  cmd->add_option("--perturb", args->perturbation,
                  "Perturbation dx,dy,dz added after the transient (use --perturb=-1,0,0 for a "
                  "leading minus)")
      ->capture_default_str();
  cmd->add_option("--mapping", args->mapping, "nearest3d, nearest2d or dabby")
      ->check(CLI::IsMember({"nearest3d", "nearest2d", "dabby"}))
      ->capture_default_str();
  cmd->add_option("--projection", args->projection, "Plane for nearest2d: xy, xz or yz")
      ->check(CLI::IsMember({"xy", "xz", "yz"}))
      ->capture_default_str();
  cmd->add_option("--placement", args->placement,
                  "travel: each run continues on the floor from where the previous ended; "
                  "absolute: every root as captured (docs/chaos.md)")
      ->check(CLI::IsMember({"travel", "absolute"}))
      ->capture_default_str();
  cmd->add_option("--length", args->length, "Output frames (default: the source's)")
      ->check(CLI::Range(1, kMaxBvhFrames));
  cmd->add_option("--step", args->step, "RK4 step (default: rossler 0.01, lorenz 0.005)");
  cmd->add_option("--transient", args->transient, "RK4 steps discarded first (default 5000)")
      ->check(CLI::Range(std::int64_t{0}, kMaxIntegrationSteps));
  cmd->add_option("--stride", args->stride,
                  "RK4 steps between samples (default: rossler 10, lorenz 2)")
      ->check(CLI::Range(std::int64_t{1}, kMaxIntegrationSteps));
  cmd->add_option("--jarring-threshold", args->jarringThreshold,
                  "Score above which a transition is jarring")
      ->capture_default_str();
  cmd->add_option("--rotation-weight", args->rotationWeight,
                  "Weight of the joint-rotation term in the score (per radian)")
      ->capture_default_str();
  cmd->add_option("--audio", args->audio,
                  "Music to cut on: transitions only on its beats (docs/music.md)");
  cmd->add_option("--cut-on", args->cutOn, "With --audio: beat, count1 or counts:N")
      ->capture_default_str();
  cmd->add_option("--offset", args->offset,
                  "With --audio: the time in the music (s) that plays at frame 0")
      ->capture_default_str();
  cmd->add_option("--min-run-counts", args->minRunCounts,
                  "With --audio: at least this many counts between cuts")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (the sidecar document plus output paths)");
  cmd->add_flag("--force", args->force, "Write the output even when it is the source file");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
