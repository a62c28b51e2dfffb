// Export speed of a 10,000-frame clip per format (issue 8: under 1 s each).
// The clip is the salsa take 60_01 (2242 frames at 120 fps) repeated to 10,000 frames.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "core/io/bvh_import.h"
#include "core/io/export_clip.h"
#include "tests/support/corpus.h"

namespace {

using namespace chaoreo;

const Clip& tenThousandFrames() {
  static const Clip clip = [] {
    const Clip source = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh"));
    const int frames = 10'000;
    Clip out = source;
    out.motion = Motion(source.skeleton, frames, source.motion.frameTime());
    for (int f = 0; f < frames; ++f) {
      out.motion.setPosture(f,
                            source.motion.posture(source.skeleton, f % source.motion.frameCount()));
    }
    return out;
  }();
  return clip;
}

void exportAs(benchmark::State& state, const char* extension, bool mesh) {
  const Clip& clip = tenThousandFrames();
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / (std::string("chaoreo_bench_export") + extension);
  ExportOptions options;
  options.mesh = mesh;
  std::vector<std::filesystem::path> written;  // a .gltf's .bin is named after its content
  for (auto _ : state) {
    const ExportResult result = exportClip(clip, out, options);
    benchmark::DoNotOptimize(result.frames);
    written = result.files;
  }
  state.counters["frames"] = clip.motion.frameCount();
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(out));
  state.SetItemsProcessed(state.iterations() * clip.motion.frameCount());
  for (const auto& file : written) std::filesystem::remove(file);
}

void BM_ExportBvh(benchmark::State& state) {
  exportAs(state, ".bvh", false);
}
void BM_ExportGltf(benchmark::State& state) {
  exportAs(state, ".gltf", false);
}
void BM_ExportGlb(benchmark::State& state) {
  exportAs(state, ".glb", false);
}
void BM_ExportGlbWithMesh(benchmark::State& state) {
  exportAs(state, ".glb", true);
}

BENCHMARK(BM_ExportBvh)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportGltf)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportGlb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportGlbWithMesh)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
