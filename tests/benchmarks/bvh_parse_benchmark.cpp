// BVH parsing throughput on the largest shared corpus file, with Assimp's BVH import of the
// same bytes in the same run for comparison. Run: build/release/tests/benchmarks/bench_bvh_parse
//   --benchmark_repetitions=10 --benchmark_report_aggregates_only=true

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <vector>

#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/text_file.h"
#include "tests/support/corpus.h"

namespace {

struct Input {
  std::string path;
  std::string text;
  int frames = 0;
};

const Input& input() {
  static const Input in = [] {
    Input i;
    i.path = chaoreo::testing::largestCorpusBvh().string();
    i.text = chaoreo::readWholeFile(i.path);
    i.frames = chaoreo::parseBvh(i.text, i.path).frameCount;
    return i;
  }();
  return in;
}

void setCounters(benchmark::State& state) {
  const Input& in = input();
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(in.text.size()));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(in.frames),
                                                  benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(in.path.substr(in.path.find_last_of('/') + 1));
}

// Text to channel values (the reader).
void BM_ChaoreoParse(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state) benchmark::DoNotOptimize(chaoreo::parseBvh(in.text, in.path));
  setCounters(state);
}

// Text to quaternion clip (reader + Euler conversion + sign continuity): what Assimp does.
void BM_ChaoreoLoadClip(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state)
    benchmark::DoNotOptimize(chaoreo::clipFromBvh(chaoreo::parseBvh(in.text, in.path)));
  setCounters(state);
}

// The floor under BM_ChaoreoLoadClip: std::sin and std::cos of every non-zero Euler angle of
// the file, which the conversion must call to stay bit-identical (about half its time).
void BM_ChaoreoEulerSinCos(benchmark::State& state) {
  const Input& in = input();
  const chaoreo::BvhDocument doc = chaoreo::parseBvh(in.text, in.path);
  std::vector<double> halves;
  std::size_t column = 0;
  std::vector<bool> rotation;
  for (const chaoreo::Joint& joint : doc.skeleton.joints) {
    for (chaoreo::Channel c : joint.channels) rotation.push_back(chaoreo::isRotation(c));
  }
  for (double v : doc.values) {
    if (rotation[column] && v != 0.0) halves.push_back(v * (M_PI / 360.0));
    column = (column + 1) % rotation.size();
  }
  for (auto _ : state) {
    double sum = 0.0;
    for (double h : halves) sum += std::sin(h) + std::cos(h);
    benchmark::DoNotOptimize(sum);
  }
  setCounters(state);
  state.counters["angles"] = static_cast<double>(halves.size());
}

void BM_AssimpImport(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFileFromMemory(in.text.data(), in.text.size(), 0, "bvh");
    if (!scene) state.SkipWithError(importer.GetErrorString());
    benchmark::DoNotOptimize(scene);
  }
  setCounters(state);
}

BENCHMARK(BM_ChaoreoParse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChaoreoLoadClip)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChaoreoEulerSinCos)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AssimpImport)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
