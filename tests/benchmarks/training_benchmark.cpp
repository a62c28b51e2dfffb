// Training throughput (joint-samples per second) on the shared corpus. Salsa and modern dance
// have different skeletons, so they are two corpora; BM_TrainBothGenres trains both, one after
// the other, which is the "salsa + modern dance" figure in the README. Clips are loaded once,
// outside the timing: this measures training, not BVH parsing (see bench_bvh_parse).
// Arg = worker threads.

#include <benchmark/benchmark.h>

#include "core/grammar/training_job.h"
#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/support/genre_corpus.h"

namespace {

using namespace chaoreo;

const Corpus& salsa() {
  static const Corpus corpus = testing::loadGenreCorpus("cmu-salsa-beemsoft");
  return corpus;
}
const Corpus& modernDance() {
  static const Corpus corpus = testing::loadGenreCorpus("cmu-modern-dance-iclone");
  return corpus;
}

double jointSamples(const Corpus& corpus) {
  return static_cast<double>(corpus.frameCount()) * corpus.skeleton().jointCount();
}

void train(benchmark::State& state, std::vector<const Corpus*> corpora) {
  TrainingOptions options;
  options.threads = static_cast<int>(state.range(0));
  double samples = 0;
  for (const Corpus* c : corpora) samples += jointSamples(*c);
  for (auto _ : state) {
    for (const Corpus* c : corpora) {
      TrainingResult result = TrainingJob{c, options, {}}.run();
      benchmark::DoNotOptimize(result);
    }
  }
  state.counters["joint_samples"] = samples;
  state.counters["joint_samples_per_s"] =
      benchmark::Counter(samples, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_TrainSalsa(benchmark::State& state) {
  train(state, {&salsa()});
}
void BM_TrainModernDance(benchmark::State& state) {
  train(state, {&modernDance()});
}
void BM_TrainBothGenres(benchmark::State& state) {
  train(state, {&salsa(), &modernDance()});
}

BENCHMARK(BM_TrainSalsa)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrainModernDance)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrainBothGenres)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
