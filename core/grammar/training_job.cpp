#include "core/grammar/training_job.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/grammar/clip_pass.h"
#include "core/grammar/corpus_tally.h"
#include "core/grammar/joint_training.h"
#include "core/grammar/posture_sample.h"

namespace chaoreo {

namespace {

// What the first pass learns about the corpus: its skeleton (the first readable clip's), the
// joints modelled, the clips taken and the posture sample.
struct CorpusScan {
  std::optional<Skeleton> skeleton;
  JointMask mask;
  InfluenceTopology topology;
  std::vector<int> modelled;  // skeleton joints, ascending
  std::unique_ptr<PostureSample> sample;
  std::vector<bool> usable;  // per clip
  std::size_t usableCount = 0;
  std::vector<std::string> sourceFiles;
  std::vector<SkippedClip> otherSkeleton;
  std::vector<SkippedClip> unreadable;
};

// Checks the options against the corpus's skeleton, as soon as it is known (the first
// readable clip): a bad mask or vocabulary name is reported before a long read, not after.
void adoptSkeleton(CorpusScan& scan, const Skeleton& skeleton, const TrainingOptions& options) {
  const JointMask mask = JointMask::excluding(skeleton, options.maskedJoints);
  if (!mask.isModelled(0)) throw std::invalid_argument("the root joint cannot be masked out");
  for (const auto& [name, vocabulary] : options.fixedVocabularies) {
    const std::optional<int> joint = skeleton.findJoint(name);
    if (!joint) throw std::invalid_argument(fmt::format("vocabulary for unknown joint '{}'", name));
    if (!mask.isModelled(*joint)) {
      throw std::invalid_argument(fmt::format("vocabulary given for masked joint '{}'", name));
    }
    if (vocabulary.empty())
      throw std::invalid_argument(fmt::format("empty vocabulary for '{}'", name));
  }
  scan.topology = options.topology.parent.empty() ? InfluenceTopology::fromSkeleton(skeleton, mask)
                                                  : options.topology;
  scan.topology.validate(skeleton, mask);
  scan.mask = mask;
  scan.skeleton = skeleton;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (mask.isModelled(j)) scan.modelled.push_back(j);
  }
  scan.sample = std::make_unique<PostureSample>(scan.modelled, options.sampleFrames,
                                                mixSeed(options.vocabulary.seed, -1));
}

std::string noClipMessage(const CorpusScan& scan, std::size_t clipCount) {
  std::string message = fmt::format("no clip to train on (of {})", clipCount);
  for (const SkippedClip& s : scan.unreadable) message += fmt::format("\n  {}", s.reason);
  return message;
}

// Runs `task(i)` for i in [0, count) on `threads` threads (the caller's included); the first
// exception stops the others and is rethrown.
void parallelFor(int threads, std::size_t count, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr firstError;
  std::mutex mutex;
  const auto worker = [&] {
    for (;;) {
      if (failed.load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        task(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!firstError) firstError = std::current_exception();
        failed.store(true);
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (firstError) std::rethrow_exception(firstError);
}

}  // namespace

TrainingResult TrainingJob::run() const {
  const auto start = std::chrono::steady_clock::now();
  std::optional<ClipSpanSource> inMemory;
  if (corpus) inMemory.emplace(corpus->clips());
  const ClipSource* clips = corpus ? &*inMemory : source;
  if (!clips) throw std::invalid_argument("training needs a corpus");
  if (!(options.staticThresholdDeg >= 0)) {
    throw std::invalid_argument("static threshold must be >= 0 degrees");
  }
  if (options.sampleFrames < 1) throw std::invalid_argument("the sample needs at least one frame");
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int threads =
      std::max(1, options.threads > 0 ? options.threads : static_cast<int>(hardware));
  const std::size_t clipCount = clips->clipCount();

  // Pass 1, in clip order: the skeleton, the clips taken, the posture sample.
  CorpusScan scan;
  scan.usable.assign(clipCount, false);
  std::size_t done = 0;
  long long frames = 0;
  progress.report(0.0, "reading");
  ClipPass sampling;
  sampling.source = clips;
  sampling.threads = threads;
  sampling.order = ClipOrder::InOrder;
  sampling.use = [&](std::size_t i, const ClipReading* reading, const std::string& problem, int) {
    progress.check();
    ++done;
    const Clip* whole = reading ? reading->whole() : nullptr;
    if (!reading) {
      scan.unreadable.push_back({clips->clipLabel(i), problem});
    } else if (!scan.skeleton && reading->skeleton().jointCount() == 0) {
      scan.unreadable.push_back({clips->clipLabel(i), "the clip has no joints"});
    } else {
      if (!scan.skeleton) adoptSkeleton(scan, reading->skeleton(), options);
      std::optional<std::string> difference = firstDifference(*scan.skeleton, reading->skeleton());
      if (!difference && whole && whole->motion.jointCount() != scan.skeleton->jointCount()) {
        difference = fmt::format("motion has {} joints, skeleton {}", whole->motion.jointCount(),
                                 scan.skeleton->jointCount());
      }
      if (difference) {
        scan.otherSkeleton.push_back({clips->clipLabel(i), *difference});
      } else {
        scan.usable[i] = true;
        ++scan.usableCount;
        scan.sourceFiles.push_back(clips->clipLabel(i));
        scan.sample->add(*reading);
        frames += reading->frameCount();
      }
    }
    if (onClip) {
      // An unconverted reading: a frameless clip carries its warnings to the caller.
      Clip notes;
      if (reading && !whole) {
        notes.sourcePath = clips->clipLabel(i);
        notes.warnings = reading->warnings();
      }
      onClip(ClipProgress{1, done, clipCount, frames, i,
                          whole ? whole : (reading ? &notes : nullptr)});
    }
    progress.report(
        0.3 * static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(1, clipCount)),
        "reading");
  };
  sampling.run();
  if (scan.usableCount == 0) throw std::runtime_error(noClipMessage(scan, clipCount));
  const Skeleton& skeleton = *scan.skeleton;
  const PostureSample& sample = *scan.sample;
  const bool complete = sample.complete();

  // The vocabularies, joint by joint (and, for a complete sample, the graphs).
  const int n = skeleton.jointCount();
  std::vector<JointOutcome> outcomes(n);
  std::mutex mutex;  // guards jointsDone and progress reports
  std::size_t jointsDone = 0;
  const double vocabularyEnd = complete ? 0.9 : 0.6;
  progress.report(0.3, "vocabulary");
  parallelFor(
      std::min<int>(threads, std::max<int>(1, static_cast<int>(scan.modelled.size()))),
      scan.modelled.size(), [&](std::size_t slot) {
        const int j = scan.modelled[slot];
        outcomes[j] = JointTraining{j,
                                    skeleton.joints[j].name,
                                    sample.samples(slot),
                                    sample.clipFrames(),
                                    complete,
                                    frames,
                                    &options,
                                    &progress}
                          .run();
        const std::lock_guard lock(mutex);
        ++jointsDone;
        // Clamped: 0.3 + 0.6 rounds above the 0.9 the next stage starts from.
        progress.report(
            std::min(vocabularyEnd, 0.3 + (vocabularyEnd - 0.3) * static_cast<double>(jointsDone) /
                                              static_cast<double>(scan.modelled.size())),
            "vocabulary");
      });
  progress.check();

  std::vector<int> stateCounts(n, 0);
  std::vector<Vocabulary> vocabularies(n);
  std::vector<TransitionGraph> graphs(n);
  std::vector<JointTrainingStats> stats(n);
  std::vector<std::vector<std::vector<int>>> states(n);
  for (int j = 0; j < n; ++j) {
    stateCounts[j] = outcomes[j].vocabulary.size();
    vocabularies[j] = std::move(outcomes[j].vocabulary);
    graphs[j] = std::move(outcomes[j].graph);
    stats[j] = outcomes[j].stats;
    states[j] = std::move(outcomes[j].states);
  }
  InfluenceDiagram diagram;
  if (complete) {
    progress.report(0.9, "influence");
    diagram = InfluenceDiagram::fromStates(scan.topology, states, stateCounts);
  } else {
    // Pass 2, clips in any order: every frame snapped and counted.
    std::size_t counted = 0;
    long long countedFrames = 0;
    progress.report(0.6, "counting");
    CorpusTallyJob tallying;
    tallying.source = clips;
    tallying.usable = scan.usable;
    tallying.vocabularies = &vocabularies;
    tallying.topology = &scan.topology;
    tallying.selfLoops = options.transitions.selfLoops;
    tallying.threads = threads;
    tallying.progress = &progress;
    tallying.onClip = [&](std::size_t index, int clipFrames, const std::string& problem) {
      ++counted;
      if (clipFrames < 0) {
        scan.unreadable.push_back({clips->clipLabel(index), "on the second reading: " + problem});
      } else {
        countedFrames += clipFrames;
      }
      if (onClip) onClip(ClipProgress{2, counted, scan.usableCount, countedFrames, index, nullptr});
      progress.report(std::min(0.95, 0.6 + 0.35 * static_cast<double>(counted) /
                                               static_cast<double>(scan.usableCount)),
                      "counting");
    };
    const CorpusTally tally = tallying.run();
    progress.report(0.95, "influence");
    std::vector<std::vector<InfluenceDiagram::CountEntry>> influence(n);
    for (int j : scan.modelled) {
      graphs[j] =
          TransitionGraph::fromCounts(stateCounts[j], transitionCounts(tally.transitions[j]),
                                      options.transitions, outcomes[j].bridges);
      if (scan.topology.parent[j] >= 0) influence[j] = influenceCounts(tally.influence[j]);
    }
    diagram = InfluenceDiagram::fromCounts(scan.topology, influence, stateCounts);
  }

  TrainingSettings settings;
  settings.vocabulary = options.vocabulary;
  settings.transitions = options.transitions;
  settings.staticThresholdDeg = options.staticThresholdDeg;
  settings.sourceFiles = std::move(scan.sourceFiles);
  std::vector<LostLabel> lostLabels;
  for (const auto& [name, labelled] : options.carriedLabels) {
    const std::optional<int> joint = skeleton.findJoint(name);
    if (joint && scan.mask.isModelled(*joint) && options.fixedVocabularies.count(name) == 0) {
      for (LostLabel& lost :
           carryLabels(name, labelled, vocabularies[*joint], options.vocabulary.errorBoundDeg)) {
        lostLabels.push_back(std::move(lost));
      }
    } else if (!joint || !scan.mask.isModelled(*joint)) {
      Vocabulary none;  // the joint is not modelled any more: every label is lost
      for (LostLabel& lost : carryLabels(name, labelled, none, 0.0)) {
        lostLabels.push_back(std::move(lost));
      }
    }
  }
  TrainingResult result;
  result.model = GrammarModel(skeleton, scan.mask, std::move(vocabularies), std::move(graphs),
                              std::move(diagram), std::move(stats), std::move(settings));
  result.lostLabels = std::move(lostLabels);
  result.frames = frames;
  result.sampledFrames = sample.size();
  result.streamed = !complete;
  result.otherSkeleton = std::move(scan.otherSkeleton);
  result.unreadable = std::move(scan.unreadable);
  progress.report(1.0, "done");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace chaoreo
