#include "core/project/project_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "tests/core/project/project_test_data.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::sampleProject;
using testing::touchFile;

std::string problemOfLoading(const fs::path& path) {
  try {
    loadProject(path);
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), path.string());
    return e.what();
  }
  ADD_FAILURE() << "loading " << path << " did not throw";
  return {};
}

class ProjectFileTest : public testing::ProjectFolderTest {
 protected:
  ProjectFileTest() : ProjectFolderTest("") {}
};

TEST_F(ProjectFileTest, RoundTripKeepsEveryField) {
  const Project original = sampleProject(folder_ / "clips", 2);
  const fs::path file = folder_ / "dance.chaoreo";
  saveProject(file, original);
  const Project loaded = loadProject(file);

  ASSERT_EQ(loaded.clips.size(), 2u);
  EXPECT_EQ(loaded.clips[0].path, folder_ / "clips" / "a.bvh");
  EXPECT_EQ(loaded.clips[0].frameCount, 122);
  EXPECT_TRUE(loaded.clips[0].inCorpus);
  EXPECT_FALSE(loaded.clips[1].inCorpus);
  EXPECT_EQ(loaded.model.path, original.model.path);
  EXPECT_TRUE(loaded.model.ownedByProject);
  EXPECT_EQ(loaded.training.seed, 9u);
  EXPECT_EQ(loaded.training.maskedJoints, original.training.maskedJoints);
  ASSERT_EQ(loaded.variations.size(), 1u);
  const ProjectVariation& v = loaded.variations[0];
  EXPECT_EQ(v.parameters, original.variations[0].parameters);
  EXPECT_EQ(v.order, original.variations[0].order);
  EXPECT_EQ(v.transitions, original.variations[0].transitions);
  ASSERT_EQ(v.fills.size(), 1u);
  const ProjectFill& fill = v.fills[0];
  const ProjectFill& originalFill = original.variations[0].fills[0];
  ASSERT_EQ(fill.frameCount(), originalFill.frameCount());
  for (int f = 0; f < fill.frameCount(); ++f) {
    for (std::size_t j = 0; j < fill.rotations[f].size(); ++j) {
      // Bit-exact: JSON numbers are written with round-trip precision.
      EXPECT_EQ(fill.rotations[f][j].coeffs(), originalFill.rotations[f][j].coeffs());
      EXPECT_EQ(fill.translations[f][j], originalFill.translations[f][j]);
    }
  }
  EXPECT_EQ(fill.expansions, 4321);
  EXPECT_EQ(loaded.vocabularyEdits, original.vocabularyEdits);
  EXPECT_EQ(loaded.view.currentFrame, 19);
  EXPECT_EQ(loaded.view.selectedTransitions, std::vector<int>{20});
  EXPECT_EQ(loaded.view.editor, original.view.editor);
  // And nothing else was lost: the documents are identical.
  EXPECT_EQ(projectToJson(loaded, folder_), projectToJson(original, folder_));
}

TEST_F(ProjectFileTest, NoVariationLengthRoundTripsAsNull) {
  Project p = sampleProject(folder_ / "clips");
  p.variations[0].parameters.length.reset();
  saveProject(folder_ / "p.chaoreo", p);
  EXPECT_FALSE(loadProject(folder_ / "p.chaoreo").variations[0].parameters.length.has_value());
}

TEST_F(ProjectFileTest, FolderMovedTogetherWithItsClipsStillFindsThem) {
  saveProject(folder_ / "dance.chaoreo", sampleProject(folder_ / "clips"));
  const fs::path moved = folder_.string() + "-moved";
  fs::remove_all(moved);
  fs::rename(folder_, moved);
  const Project loaded = loadProject(moved / "dance.chaoreo");
  fs::rename(moved, folder_);
  EXPECT_EQ(loaded.clips[0].path, moved / "clips" / "a.bvh");
  EXPECT_EQ(loaded.clips[1].path, moved / "clips" / "b.bvh");
}

TEST_F(ProjectFileTest, NewerVersionIsRejectedWithAClearMessage) {
  nlohmann::json doc = projectToJson(sampleProject(folder_ / "clips"), folder_);
  doc["version"] = kProjectFormatVersion + 1;
  writeFileAtomically(folder_ / "new.chaoreo", doc.dump());
  EXPECT_THAT(problemOfLoading(folder_ / "new.chaoreo"),
              HasSubstr("newer Chaoreo (project format version 2; this build reads up to 1)"));
}

TEST_F(ProjectFileTest, NotAProjectIsRejected) {
  writeFileAtomically(folder_ / "other.chaoreo", R"({"format": "something-else", "version": 1})");
  EXPECT_THAT(problemOfLoading(folder_ / "other.chaoreo"), HasSubstr("not a Chaoreo project"));
  writeFileAtomically(folder_ / "array.chaoreo", "[1, 2, 3]");
  EXPECT_THAT(problemOfLoading(folder_ / "array.chaoreo"), HasSubstr("not a Chaoreo project"));
}

TEST_F(ProjectFileTest, EveryTruncationIsRejectedNeverCrashes) {
  const std::string text = formatProject(sampleProject(folder_ / "clips"), folder_);
  const fs::path file = folder_ / "cut.chaoreo";
  // Every prefix would be slow; a prime stride still cuts inside every kind of token.
  for (std::size_t length = 0; length + 1 < text.size(); length += 37) {
    writeFileAtomically(file, std::string_view(text).substr(0, length));
    const std::string problem = problemOfLoading(file);
    EXPECT_THAT(problem, HasSubstr("truncated")) << "cut at " << length;
  }
}

