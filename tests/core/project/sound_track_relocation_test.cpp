// The project's sound track: saved relative to the project, found again when the folder moves,
// kept whole (beats, offset, "1") when the file goes missing, and relocated.

#include "core/project/sound_track_relocation.h"

#include <gtest/gtest.h>

#include "core/io/file_error.h"
#include "core/project/project_file.h"
#include "tests/core/project/project_test_data.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

class SoundTrackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::makeTempFolder("sound");
    for (const char* f : {"a.bvh", "b.bvh", "grammar.chaoreo-model"})
      testing::touchFile(root_ / "dance" / f);
    testing::touchFile(root_ / "dance" / "music" / "song.flac");
    project_ = testing::sampleProject(root_ / "dance");
    ProjectSoundTrack track;
    track.path = root_ / "dance" / "music" / "song.flac";
    track.offsetSeconds = 1.0 / 3.0;
    track.oneBeat = 2;
    track.beats = {0.5, 1.0, 1.5000000000000002, 2.0};
    track.tempoBpm = 120.000001;
    track.beatSource = "tapped";
    track.durationSeconds = 183.25;
    project_.soundTrack = track;
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
  Project project_;
};

TEST_F(SoundTrackTest, RoundTripsExactly) {
  const fs::path file = root_ / "dance" / "dance.chaoreo";
  saveProject(file, project_);
  const Project loaded = loadProject(file);
  ASSERT_TRUE(loaded.soundTrack);
  EXPECT_EQ(*loaded.soundTrack, *project_.soundTrack);
  // Stored relative to the project too.
  EXPECT_NE(formatProject(project_, file.parent_path()).find("\"music/song.flac\""),
            std::string::npos);
}

TEST_F(SoundTrackTest, AProjectWithoutMusicHasNone) {
  project_.soundTrack.reset();
  const fs::path file = root_ / "dance" / "silent.chaoreo";
  saveProject(file, project_);
  EXPECT_FALSE(loadProject(file).soundTrack);
  EXPECT_NE(formatProject(project_, root_).find("\"soundTrack\": null"), std::string::npos);
}

TEST_F(SoundTrackTest, MovedFolderFindsTheMusicByItsRelativePath) {
  saveProject(root_ / "dance" / "dance.chaoreo", project_);
  fs::rename(root_ / "dance", root_ / "moved");
  const Project loaded = loadProject(root_ / "moved" / "dance.chaoreo");
  ASSERT_TRUE(loaded.soundTrack);
  EXPECT_EQ(loaded.soundTrack->path, root_ / "moved" / "music" / "song.flac");
  EXPECT_FALSE(missingSoundTrack(loaded));
}

TEST_F(SoundTrackTest, MissingMusicStillOpensWithEverythingAndCanBeRelocated) {
  saveProject(root_ / "dance" / "dance.chaoreo", project_);
  fs::remove(root_ / "dance" / "music" / "song.flac");
  Project loaded = loadProject(root_ / "dance" / "dance.chaoreo");
  ASSERT_TRUE(loaded.soundTrack);
  EXPECT_EQ(missingSoundTrack(loaded), root_ / "dance" / "music" / "song.flac");
  EXPECT_EQ(loaded.soundTrack->beats, project_.soundTrack->beats);
  EXPECT_EQ(loaded.soundTrack->oneBeat, 2);

  testing::touchFile(root_ / "elsewhere" / "song (1).flac");
  EXPECT_THROW(relocateSoundTrack(loaded, root_ / "nowhere.flac"), std::invalid_argument);
  relocateSoundTrack(loaded, root_ / "elsewhere" / "song (1).flac");
  EXPECT_FALSE(missingSoundTrack(loaded));
  saveProject(root_ / "dance" / "dance.chaoreo", loaded);
  EXPECT_EQ(loadProject(root_ / "dance" / "dance.chaoreo").soundTrack->path,
            root_ / "elsewhere" / "song (1).flac");
}

TEST_F(SoundTrackTest, MismatchedDurationIsNamed) {
  EXPECT_FALSE(relocatedSoundTrackMismatch(*project_.soundTrack, 183.5));
  const auto problem = relocatedSoundTrackMismatch(*project_.soundTrack, 60.0);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("183.2"), std::string::npos) << *problem;
}

TEST_F(SoundTrackTest, BadSoundTrackFieldsAreNamed) {
  const fs::path file = root_ / "dance" / "dance.chaoreo";
  saveProject(file, project_);
  const std::string good = formatProject(project_, file.parent_path());
  const auto expectProblem = [&](std::string text, const std::string& from, const std::string& to,
                                 const std::string& named) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    try {
      parseProject(text, file.parent_path(), file.string());
      ADD_FAILURE() << "accepted " << to;
    } catch (const FileError& e) {
      EXPECT_NE(e.problem().find(named), std::string::npos) << e.what();
    }
  };
  expectProblem(good, "\"oneBeat\": 2", "\"oneBeat\": 9", "soundTrack.oneBeat");
  expectProblem(good, "\"beatSource\": \"tapped\"", "\"beatSource\": \"guessed\"",
                "soundTrack.beatSource");
  expectProblem(good, "\"offsetSeconds\"", "\"offset\"", "soundTrack.offsetSeconds is missing");
  expectProblem(good, "[\n   0.5,\n   1.0", "[\n   1.0,\n   0.5", "soundTrack.beats[1]");
}

}  // namespace
}  // namespace chaoreo
