// chaoreo-cli train FILES|FOLDERS... [--recursive] -o MODEL [--error-deg D] [--max-states K]
// [--seed S] [--mask J,...] [--sample-frames N] [--json]: learns a grammar (docs/grammar.md)
// from BVH clips sharing one skeleton, read one at a time (a library of any size trains in
// bounded memory; TrainingJob). Clips of another skeleton and files that cannot be read are
// left out and listed at the end.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "app/cli/train_progress.h"
#include "core/grammar/clip_file_source.h"
#include "core/grammar/corpus.h"
#include "core/grammar/model_file.h"
#include "core/grammar/training_job.h"
#include "core/grammar/vocabulary_file.h"
#include "core/io/bvh_import.h"
#include "core/io/file_error.h"

namespace chaoreo::cli {

namespace {

struct TrainArgs {
  std::vector<std::string> files;
  bool recursive = false;
  std::string progress = "auto";
  std::string output;
  TrainingOptions options;
  std::string selfLoops = "counted";
  std::string vocabularyIn;
  std::string vocabularyOut;
  bool json = false;
  bool force = false;
  PositionOption positions;
};

nlohmann::json skippedJson(const std::vector<SkippedClip>& skipped) {
  nlohmann::json list = nlohmann::json::array();
  for (const SkippedClip& s : skipped) list.push_back({{"clip", s.clip}, {"reason", s.reason}});
  return list;
}

nlohmann::json report(const TrainingResult& result) {
  const GrammarModel& model = result.model;
  const double seconds = result.seconds;
  const long long frames = result.frames;
  nlohmann::json joints = nlohmann::json::array();
  long long states = 0;
  long long samples = 0;
  int moving = 0;
  double worstMovingP95 = 0;
  int largest = 0;
  for (int j = 0; j < model.jointCount(); ++j) {
    const std::string& name = model.skeleton().joints[j].name;
    if (!model.isModelled(j)) {
      joints.push_back({{"name", name}, {"modelled", false}});
      continue;
    }
    const JointTrainingStats& st = model.stats(j);
    states += model.stateCount(j);
    samples += st.samples;
    largest = std::max(largest, model.stateCount(j));
    if (!st.isStatic) {
      ++moving;
      worstMovingP95 = std::max(worstMovingP95, st.error.p95Deg);
    }
    joints.push_back({{"name", name},
                      {"modelled", true},
                      {"static", st.isStatic},
                      {"states", model.stateCount(j)},
                      {"mean_error_deg", st.error.meanDeg},
                      {"p95_error_deg", st.error.p95Deg},
                      {"max_error_deg", st.error.maxDeg},
                      {"edges", model.graph(j).edgeCount()},
                      {"bridges", model.graph(j).bridgeCount()},
                      {"influence_entries",
                       model.influence().parentOf(j) >= 0 ? model.influence().entryCount(j) : 0}});
  }
  return {{"joints", joints},
          {"totals",
           {{"clips", model.settings().sourceFiles.size()},
            {"frames", frames},
            {"sampled_frames", result.sampledFrames},
            {"streamed", result.streamed},
            {"modelled_joints", model.mask().modelledCount()},
            {"moving_joints", moving},
            {"states", states},
            {"largest_vocabulary", largest},
            {"edges", model.edgeCount()},
            {"joint_samples", samples},
            {"worst_moving_p95_error_deg", worstMovingP95}}},
          {"other_skeleton", skippedJson(result.otherSkeleton)},
          {"unreadable", skippedJson(result.unreadable)},
          {"seconds", seconds},
          {"joint_samples_per_second", seconds > 0 ? static_cast<double>(samples) / seconds : 0.0}};
}

void printHuman(const nlohmann::json& r, const std::string& output) {
  fmt::print("{:<28} {:>6} {:>9} {:>9} {:>7}\n", "joint", "states", "mean deg", "p95 deg", "edges");
  for (const auto& j : r["joints"]) {
    if (!j["modelled"].get<bool>()) {
      fmt::print("{:<28} {:>6}\n", j["name"].get<std::string>(), "masked");
      continue;
    }
    fmt::print("{:<28} {:>6} {:>9.2f} {:>9.2f} {:>7}{}\n", j["name"].get<std::string>(),
               j["states"].get<int>(), j["mean_error_deg"].get<double>(),
               j["p95_error_deg"].get<double>(), j["edges"].get<int>(),
               j["static"].get<bool>() ? "  static" : "");
  }
  const auto& t = r["totals"];
  fmt::print(
      "total: {} clips, {} frames, {} modelled joints ({} moving), {} states (largest {}), "
      "{} edges; worst moving-joint p95 error {:.2f} deg\n",
      t["clips"].get<int>(), t["frames"].get<long long>(), t["modelled_joints"].get<int>(),
      t["moving_joints"].get<int>(), t["states"].get<long long>(),
      t["largest_vocabulary"].get<int>(), t["edges"].get<long long>(),
      t["worst_moving_p95_error_deg"].get<double>());
  fmt::print("trained in {:.3f} s ({:.0f} joint-samples/s); model written to {}\n",
             r["seconds"].get<double>(), r["joint_samples_per_second"].get<double>(), output);
}

// The clips left out, at the end where a user looks (stderr: stdout may be JSON).
void printSkipped(const TrainingResult& result) {
  for (const SkippedClip& s : result.otherSkeleton)
    std::cerr << "skipped (another skeleton): " << s.clip << ": " << s.reason << "\n";
  for (const SkippedClip& s : result.unreadable)
    std::cerr << "skipped (unreadable): " << s.reason << "\n";
  if (!result.otherSkeleton.empty() || !result.unreadable.empty()) {
    std::cerr << fmt::format(
        "trained on {} clips; {} of another skeleton, {} unreadable left out\n",
        result.model.settings().sourceFiles.size(), result.otherSkeleton.size(),
        result.unreadable.size());
  }
}

void run(TrainArgs& args) {
  std::vector<std::filesystem::path> given(args.files.begin(), args.files.end());
  for (const std::filesystem::path& path : given) {
    std::error_code error;
    if (!std::filesystem::is_directory(path, error)) requireBvhInput(path, "train");
  }
  std::vector<std::filesystem::path> files = collectBvhFiles(given, args.recursive);
  if (files.empty()) {
    throw FileError(args.files.front(), 0,
                    args.recursive
                        ? "no .bvh files in the folder or its subfolders"
                        : "no .bvh files in the folder (--recursive looks in subfolders)");
  }
  std::vector<std::filesystem::path> inputs = files;
  if (!args.vocabularyIn.empty()) inputs.emplace_back(args.vocabularyIn);
  std::vector<std::filesystem::path> outputs{args.output};
  if (!args.vocabularyOut.empty()) outputs.emplace_back(args.vocabularyOut);
  refuseOverwritingInputs(outputs, inputs, args.force);
  const auto policy = parseSelfLoopPolicy(args.selfLoops);
  args.options.transitions.selfLoops = *policy;  // CLI11 checked membership
  if (!args.vocabularyIn.empty())
    args.options.fixedVocabularies = loadVocabularies(args.vocabularyIn);
  BvhImportOptions import;
  import.positionConvention = args.positions.convention();
  const ClipFileSource source(std::move(files), import);
  TrainProgress bar(progressStyle(args.progress, args.json));
  TrainingJob job{nullptr, args.options, {}, &source};
  job.onClip = [&bar](const ClipProgress& progress) {
    if (progress.clip && !progress.clip->warnings.empty()) {
      bar.clearLine();
      printWarnings(*progress.clip);
    }
    bar.update(progress);
  };
  TrainingResult result;
  try {
    result = job.run();
  } catch (...) {
    bar.finish();
    throw;
  }
  bar.finish();
  saveGrammarModel(args.output, result.model);
  if (!args.vocabularyOut.empty())
    saveVocabularies(args.vocabularyOut, vocabulariesOf(result.model));
  const nlohmann::json r = report(result);
  if (args.json)
    std::cout << r.dump(2) << "\n";
  else
    printHuman(r, args.output);
  std::cout.flush();
  printSkipped(result);
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Learn a grammar (vocabularies, transition graphs, influence diagram) from BVH clips");
  cmd->add_option("files", args->files,
                  "BVH clips, or folders of them; clips of another skeleton than the first "
                  "readable one are left out")
      ->required();
  cmd->add_flag("--recursive,-r", args->recursive, "Also read the folders' subfolders");
  cmd->add_option("-o,--output", args->output, "Model file to write")->required();
  cmd->add_option("--error-deg", args->options.vocabulary.errorBoundDeg,
                  "Geodesic error bound per joint for --coverage of the samples, degrees")
      ->capture_default_str();
  cmd->add_option("--coverage", args->options.vocabulary.coverage,
                  "Fraction of samples that must meet the error bound")
      ->capture_default_str();
  cmd->add_option("--max-states", args->options.vocabulary.maxStates,
                  "Largest vocabulary per joint")
      ->capture_default_str()
      // A model with more states than the loader accepts could be written but never read.
      ->check(CLI::Range(1, kMaxModelStatesPerJoint));
  cmd->add_option("--seed", args->options.vocabulary.seed, "Random seed (same seed, same model)")
      ->capture_default_str();
  cmd->add_option("--mask", args->options.maskedJoints, "Joints to leave out, comma-separated")
      ->delimiter(',');
  cmd->add_option("--self-loops", args->selfLoops, "Self-loop policy: counted|collapsed|excluded")
      ->check(CLI::IsMember({"counted", "collapsed", "excluded"}))
      ->capture_default_str();
  cmd->add_option("--self-loop-weight", args->options.transitions.selfLoopWeight,
                  "Weight of the policy self-loop under --self-loops collapsed")
      ->capture_default_str();
  cmd->add_option("--smoothing", args->options.transitions.smoothing,
                  "Additive smoothing over observed successors (0 = none)")
      ->capture_default_str();
  cmd->add_option("--bridge-mass", args->options.transitions.bridgeMass,
                  "Pseudo-count of a state's kinematic bridges to unobserved nearby states "
                  "(docs/grammar.md; 0 = none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--bridge-nearest", args->options.transitions.bridgeNearest,
                  "Nearest states each state is bridged to besides its spanning-tree neighbours")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--static-deg", args->options.staticThresholdDeg,
                  "A joint that never leaves this angle of its mean is static (one state)")
      ->capture_default_str();
  cmd->add_option("--threads", args->options.threads, "Worker threads (0 = all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  cmd->add_option("--vocabulary", args->vocabularyIn,
                  "Vocabulary JSON whose joints replace the learned ones");
  cmd->add_option("--save-vocabulary", args->vocabularyOut, "Also write the vocabularies as JSON");
  cmd->add_option("--sample-frames", args->options.sampleFrames,
                  "Learn the vocabularies from a seeded sample of at most this many frames "
                  "(a larger corpus is then read twice; memory ~ frames x joints x 32 bytes)")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 100'000'000LL));
  cmd->add_option("--progress", args->progress,
                  "auto (a bar on a terminal, else lines unless --json) | bar | lines | none")
      ->check(CLI::IsMember({"auto", "bar", "lines", "none"}))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  cmd->add_flag("--force", args->force, "Write the outputs even when one is an input file");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
