#pragma once
// A small but complete project for the project-file tests: two clips (files created in a
// temporary folder), a model reference, one variation with transitions and a fill, edits and
// view state. `revision` changes many values so two projects are easy to tell apart.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/project/project.h"

namespace chaoreo::testing {

inline std::filesystem::path makeTempFolder(const std::string& tag) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("chaoreo-project-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline void touchFile(const std::filesystem::path& path, const std::string& text = "x") {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

inline Project sampleProject(const std::filesystem::path& clipFolder, int revision = 0,
                             int fillFrames = 3, int joints = 4) {
  Project p;
  p.clips.push_back({"salsa-a", clipFolder / "a.bvh", true, 120 + revision, joints, 0.0, {}, {}, {}});
  p.clips.push_back({"salsa-b", clipFolder / "b.bvh", false, 90, joints, 0.0, {}, {}, {}});
  p.model = {clipFolder / "grammar.chaoreo-model", true};
  p.training.errorBoundDeg = 4.5 + revision;
  p.training.maxStates = 300;
  p.training.seed = 7u + static_cast<unsigned>(revision);
  p.training.maskedJoints = {"LeftFinger", "RightFinger"};

  ProjectVariation v;
  v.name = "variation " + std::to_string(revision);
  v.sourceClip = 0;
  v.parameters.system = "lorenz";
  v.parameters.systemParameters = {10.0, 28.0, 8.0 / 3.0};
  v.parameters.perturbation = Eigen::Vector3d(0.1 * revision, -0.25, 1e-7);
  v.parameters.length = 40;
  v.parameters.mapping = "nearest2d";
  v.parameters.projection = "xz";
  for (int i = 0; i < 40; ++i) v.order.push_back(i < 20 ? i : 60 + i + revision);
  v.transitions.push_back({20, 19, 80 + revision, 0.1234567890123, true});
  ProjectFill fill;
  fill.transitionIndex = 20;
  fill.begin = 18;
  fill.end = 23;
  for (int f = 0; f < fillFrames; ++f) {
    std::vector<Eigen::Quaterniond> r;
    std::vector<Eigen::Vector3d> t;
    for (int j = 0; j < joints; ++j) {
      r.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * f + 0.01 * j + 0.001 * revision,
                                                       Eigen::Vector3d(1, 2, 3).normalized())));
      t.emplace_back(j, 0.5 * f, -1.0 / 3.0);
    }
    fill.rotations.push_back(std::move(r));
    fill.translations.push_back(std::move(t));
  }
  fill.reachedGoal = true;
  fill.cost = 12.5;
  fill.expansions = 4321;
  fill.milliseconds = 3.25;
  v.fills.push_back(std::move(fill));
  p.variations.push_back(std::move(v));

  p.vocabularyEdits.push_back({VocabularyEdit::Kind::Rename, "LeftArm", {3}, "arm up"});
  p.vocabularyEdits.push_back({VocabularyEdit::Kind::Merge, "Hips", {1, 4, 5}, ""});
  p.view.currentFrame = 17 + revision;
  p.view.activeClip = 0;
  p.view.activeVariation = 0;
  p.view.selectedTransitions = {20};
  p.view.graphJoint = "LeftArm";
  p.view.attractorProjection = "yz";
  p.view.editor = {{"camera", {{"yaw", 30.0}, {"pitch", -10.0}}}, {"revision", revision}};
  return p;
}

// A test's own folder (named after `tag` and the test, removed afterwards) holding the two
// clip files of sampleProject() in `clips/`, or in the subfolder the test names.
class ProjectFolderTest : public ::testing::Test {
 protected:
  explicit ProjectFolderTest(std::string tag, std::string clipSubfolder = "clips")
      : tag_(std::move(tag)), clipSubfolder_(std::move(clipSubfolder)) {}
  void SetUp() override {
    folder_ =
        makeTempFolder(tag_ + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    touchFile(folder_ / clipSubfolder_ / "a.bvh");
    touchFile(folder_ / clipSubfolder_ / "b.bvh");
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path folder_;

 private:
  std::string tag_;
  std::string clipSubfolder_;
};

}  // namespace chaoreo::testing
