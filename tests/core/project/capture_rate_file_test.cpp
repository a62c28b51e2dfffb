// A clip's corrected capture rate in the project file (issue 18 item 4): it round-trips, a
// project without it plays at the header's rate, and a rate that is no rate is refused by name.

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

class CaptureRateFileTest : public testing::ProjectFolderTest {
 protected:
  CaptureRateFileTest() : ProjectFolderTest("capture-rate") {}
};

TEST_F(CaptureRateFileTest, RoundTripsAndIsNoneWhenAbsent) {
  Project original = sampleProject(folder_ / "clips");
  original.clips[0].captureFps = 60.0;
  const fs::path file = folder_ / "dance.chaoreo";
  saveProject(file, original);
  const Project loaded = loadProject(file);
  EXPECT_EQ(loaded.clips[0].captureFps, 60.0);
  EXPECT_EQ(loaded.clips[1].captureFps, 0.0);  // written as null: the header's rate
  nlohmann::json doc = projectToJson(original, folder_);
  EXPECT_TRUE(doc["clips"][1]["captureFps"].is_null());
  doc["clips"][0].erase("captureFps");  // a project written before the field existed
  writeFileAtomically(file, doc.dump(1));
  EXPECT_EQ(loadProject(file).clips[0].captureFps, 0.0);
}

TEST_F(CaptureRateFileTest, ARateThatIsNoRateIsRefusedByName) {
  nlohmann::json doc = projectToJson(sampleProject(folder_ / "clips"), folder_);
  const fs::path file = folder_ / "bad.chaoreo";
  for (const double bad : {0.0, -30.0, 5000.0}) {
    doc["clips"][1]["captureFps"] = bad;
    writeFileAtomically(file, doc.dump(1));
    try {
      loadProject(file);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const FileError& e) {
      EXPECT_THAT(e.what(), HasSubstr("clips[1].captureFps")) << bad;
    }
  }
  Project invalid = sampleProject(folder_ / "clips");
  invalid.clips[0].captureFps = -1.0;
  EXPECT_THAT(invalid.validate().value_or(""), HasSubstr("captureFps = -1"));
}

}  // namespace
}  // namespace chaoreo
