// In-betweening search speed: fill a 60-frame gap between random pairs of training postures
// (search + states to motion), with the median over the pairs, the share bridged and peak
// memory as counters. Run: build/release/tests/benchmarks/bench_search
// Each benchmark trains its grammar once (not timed), then times every pair once.
// BM_Fill60*: the body-state search and fillGapFromStatePath (issue 4). BM_ExemplarFill60*:
// the default fill (exemplar_fill.h: observed walks per joint, seams), with the frame before
// the start as context; "bridged" = every moving joint got an observed walk.

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <random>

#include "core/grammar/corpus.h"
#include "core/grammar/training_job.h"
#include "core/inbetween/exemplar_fill.h"
#include "core/inbetween/state_path_fill.h"
#include "core/io/bvh_import.h"
#include "core/search/body_state_search.h"
#include "core/search/bounded_node_store.h"
#include "tests/support/corpus.h"

namespace {

using namespace chaoreo;

constexpr int kPairs = 200;
constexpr int kGapFrames = 60;

struct Trained {
  Corpus corpus;
  GrammarModel model;
  ExemplarLibrary library;
};

const Trained& trained(const std::vector<std::string>& files) {
  static std::map<std::vector<std::string>, std::unique_ptr<Trained>> cache;
  auto& slot = cache[files];
  if (!slot) {
    std::vector<Clip> clips;
    for (const auto& f : files) clips.push_back(loadBvh(testing::corpusFile(f)));
    Corpus corpus(std::move(clips));
    GrammarModel model = TrainingJob{&corpus, {}, {}}.run().model;
    ExemplarLibrary library(model, corpus.clips());
    slot =
        std::make_unique<Trained>(Trained{std::move(corpus), std::move(model), std::move(library)});
  }
  return *slot;
}

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

void fillSixtyFrames(benchmark::State& state, const std::vector<std::string>& files,
                     bool exemplar) {
  const Trained& t = trained(files);
  const Skeleton& skeleton = t.model.skeleton();
  std::mt19937 random(2024);
  struct Pair {
    int fromClip, fromFrame, toClip, toFrame;
  };
  std::vector<Pair> pairs;
  const auto& clips = t.corpus.clips();
  std::uniform_int_distribution<int> pickClip(0, static_cast<int>(clips.size()) - 1);
  for (int i = 0; i < kPairs; ++i) {
    const int a = pickClip(random);
    const int b = pickClip(random);
    pairs.push_back(
        {a, std::uniform_int_distribution<int>(1, clips[a].motion.frameCount() - 1)(random), b,
         std::uniform_int_distribution<int>(0, clips[b].motion.frameCount() - 1)(random)});
  }
  std::vector<double> ms;
  std::vector<double> cpuMs;  // this thread's CPU time: what an idle machine's wall time would be
  std::vector<double> expansions;
  std::map<std::string, int> stops;
  int bridged = 0;
  int relaxed = 0;
  int peakNodes = 0;
  for (auto _ : state) {
    ms.clear();
    cpuMs.clear();
    expansions.clear();
    stops.clear();
    bridged = 0;
    relaxed = 0;
    for (const Pair& p : pairs) {
      const auto began = std::chrono::steady_clock::now();
      const double cpuBegan = threadCpuMs();
      const Clip& from = clips[p.fromClip];
      const Clip& to = clips[p.toClip];
      if (exemplar) {
        Motion motion(skeleton, kGapFrames + 3, from.motion.frameTime());
        motion.setPosture(0, from.motion.posture(skeleton, p.fromFrame - 1));
        motion.setPosture(1, from.motion.posture(skeleton, p.fromFrame));
        motion.setPosture(kGapFrames + 2, to.motion.posture(skeleton, p.toFrame));
        const ExemplarFillResult made = fillGapFromExemplars(
            t.model, t.library, motion, {.before = 1, .after = kGapFrames + 2});
        benchmark::DoNotOptimize(motion.rotation(0, kGapFrames / 2));
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began)
                .count());
        cpuMs.push_back(threadCpuMs() - cpuBegan);
        expansions.push_back(0.0);
        if (made.unmatchedJoints == 0)
          ++bridged;
        else
          ++stops["joints without an observed walk"];
        continue;
      }
      BodyStateSearch search{
          .model = &t.model,
          .start = t.model.snapPosture(from.motion.posture(skeleton, p.fromFrame)),
          .goal = t.model.snapPosture(to.motion.posture(skeleton, p.toFrame))};
      search.settings.exactSteps = kGapFrames + 1;
      const SearchResult r = search.run();
      Motion motion(skeleton, kGapFrames + 2, from.motion.frameTime());
      motion.setPosture(0, from.motion.posture(skeleton, p.fromFrame));
      motion.setPosture(kGapFrames + 1, to.motion.posture(skeleton, p.toFrame));
      fillGapFromStatePath(t.model, r.path, motion, {.before = 0, .after = kGapFrames + 1});
      benchmark::DoNotOptimize(motion.rotation(0, kGapFrames / 2));
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began)
              .count());
      cpuMs.push_back(threadCpuMs() - cpuBegan);
      expansions.push_back(static_cast<double>(r.expansions));
      peakNodes = std::max(peakNodes, r.peakNodes);
      if (r.relaxedInfluence) ++relaxed;
      if (r.reachedGoal)
        ++bridged;
      else
        ++stops[std::string(searchStopName(r.stop)) + ": " + r.reason];
    }
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["median_ms"] = percentile(ms, 0.5);
  state.counters["p90_ms"] = percentile(ms, 0.9);
  state.counters["median_cpu_ms"] = percentile(cpuMs, 0.5);
  state.counters["p90_cpu_ms"] = percentile(cpuMs, 0.9);
  state.counters["max_cpu_ms"] = percentile(cpuMs, 1.0);
  state.counters["max_ms"] = percentile(ms, 1.0);
  state.counters["bridged_%"] = 100.0 * bridged / kPairs;
  state.counters["relaxed_%"] = 100.0 * relaxed / kPairs;
  state.counters["median_expansions"] = percentile(expansions, 0.5);
  state.counters["max_peak_nodes"] = peakNodes;
  // Node bookkeeping + one compact state (2 bytes per active joint) + the index entry, per node.
  const double activeJoints = static_cast<double>(t.model.modelledJoints().size());
  state.counters["max_search_MiB"] =
      peakNodes * (sizeof(BoundedNodeStore::Node) + 2.0 * activeJoints + 40.0) / (1024.0 * 1024.0);
  state.counters["process_peak_RSS_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  state.SetLabel(std::to_string(kPairs) + " pairs, " + std::to_string(kGapFrames) + "-frame gap");
  for (const auto& [why, count] : stops)
    std::cerr << "  not bridged x" << count << ": " << why << "\n";
}

const std::vector<std::string> kModernDance{
    "cmu-modern-dance-iclone/005_02.bvh", "cmu-modern-dance-iclone/005_11.bvh",
    "cmu-modern-dance-iclone/005_16.bvh", "cmu-modern-dance-iclone/005_17.bvh"};
const std::vector<std::string> kSalsa{"cmu-salsa-beemsoft/60_01_scaled.bvh",
                                      "cmu-salsa-beemsoft/61_01_scaled.bvh"};

void BM_Fill60ModernDance(benchmark::State& state) {
  fillSixtyFrames(state, kModernDance, false);
}
BENCHMARK(BM_Fill60ModernDance)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Fill60Salsa(benchmark::State& state) {
  fillSixtyFrames(state, kSalsa, false);
}
BENCHMARK(BM_Fill60Salsa)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ExemplarFill60ModernDance(benchmark::State& state) {
  fillSixtyFrames(state, kModernDance, true);
}
BENCHMARK(BM_ExemplarFill60ModernDance)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ExemplarFill60Salsa(benchmark::State& state) {
  fillSixtyFrames(state, kSalsa, true);
}
BENCHMARK(BM_ExemplarFill60Salsa)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
