// Training read clip by clip from files (ClipFileSource), as `chaoreo-cli train DIR` does:
// the same model as loading everything while the corpus fits the sample; the same counts
// when it does not; deterministic; other skeletons and bad files left out and listed.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/grammar/clip_file_source.h"
#include "core/grammar/model_file.h"
#include "core/grammar/training_job.h"
#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/support/genre_corpus.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> genreFiles(const std::string& folder) {
  return collectBvhFiles({testing::corpusRoot() / folder}, false);
}

TrainingResult trainFiles(std::vector<fs::path> files, const TrainingOptions& options) {
  const ClipFileSource source(std::move(files));
  return TrainingJob{nullptr, options, {}, &source}.run();
}

TEST(StreamedTrainingTest, SameModelAsLoadingEverythingWhenTheCorpusFits) {
  for (const std::string genre : {"cmu-salsa-beemsoft", "cmu-modern-dance-iclone"}) {
    SCOPED_TRACE(genre);
    const Corpus corpus = testing::loadGenreCorpus(genre);
    TrainingOptions options;
    options.threads = 2;
    const TrainingResult loaded = TrainingJob{&corpus, options, {}}.run();
    const TrainingResult streamed = trainFiles(genreFiles(genre), options);
    EXPECT_FALSE(streamed.streamed);
    EXPECT_EQ(streamed.frames, corpus.frameCount());
    EXPECT_EQ(formatGrammarModel(streamed.model), formatGrammarModel(loaded.model));
  }
}

// A sample smaller than the corpus: the vocabularies come from the sample, every frame is
// counted in the second pass. Given the loaded model's vocabularies, the streamed counts
// must be exactly the loaded model's (transitions and influence tables alike).
TEST(StreamedTrainingTest, CountsEveryFrameWhenTheCorpusExceedsTheSample) {
  const Corpus corpus = testing::loadGenreCorpus("cmu-salsa-beemsoft");
  TrainingOptions options;
  options.threads = 2;
  const GrammarModel loaded = TrainingJob{&corpus, options, {}}.run().model;
  TrainingOptions small = options;
  small.sampleFrames = 1500;  // of 6878
  small.fixedVocabularies = vocabulariesOf(loaded);
  const TrainingResult streamed = trainFiles(genreFiles("cmu-salsa-beemsoft"), small);
  ASSERT_TRUE(streamed.streamed);
  EXPECT_EQ(streamed.sampledFrames, 1500);
  EXPECT_EQ(streamed.frames, corpus.frameCount());
  const GrammarModel& model = streamed.model;
  for (int j = 0; j < model.jointCount(); ++j) {
    SCOPED_TRACE(model.skeleton().joints[j].name);
    const auto a = loaded.graph(j).edges();
    const auto b = model.graph(j).edges();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t e = 0; e < a.size(); ++e) {
      EXPECT_EQ(a[e].from, b[e].from);
      EXPECT_EQ(a[e].to, b[e].to);
      EXPECT_EQ(a[e].count, b[e].count);
      EXPECT_EQ(a[e].weight, b[e].weight);
    }
    if (loaded.influence().parentOf(j) >= 0) {
      const auto ca = loaded.influence().counts(j);
      const auto cb = model.influence().counts(j);
      ASSERT_EQ(ca.size(), cb.size());
      for (std::size_t e = 0; e < ca.size(); ++e) {
        EXPECT_EQ(ca[e].parentState, cb[e].parentState);
        EXPECT_EQ(ca[e].childState, cb[e].childState);
        EXPECT_EQ(ca[e].count, cb[e].count);
      }
    }
    EXPECT_EQ(model.stats(j).samples, corpus.frameCount());
    EXPECT_EQ(model.stats(j).error.samples, 1500);  // measured on the sample
  }
}

TEST(StreamedTrainingTest, StreamedModelDependsOnTheSeedOnlyNotOnTheThreads) {
  TrainingOptions options;
  options.sampleFrames = 2000;
  options.vocabulary.maxStates = 60;
  options.threads = 1;
  const TrainingResult one = trainFiles(genreFiles("cmu-salsa-beemsoft"), options);
  options.threads = 2;
  const TrainingResult two = trainFiles(genreFiles("cmu-salsa-beemsoft"), options);
  ASSERT_TRUE(one.streamed);
  EXPECT_EQ(formatGrammarModel(one.model), formatGrammarModel(two.model));
  options.vocabulary.seed = 2;
  const TrainingResult other = trainFiles(genreFiles("cmu-salsa-beemsoft"), options);
  EXPECT_NE(formatGrammarModel(other.model), formatGrammarModel(two.model));
}

class StreamedTrainingFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("chaoreo_streamed_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const fs::path& relative, const std::string& text) {
    std::ofstream(dir_ / relative) << text;
    return dir_ / relative;
  }
  fs::path dir_;
};

TEST_F(StreamedTrainingFiles, LeavesOutOtherSkeletonsAndBadFilesAndListsThem) {
  const fs::path salsa = testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh");
  const fs::path dance = testing::corpusFile("cmu-modern-dance-iclone/005_16.bvh");
  const fs::path bad = write("broken.bvh", "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0\n");
  const fs::path empty = write("empty.bvh", "");
  TrainingOptions options;
  options.vocabulary.maxStates = 30;
  const TrainingResult result = trainFiles({bad, salsa, dance, empty}, options);
  EXPECT_EQ(result.model.settings().sourceFiles, (std::vector<std::string>{salsa.string()}));
  ASSERT_EQ(result.otherSkeleton.size(), 1u);
  EXPECT_EQ(result.otherSkeleton[0].clip, dance.string());
  EXPECT_NE(result.otherSkeleton[0].reason.find("100 joints"), std::string::npos)
      << result.otherSkeleton[0].reason;
  ASSERT_EQ(result.unreadable.size(), 2u);
  EXPECT_EQ(result.unreadable[0].clip, bad.string());
  // The problem names the file and the line.
  EXPECT_NE(result.unreadable[0].reason.find(bad.string() + ":5: "), std::string::npos)
      << result.unreadable[0].reason;
  EXPECT_EQ(result.unreadable[1].clip, empty.string());
  EXPECT_NE(result.unreadable[1].reason.find(empty.string()), std::string::npos);
}

TEST_F(StreamedTrainingFiles, NoReadableClipIsAnErrorListingEveryProblem) {
  const fs::path bad = write("a.bvh", "not a bvh\n");
  const fs::path empty = write("b.bvh", "");
  try {
    trainFiles({bad, empty}, {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(bad.string()), std::string::npos) << message;
    EXPECT_NE(message.find(empty.string()), std::string::npos) << message;
  }
}

TEST_F(StreamedTrainingFiles, FoldersGiveTheirBvhFilesSortedAndRecursiveTheSubfolders) {
  write("b.bvh", "");
  write("a.BVH", "");
  write("notes.txt", "");
  write("sub/c.bvh", "");
  EXPECT_EQ(collectBvhFiles({dir_}, false),
            (std::vector<fs::path>{dir_ / "a.BVH", dir_ / "b.bvh"}));
  EXPECT_EQ(collectBvhFiles({dir_}, true),
            (std::vector<fs::path>{dir_ / "a.BVH", dir_ / "b.bvh", dir_ / "sub" / "c.bvh"}));
  EXPECT_THROW(collectBvhFiles({dir_ / "missing"}, false), std::runtime_error);
}

}  // namespace
}  // namespace chaoreo
