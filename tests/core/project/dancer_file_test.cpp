// A clip's dancer (issue 18: dancers with a name and a colour, kept in the project): the name
// and colour round-trip, a project without them shows the defaults, and a colour that is not
// #rrggbb is refused by name.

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

class DancerFileTest : public testing::ProjectFolderTest {
 protected:
  DancerFileTest() : ProjectFolderTest("dancer") {}
};

TEST(DancerColor, OnlySixHexDigitsAfterAHash) {
  EXPECT_TRUE(isDancerColor("#e0407a"));
  EXPECT_TRUE(isDancerColor("#E0407A"));
  for (const char* bad : {"", "e0407a", "#e0407", "#e0407a0", "#g0407a", "red"})
    EXPECT_FALSE(isDancerColor(bad)) << bad;
}

TEST(DancerColor, ReadsAsRedGreenBlue) {
  const auto rgb = dancerRgb("#ff8000");
  ASSERT_TRUE(rgb.has_value());
  EXPECT_FLOAT_EQ((*rgb)[0], 1.0f);
  EXPECT_NEAR((*rgb)[1], 128.0f / 255.0f, 1e-6f);
  EXPECT_FLOAT_EQ((*rgb)[2], 0.0f);
  EXPECT_FALSE(dancerRgb("").has_value());
  EXPECT_FALSE(dancerRgb("#ff80").has_value());
}

TEST_F(DancerFileTest, RoundTripsAndIsTheDefaultWhenAbsent) {
  Project original = sampleProject(folder_ / "clips");
  original.clips[0].dancer = {"Maria", "#e0407a"};
  const fs::path file = folder_ / "dance.chaoreo";
  saveProject(file, original);
  const Project loaded = loadProject(file);
  EXPECT_EQ(loaded.clips[0].dancer, (ProjectDancer{"Maria", "#e0407a"}));
  EXPECT_EQ(loaded.clips[1].dancer, ProjectDancer{});
  nlohmann::json doc = projectToJson(original, folder_);
  EXPECT_TRUE(doc["clips"][1]["dancer"].is_null());  // no dancer written as none
  doc["clips"][0].erase("dancer");                   // a project from before the field
  writeFileAtomically(file, doc.dump(1));
  EXPECT_EQ(loadProject(file).clips[0].dancer, ProjectDancer{});
}

TEST_F(DancerFileTest, AColourThatIsNoColourIsRefusedByName) {
  nlohmann::json doc = projectToJson(sampleProject(folder_ / "clips"), folder_);
  const fs::path file = folder_ / "bad.chaoreo";
  doc["clips"][1]["dancer"] = {{"name", "Maria"}, {"color", "pink"}};
  writeFileAtomically(file, doc.dump(1));
  try {
    loadProject(file);
    ADD_FAILURE() << "a colour 'pink' was accepted";
  } catch (const FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("clips[1].dancer"));
    EXPECT_THAT(e.what(), HasSubstr("'pink' is not a colour"));
  }
  doc["clips"][1]["dancer"] = {{"name", 7}, {"color", "#ffffff"}};
  writeFileAtomically(file, doc.dump(1));
  EXPECT_THROW(loadProject(file), FileError);
  Project invalid = sampleProject(folder_ / "clips");
  invalid.clips[0].dancer.color = "#12345";
  EXPECT_THAT(invalid.validate().value_or(""), HasSubstr("dancer color = '#12345'"));
}

}  // namespace
}  // namespace chaoreo