TEST_F(ProjectFileTest, CorruptJsonNamesTheLine) {
  std::string text = formatProject(sampleProject(folder_ / "clips"), folder_);
  const std::size_t at = text.find("\"order\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "@@");
  writeFileAtomically(folder_ / "bad.chaoreo", text);
  try {
    loadProject(folder_ / "bad.chaoreo");
    FAIL() << "corrupt file loaded";
  } catch (const FileError& e) {
    const int expectedLine =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    EXPECT_EQ(e.line(), expectedLine);
    EXPECT_THAT(e.problem(), HasSubstr("corrupt JSON"));
  }
}

TEST_F(ProjectFileTest, MistypedOrMissingFieldsAreNamed) {
  const nlohmann::json good = projectToJson(sampleProject(folder_ / "clips"), folder_);
  struct Case {
    std::string pointer;
    nlohmann::json value;  // null: erase the field
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"/clips/1/frameCount", "many", "clips[1].frameCount is not an integer"},
      {"/variations/0/order/3", 2.5, "variations[0].order[3] is not an integer"},
      {"/variations/0/sourceClip", 5, "source clip 5 does not exist"},
      {"/variations/0/fills/0/end", 400, "are not inside the variation's 40 frames"},
      {"/variations/0/fills/0/rotations/1/2", 7.0, "is not a unit quaternion"},
      {"/variations/0/parameters/step", nullptr, "variations[0].parameters.step is missing"},
      {"/vocabularyEdits/0/kind", "explode", "is not rename, delete or merge"},
      {"/view/editor", 3, "view.editor is not an object"},
      {"/training/seed", -1, "training.seed = -1 is out of range"},
  };
  for (const Case& c : cases) {
    nlohmann::json doc = good;
    const nlohmann::json::json_pointer pointer(c.pointer);
    if (c.value.is_null()) {
      doc[pointer.parent_pointer()].erase(pointer.back());
    } else {
      doc[pointer] = c.value;
    }
    writeFileAtomically(folder_ / "field.chaoreo", doc.dump(1));
    EXPECT_THAT(problemOfLoading(folder_ / "field.chaoreo"), HasSubstr(c.expected)) << c.pointer;
  }
}

TEST_F(ProjectFileTest, ProjectsWrittenBeforePlacementAndFillDetailsLoadAsBefore) {
  Project p = sampleProject(folder_ / "clips");
  p.variations[0].fills[0].method = "interpolation";
  p.variations[0].fills[0].observedSteps = 5;
  p.variations[0].fills[0].bridgedSteps = 2;
  p.variations[0].fills[0].shift = Eigen::Vector3d(0.25, 0.0, -1.5);
  saveProject(folder_ / "new.chaoreo", p);
  const Project reread = loadProject(folder_ / "new.chaoreo");
  EXPECT_EQ(reread.variations[0].parameters.placement, "travel");
  EXPECT_EQ(reread.variations[0].fills[0].method, "interpolation");
  EXPECT_EQ(reread.variations[0].fills[0].bridgedSteps, 2);
  EXPECT_EQ(reread.variations[0].fills[0].shift, p.variations[0].fills[0].shift);

  // The same document as an older version wrote it: no placement, mode, shift or step counts.
  nlohmann::json doc = projectToJson(p, folder_);
  doc["variations"][0]["parameters"].erase("placement");
  nlohmann::json& fill = doc["variations"][0]["fills"][0];
  fill.erase("mode");
  fill.erase("shift");
  for (const char* key : {"method", "observedSteps", "bridgedSteps"}) fill["search"].erase(key);
  writeFileAtomically(folder_ / "old.chaoreo", doc.dump(1));
  const Project old = loadProject(folder_ / "old.chaoreo");
  // Its variations were played with every root as captured, and its fills were made so.
  EXPECT_EQ(old.variations[0].parameters.placement, "absolute");
  EXPECT_EQ(old.variations[0].fills[0].method, "search");
  EXPECT_EQ(old.variations[0].fills[0].bridgedSteps, 0);
  EXPECT_TRUE(old.variations[0].fills[0].shift.isZero());

  // A mode that contradicts the frames is named.
  fill["mode"] = "insert";
  writeFileAtomically(folder_ / "bad.chaoreo", doc.dump(1));
  EXPECT_THAT(problemOfLoading(folder_ / "bad.chaoreo"),
              HasSubstr("does not match frames [18, 23)"));
}

TEST_F(ProjectFileTest, InvalidProjectIsNotSavedAndTheOldFileIsKept) {
  const fs::path file = folder_ / "keep.chaoreo";
  saveProject(file, sampleProject(folder_ / "clips", 1));
  const std::string before = readWholeFile(file);
  Project broken = sampleProject(folder_ / "clips", 2);
  broken.variations[0].sourceClip = 9;
  EXPECT_THROW(saveProject(file, broken), FileError);
  EXPECT_EQ(readWholeFile(file), before);
}

TEST_F(ProjectFileTest, StaleTemporariesOfDeadSavesAreRemoved) {
  const fs::path file = folder_ / "t.chaoreo";
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // now `child` names no process
  touchFile(file.string() + ".tmp-" + std::to_string(child));
  touchFile(file.string() + ".tmp-" + std::to_string(::getpid()));  // a save in progress
  touchFile(file.string() + ".tmp-notapid");
  EXPECT_EQ(removeStaleSaveTemporaries(file), 1);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp-" + std::to_string(child)));
  EXPECT_TRUE(fs::exists(file.string() + ".tmp-" + std::to_string(::getpid())));
  EXPECT_TRUE(fs::exists(file.string() + ".tmp-notapid"));
}

}  // namespace
}  // namespace chaoreo
