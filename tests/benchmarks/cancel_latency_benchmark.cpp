// Cancel latency of the long jobs (issue 9: each must stop within 100 ms): the job runs on a
// worker thread on real corpus data; after a delay the benchmark sets the cancel flag and
// times how long the job takes to return. Each iteration is one cancellation (manual time =
// latency), at a delay that cycles through the job's stages. Counters: median_ms and max_ms
// of the latencies, finished_first = runs that ended before the cancel (not counted).
// Run: build/grammar/tests/benchmarks/bench_cancel_latency --benchmark_repetitions=3

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/grammar/corpus.h"
#include "core/grammar/training_job.h"
#include "core/io/bvh_import.h"
#include "core/io/export_clip.h"
#include "core/motion/motion.h"
#include "core/search/body_state_search.h"
#include "core/util/progress.h"
#include "core/variation/transition_smoothing.h"
#include "tests/support/corpus.h"
#include "tests/support/genre_corpus.h"

namespace {

using namespace chaoreo;
using Clock = std::chrono::steady_clock;

// Runs `job` with a cancellable Progress and cancels it `delay` after the start. Returns the
// time from the cancel request to the job's return, or nullopt when the job had already
// returned. `job` returns whether it stopped because it was cancelled (or throws Cancelled).
std::optional<double> cancelLatencyMs(std::chrono::milliseconds delay,
                                      const std::function<bool(const Progress&)>& job) {
  std::atomic<bool> cancel{false};
  std::atomic<bool> returned{false};
  Clock::time_point end;
  bool stoppedByCancel = false;
  std::thread worker([&] {
    Progress progress;
    progress.cancelRequested = &cancel;
    try {
      stoppedByCancel = job(progress);
    } catch (const Cancelled&) {
      stoppedByCancel = true;
    }
    end = Clock::now();
    returned.store(true);
  });
  std::this_thread::sleep_for(delay);
  const bool alreadyDone = returned.load();
  const Clock::time_point requested = Clock::now();
  cancel.store(true);
  worker.join();
  if (alreadyDone || !stoppedByCancel) return std::nullopt;
  return std::chrono::duration<double, std::milli>(end - requested).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

void measure(benchmark::State& state, const std::vector<int>& delaysMs,
             const std::function<bool(const Progress&)>& job) {
  std::vector<double> latencies;
  int finishedFirst = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto delay = std::chrono::milliseconds(delaysMs[i++ % delaysMs.size()]);
    const std::optional<double> ms = cancelLatencyMs(delay, job);
    if (ms) {
      latencies.push_back(*ms);
      state.SetIterationTime(*ms / 1000.0);
    } else {
      ++finishedFirst;
      state.SetIterationTime(0.0);
    }
  }
  state.counters["median_ms"] = median(latencies);
  state.counters["max_ms"] =
      latencies.empty() ? 0.0 : *std::max_element(latencies.begin(), latencies.end());
  state.counters["finished_first"] = finishedFirst;
}

const Corpus& salsa() {
  static const Corpus corpus = testing::loadGenreCorpus("cmu-salsa-beemsoft");
  return corpus;
}

const Corpus& modernDance() {
  static const Corpus corpus = testing::loadGenreCorpus("cmu-modern-dance-iclone");
  return corpus;
}

const GrammarModel& modernDanceModel() {
  static const GrammarModel model = TrainingJob{&modernDance(), {}, {}}.run().model;
  return model;
}

// Salsa 60_01 repeated to 10,000 frames, as bench_export.
const Clip& tenThousandFrames() {
  static const Clip clip = [] {
    const Clip source = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh"));
    Clip out = source;
    out.motion = Motion(source.skeleton, 10'000, source.motion.frameTime());
    for (int f = 0; f < out.motion.frameCount(); ++f) {
      out.motion.setPosture(f,
                            source.motion.posture(source.skeleton, f % source.motion.frameCount()));
    }
    return out;
  }();
  return clip;
}

// A searching budget large enough that only cancellation stops the job early.
SearchSettings unboundedSearch() {
  SearchSettings settings;
  settings.maxExpansions = 1'000'000'000;
  settings.timeLimitMs = 0.0;
  settings.maxNodes = 2'000'000;
  settings.strategy = SearchStrategy::AStar;  // slower than the default, so it is still running
  return settings;
}

void BM_CancelTrainingSalsa(benchmark::State& state) {
  const Corpus& corpus = salsa();
  TrainingOptions options;
  options.threads = static_cast<int>(state.range(0));
  measure(state, {20, 100, 300, 600}, [&](const Progress& progress) {
    benchmark::DoNotOptimize(TrainingJob{&corpus, options, progress}.run());
    return false;
  });
}

void BM_CancelSearchModernDance(benchmark::State& state) {
  const GrammarModel& model = modernDanceModel();
  const auto& clips = modernDance().clips();
  const Skeleton& skeleton = model.skeleton();
  const std::vector<int> start = model.snapPosture(clips[0].motion.posture(skeleton, 10));
  const std::vector<int> goal =
      model.snapPosture(clips[2].motion.posture(skeleton, clips[2].motion.frameCount() / 2));
  measure(state, {5, 20, 50, 100}, [&](const Progress& progress) {
    BodyStateSearch search;
    search.model = &model;
    search.start = start;
    search.goal = goal;
    search.settings = unboundedSearch();
    search.settings.exactSteps = 121;
    search.progress = progress;
    return search.run().stop == SearchStop::Cancelled;
  });
}

void BM_CancelSmoothingModernDance(benchmark::State& state) {
  const GrammarModel& model = modernDanceModel();
  const auto& clips = modernDance().clips();
  // A jarring seam: 120 frames of one take, then 120 of another.
  Clip played = clips[0];
  played.motion = Motion(played.skeleton, 240, clips[0].motion.frameTime());
  for (int f = 0; f < 240; ++f) {
    const Clip& from = f < 120 ? clips[0] : clips[2];
    played.motion.setPosture(f, from.motion.posture(from.skeleton, f < 120 ? f : f + 200));
  }
  measure(state, {5, 20, 50, 100}, [&](const Progress& progress) {
    TransitionSmoothingJob job;
    job.model = &model;
    job.played = &played;
    job.transitionIndex = 120;
    job.options.length = FillLength::frames(120);
    job.options.search = unboundedSearch();
    // The state-path fill searches for all 120 frames: the long search a Cancel must stop.
    job.options.method = FillMethod::StatePath;
    job.progress = progress;
    benchmark::DoNotOptimize(job.run());
    return false;
  });
}

void exportCancel(benchmark::State& state, const char* extension) {
  const Clip& clip = tenThousandFrames();
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / (std::string("chaoreo_bench_cancel") + extension);
  measure(state, {10, 50, 150, 300}, [&](const Progress& progress) {
    benchmark::DoNotOptimize(exportClip(clip, out, {}, progress));
    return false;
  });
  // The .gltf's .bin is named after its content (<stem>.<checksum>.bin): every file of the stem.
  const std::string stem = out.stem().string() + ".";
  std::vector<std::filesystem::path> ours;
  for (const auto& entry : std::filesystem::directory_iterator(out.parent_path())) {
    if (entry.path().filename().string().starts_with(stem)) ours.push_back(entry.path());
  }
  for (const auto& file : ours) std::filesystem::remove(file);
}

void BM_CancelExportBvh(benchmark::State& state) {
  exportCancel(state, ".bvh");
}
void BM_CancelExportGlb(benchmark::State& state) {
  exportCancel(state, ".glb");
}

BENCHMARK(BM_CancelTrainingSalsa)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(8)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CancelSearchModernDance)
    ->Iterations(8)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CancelSmoothingModernDance)
    ->Iterations(8)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CancelExportBvh)->Iterations(8)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CancelExportGlb)->Iterations(8)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
