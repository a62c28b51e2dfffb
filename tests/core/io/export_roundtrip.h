#pragma once
// Shared by the export tests: how far apart two clips' joint world positions are, joints
// matched by name, frame for frame.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/io/export_options.h"
#include "core/motion/forward_kinematics.h"
#include "core/motion/motion.h"

namespace chaoreo::testing {

// Options set field by field (designated initializers that skip optional members trip
// -Wmissing-field-initializers): exportOptions([](ExportOptions& o) { o.mesh = true; }).
template <class Set>
ExportOptions exportOptions(Set set) {
  ExportOptions options;
  set(options);
  return options;
}

// A fresh folder per test under the temporary directory, removed afterwards: where export
// tests write their files.
class ExportTestFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("chaoreo_export_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
         std::to_string(::getpid()));  // other checkouts run these tests at the same time
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

struct PositionGap {
  double worst = 0.0;  // in the expected clip's units
  std::string where;   // "joint 'hip', frame 12"
};

// Largest distance between the same joint in `expected` and `actual` over all frames; every
// joint of `expected` must exist in `actual` and both must have the same frame count.
inline PositionGap worldPositionGap(const Clip& expected, const Clip& actual) {
  PositionGap gap;
  EXPECT_EQ(expected.motion.frameCount(), actual.motion.frameCount());
  std::vector<int> match;
  for (const Joint& joint : expected.skeleton.joints) {
    const auto index = actual.skeleton.findJoint(joint.name);
    EXPECT_TRUE(index.has_value()) << "joint '" << joint.name << "' is missing after re-import";
    match.push_back(index.value_or(-1));
  }
  const int frames = std::min(expected.motion.frameCount(), actual.motion.frameCount());
  for (int f = 0; f < frames; ++f) {
    const WorldPose a =
        forwardKinematics(expected.skeleton, expected.motion.posture(expected.skeleton, f));
    const WorldPose b =
        forwardKinematics(actual.skeleton, actual.motion.posture(actual.skeleton, f));
    for (std::size_t j = 0; j < match.size(); ++j) {
      if (match[j] < 0) continue;
      const double d = (a.jointPositions[j] - b.jointPositions[match[j]]).norm();
      if (d > gap.worst) {
        gap.worst = d;
        gap.where = "joint '" + expected.skeleton.joints[j].name + "', frame " + std::to_string(f);
      }
    }
  }
  return gap;
}

}  // namespace chaoreo::testing
