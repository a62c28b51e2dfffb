// A clip's markers and play range in the project file: they round-trip, an older project
// without them loads with none, and ones that do not fit the clip are refused by name.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "core/project/project_file.h"
#include "tests/core/project/project_test_data.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::sampleProject;

class ClipTimelineFileTest : public testing::ProjectFolderTest {
 protected:
  ClipTimelineFileTest() : ProjectFolderTest("timeline") {}

  // The sample project with markers and a play range on its first clip (120 frames).
  Project marked() const {
    Project p = sampleProject(folder_ / "clips");
    p.clips[0].markers = {{0, "start"}, {17, "turn"}, {17, "dip (again)"}, {119, "bow"}};
    p.clips[0].playRange = ProjectPlayRange{12, 80};
    return p;
  }

  std::string problemOfLoading(const nlohmann::json& doc) const {
    const fs::path file = folder_ / "bad.chaoreo";
    writeFileAtomically(file, doc.dump(1));
    try {
      loadProject(file);
    } catch (const FileError& e) {
      EXPECT_EQ(e.path(), file.string());
      return e.what();
    }
    ADD_FAILURE() << "loading did not throw";
    return {};
  }
};

TEST_F(ClipTimelineFileTest, MarkersAndPlayRangeRoundTrip) {
  const Project original = marked();
  saveProject(folder_ / "dance.chaoreo", original);
  const Project loaded = loadProject(folder_ / "dance.chaoreo");
  ASSERT_EQ(loaded.clips.size(), 2u);
  EXPECT_EQ(loaded.clips[0].markers, original.clips[0].markers);
  ASSERT_TRUE(loaded.clips[0].playRange.has_value());
  EXPECT_EQ(*loaded.clips[0].playRange, (ProjectPlayRange{12, 80}));
  // The other clip had none and still has none.
  EXPECT_TRUE(loaded.clips[1].markers.empty());
  EXPECT_FALSE(loaded.clips[1].playRange.has_value());
}

TEST_F(ClipTimelineFileTest, OlderProjectWithoutThemLoadsWithNone) {
  nlohmann::json doc = projectToJson(marked(), folder_);
  for (nlohmann::json& clip : doc["clips"]) {
    clip.erase("markers");
    clip.erase("playRange");
  }
  writeFileAtomically(folder_ / "old.chaoreo", doc.dump(1));
  const Project old = loadProject(folder_ / "old.chaoreo");
  ASSERT_EQ(old.clips.size(), 2u);
  for (const ProjectClip& clip : old.clips) {
    EXPECT_TRUE(clip.markers.empty());
    EXPECT_FALSE(clip.playRange.has_value());
  }
  EXPECT_EQ(old.clips[0].frameCount, 120);
}

TEST_F(ClipTimelineFileTest, MarkersWrittenOutOfOrderAreSorted) {
  nlohmann::json doc = projectToJson(marked(), folder_);
  doc["clips"][0]["markers"] = {{{"frame", 50}, {"name", "b"}}, {{"frame", 3}, {"name", "a"}}};
  writeFileAtomically(folder_ / "unsorted.chaoreo", doc.dump(1));
  const Project p = loadProject(folder_ / "unsorted.chaoreo");
  EXPECT_EQ(p.clips[0].markers, (std::vector<ProjectMarker>{{3, "a"}, {50, "b"}}));
}

TEST_F(ClipTimelineFileTest, BadMarkersAndRangesAreNamed) {
  const nlohmann::json good = projectToJson(marked(), folder_);
  struct Case {
    std::string pointer;
    nlohmann::json value;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"/clips/0/markers/1/frame", 120,
       "clips[0].markers[1].frame = 120 is not one of the clip's 120 frames"},
      {"/clips/0/markers/0/frame", -1, "markers[0].frame = -1 is not one of the clip's"},
      {"/clips/0/markers/1/frame", "17", "clips[0].markers[1].frame is not an integer"},
      {"/clips/0/markers/2/name", 4, "clips[0].markers[2].name is not a string"},
      {"/clips/0/markers", "turn", "clips[0].markers is not an array"},
      {"/clips/0/playRange/out", 120, "playRange [12, 120] is not inside the clip's 120 frames"},
      {"/clips/0/playRange/in", 90, "playRange [90, 80] is not inside"},
      {"/clips/0/playRange/in", 1.5, "clips[0].playRange.in is not an integer"},
      {"/clips/0/playRange", "all", "clips[0].playRange is not an object"},
  };
  for (const Case& c : cases) {
    nlohmann::json doc = good;
    doc[nlohmann::json::json_pointer(c.pointer)] = c.value;
    EXPECT_THAT(problemOfLoading(doc), HasSubstr(c.expected)) << c.pointer;
  }
  // A marker entry with no frame.
  nlohmann::json doc = good;
  doc["clips"][0]["markers"][0].erase("frame");
  EXPECT_THAT(problemOfLoading(doc), HasSubstr("clips[0].markers[0].frame is missing"));
}

TEST_F(ClipTimelineFileTest, MarkerPastTheClipIsNotSaved) {
  Project p = marked();
  p.clips[1].markers = {{90, "past the end"}};  // the second clip has 90 frames: 0 to 89
  try {
    saveProject(folder_ / "never.chaoreo", p);
    ADD_FAILURE() << "saved a marker past the clip";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("clips[1] (\"salsa-b\"): markers[0].frame = 90 is not one of "
                                    "the clip's 90 frames"));
  }
  EXPECT_FALSE(fs::exists(folder_ / "never.chaoreo"));
}

}  // namespace
}  // namespace chaoreo
