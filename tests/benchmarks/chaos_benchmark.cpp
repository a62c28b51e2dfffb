// Chaotic variation and its 2D Voronoi plot geometry, for 1000- and 9000-posture sequences
// (Bradley & Stuart took 18 s and 156 s on an HP9000/735). The sequence is a real modern-dance
// clip from the corpus, tiled to the length. Run:
//   build/release/tests/benchmarks/bench_chaos --benchmark_repetitions=10
//     --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <map>
#include <numeric>

#include "core/chaos/projection.h"
#include "core/chaos/voronoi_cells.h"
#include "core/io/bvh_import.h"
#include "core/variation/variation.h"
#include "tests/support/corpus.h"

namespace {

using namespace chaoreo;

const Clip& tiledClip(int frames) {
  static std::map<int, Clip> clips;
  auto it = clips.find(frames);
  if (it != clips.end()) return it->second;
  const Clip dance = loadBvh(testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh"));
  std::vector<int> order(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) order[i] = i % dance.motion.frameCount();
  return clips.emplace(frames, playOrder(dance, order)).first->second;
}

// Reference and perturbed trajectories, k-d tree, one lookup per output frame.
void BM_VariationOrder(benchmark::State& state) {
  const int postures = static_cast<int>(state.range(0));
  const VariationSettings settings;
  for (auto _ : state) benchmark::DoNotOptimize(variationOrder(postures, settings));
}

// The whole variation job: the order, then every abrupt transition scored on the clip.
void BM_Variation(benchmark::State& state) {
  const Clip& clip = tiledClip(static_cast<int>(state.range(0)));
  const VariationSettings settings;
  std::size_t transitions = 0;
  for (auto _ : state) {
    const Variation v = makeVariation(clip, settings);
    transitions = v.transitions.size();
    benchmark::DoNotOptimize(v);
  }
  state.counters["transitions"] = static_cast<double>(transitions);
}

// The variation plus the output motion (the frames copied in the new order).
void BM_VariationWithMotion(benchmark::State& state) {
  const Clip& clip = tiledClip(static_cast<int>(state.range(0)));
  const VariationSettings settings;
  for (auto _ : state) {
    const Variation v = makeVariation(clip, settings);
    benchmark::DoNotOptimize(playOrder(clip, v.order));
  }
}

// The plot: reference points projected on x-y, Voronoi diagram, every cell clipped to the box.
void BM_Voronoi(benchmark::State& state) {
  const int postures = static_cast<int>(state.range(0));
  VariationSettings settings;
  settings.perturbation.setZero();
  const auto reference = variationOrder(postures, settings).reference;
  for (auto _ : state) {
    const auto points = project(reference, Projection::XY);
    benchmark::DoNotOptimize(buildVoronoiCells(points, paddedBounds(points)));
  }
}

BENCHMARK(BM_VariationOrder)->Arg(1000)->Arg(9000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Variation)->Arg(1000)->Arg(9000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VariationWithMotion)->Arg(1000)->Arg(9000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Voronoi)->Arg(1000)->Arg(9000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
