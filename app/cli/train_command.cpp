// chaoreo-cli train FILES... -o MODEL [--error-deg D] [--max-states K] [--seed S] [--mask J,...]
// [--json]: learns a grammar (docs/grammar.md) from BVH clips sharing one skeleton.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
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
  std::string output;
  TrainingOptions options;
  std::string selfLoops = "counted";
  std::string vocabularyIn;
  std::string vocabularyOut;
  bool json = false;
  bool force = false;
  PositionOption positions;
};

nlohmann::json report(const GrammarModel& model, double seconds, long long frames) {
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
            {"modelled_joints", model.mask().modelledCount()},
            {"moving_joints", moving},
            {"states", states},
            {"largest_vocabulary", largest},
            {"edges", model.edgeCount()},
            {"joint_samples", samples},
            {"worst_moving_p95_error_deg", worstMovingP95}}},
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

void run(TrainArgs& args) {
  std::vector<std::filesystem::path> inputs(args.files.begin(), args.files.end());
  if (!args.vocabularyIn.empty()) inputs.emplace_back(args.vocabularyIn);
  std::vector<std::filesystem::path> outputs{args.output};
  if (!args.vocabularyOut.empty()) outputs.emplace_back(args.vocabularyOut);
  refuseOverwritingInputs(outputs, inputs, args.force);
  const auto policy = parseSelfLoopPolicy(args.selfLoops);
  args.options.transitions.selfLoops = *policy;  // CLI11 checked membership
  if (!args.vocabularyIn.empty())
    args.options.fixedVocabularies = loadVocabularies(args.vocabularyIn);
  std::vector<Clip> clips;
  BvhImportOptions import;
  import.positionConvention = args.positions.convention();
  for (const std::string& path : args.files) {
    requireBvhInput(path, "train");
    clips.push_back(loadBvh(path, import));
    printWarnings(clips.back());
    // As vary: a clip without frames has nothing to learn from (and would train a model
    // whose states come from the other clips only, silently).
    if (clips.back().motion.frameCount() < 1)
      throw std::runtime_error(path + ": the clip has no frames");
  }
  const Corpus corpus(std::move(clips));
  TrainingJob job{&corpus, args.options, {}};
  const TrainingResult result = job.run();
  saveGrammarModel(args.output, result.model);
  if (!args.vocabularyOut.empty())
    saveVocabularies(args.vocabularyOut, vocabulariesOf(result.model));
  const nlohmann::json r = report(result.model, result.seconds, corpus.frameCount());
  if (args.json)
    std::cout << r.dump(2) << "\n";
  else
    printHuman(r, args.output);
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Learn a grammar (vocabularies, transition graphs, influence diagram) from BVH clips");
  cmd->add_option("files", args->files, "BVH clips sharing one skeleton")->required();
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
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  cmd->add_flag("--force", args->force, "Write the outputs even when one is an input file");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
