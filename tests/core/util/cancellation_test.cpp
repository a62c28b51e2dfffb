// Long jobs stop when cancelled: they throw Cancelled (the "cancelled" result the GUI shows)
// and leave no output file behind. How fast they stop is measured by bench_cancel_latency,
// not asserted here.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "core/grammar/corpus.h"
#include "core/grammar/training_job.h"
#include "core/io/export_clip.h"
#include "core/util/progress.h"
#include "tests/core/grammar/grammar_test_clips.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

// Nothing named `path` or `path.tmp-*` (an atomic write's temporary) exists.
bool leftNothing(const fs::path& path) {
  if (fs::exists(path)) return false;
  const std::string prefix = path.filename().string() + ".tmp-";
  for (const auto& entry : fs::directory_iterator(path.parent_path())) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) return false;
  }
  return true;
}

// No .bin of `gltf` ("<stem>.bin" or "<stem>.<checksum>.bin", gltf_writer.h) nor its temporary.
bool noBinBeside(const fs::path& gltf) {
  const std::string stem = gltf.stem().string() + ".";
  for (const auto& entry : fs::directory_iterator(gltf.parent_path())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(stem, 0) == 0 && name.find(".bin") != std::string::npos) return false;
  }
  return true;
}

void removeBinsBeside(const fs::path& gltf) {
  const std::string stem = gltf.stem().string() + ".";
  for (const auto& entry : fs::directory_iterator(gltf.parent_path())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(stem, 0) == 0 && name.ends_with(".bin")) fs::remove(entry.path());
  }
}

fs::path outputPath(const std::string& extension) {
  const fs::path dir = fs::temp_directory_path() / ("chaoreo-cancel-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / ("out" + extension);
}

// Requests cancellation the first time the job reports progress past `fraction`.
struct CancelAt {
  explicit CancelAt(double after) : fraction(after) {}
  double fraction;
  std::atomic<bool> flag{false};

  Progress progress() {
    Progress p;
    p.cancelRequested = &flag;
    p.onProgress = [this](double reached, std::string_view) {
      if (reached > fraction) flag.store(true);
    };
    return p;
  }
};

class ExportCancelTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportCancelTest, CancelledBeforeStartWritesNothing) {
  const Clip clip = testing::chainClip("chain", 200);
  const fs::path out = outputPath(GetParam());
  std::atomic<bool> cancel{true};
  Progress progress;
  progress.cancelRequested = &cancel;
  EXPECT_THROW(exportClip(clip, out, {}, progress), Cancelled);
  EXPECT_TRUE(leftNothing(out));
  EXPECT_TRUE(noBinBeside(out));
}

TEST_P(ExportCancelTest, CancelledWhileWritingWritesNothing) {
  const Clip clip = testing::chainClip("chain", 200);
  const fs::path out = outputPath(GetParam());
  CancelAt cancel(0.05);
  EXPECT_THROW(exportClip(clip, out, {}, cancel.progress()), Cancelled);
  EXPECT_TRUE(cancel.flag.load());
  EXPECT_TRUE(leftNothing(out));
  EXPECT_TRUE(noBinBeside(out));
  // The same export, not cancelled, does write: the test above is not vacuous.
  exportClip(clip, out);
  EXPECT_TRUE(fs::exists(out));
  fs::remove(out);
  if (GetParam() == ".gltf") {
    EXPECT_FALSE(noBinBeside(out)) << "the .bin is written";
  }
  removeBinsBeside(out);
}

INSTANTIATE_TEST_SUITE_P(Formats, ExportCancelTest, ::testing::Values(".bvh", ".gltf", ".glb"),
                         [](const auto& param) { return param.param.substr(1); });

TEST(TrainingCancelTest, CancelledTrainingThrowsCancelled) {
  const Corpus corpus({testing::chainClip("a", 300), testing::chainClip("b", 300, 7.0)});
  for (int threads : {1, 2}) {
    CancelAt cancel(0.0);
    TrainingOptions options;
    options.threads = threads;
    EXPECT_THROW(TrainingJob({&corpus, options, cancel.progress()}).run(), Cancelled)
        << threads << " threads";
    EXPECT_TRUE(cancel.flag.load());
  }
}

}  // namespace
}  // namespace chaoreo
