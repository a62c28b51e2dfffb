#include "core/io/bvh_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/cut_motion_error.h"
#include "core/io/file_error.h"

namespace chaoreo {
namespace {

using ::testing::HasSubstr;

constexpr const char* kMinimal =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n  JOINT Chest\n  {\n    OFFSET 0 5 0\n    CHANNELS 3 "
    "Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.033333\n0 0 0 0 0 0 0 0 0\n1 2 3 4 5 6 7 8 9\n";

TEST(BvhReader, ReadsMinimalFile) {
  const BvhDocument doc = parseBvh(kMinimal, "min.bvh");
  ASSERT_EQ(doc.skeleton.jointCount(), 2);
  EXPECT_EQ(doc.skeleton.joints[1].parent, 0);
  EXPECT_EQ(doc.skeleton.endSites.size(), 1u);
  EXPECT_EQ(doc.frameCount, 2);
  EXPECT_DOUBLE_EQ(doc.value(1, 8), 9.0);
  EXPECT_TRUE(doc.warnings.empty());
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size()) s.replace(pos, from.size(), to);
  return s;
}

TEST(BvhReader, LineEndingsAndWhitespaceDoNotMatter) {
  const BvhDocument lf = parseBvh(kMinimal, "lf.bvh");
  const std::string crlf = replaceAll(kMinimal, "\n", " \r\n");
  const std::string tabs = replaceAll(replaceAll(kMinimal, " ", "\t  "), "\n", "\n\n");
  std::string mixed = kMinimal;
  mixed = replaceAll(mixed, "{\n", "{\r\n");
  for (const std::string& text : {crlf, tabs, mixed}) {
    const BvhDocument other = parseBvh(text, "variant.bvh");
    EXPECT_EQ(other.values, lf.values);
    EXPECT_EQ(other.skeleton.jointCount(), 2);
    EXPECT_TRUE(other.warnings.empty());
  }
}

TEST(BvhReader, NumberForms) {
  std::string text = kMinimal;
  text = replaceAll(text, "1 2 3 4 5 6 7 8 9", ".5 -.25 1e-5 +2 1E2 -0.0 3. 7 8");
  text = replaceAll(text, "0.033333", ".0083333");
  const BvhDocument doc = parseBvh(text, "n.bvh");
  EXPECT_DOUBLE_EQ(doc.frameTime, 0.0083333);
  EXPECT_DOUBLE_EQ(doc.value(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(doc.value(1, 1), -0.25);
  EXPECT_DOUBLE_EQ(doc.value(1, 2), 1e-5);
  EXPECT_DOUBLE_EQ(doc.value(1, 3), 2.0);
  EXPECT_DOUBLE_EQ(doc.value(1, 4), 100.0);
}

TEST(BvhReader, LeafWithoutEndSite) {
  const std::string text = replaceAll(kMinimal, "    End Site\n    {\n      OFFSET 0 5 0\n    }\n", "");
  const BvhDocument doc = parseBvh(text, "leaf.bvh");
  EXPECT_EQ(doc.skeleton.endSites.size(), 0u);
  EXPECT_EQ(doc.skeleton.jointCount(), 2);
}

TEST(BvhReader, FrameCountMismatchWarns) {
  const std::string text = replaceAll(kMinimal, "Frames: 2", "Frames: 1");
  const BvhDocument doc = parseBvh(text, "short.bvh");
  EXPECT_EQ(doc.frameCount, 2);
  ASSERT_EQ(doc.warnings.size(), 1u);
  EXPECT_THAT(doc.warnings[0], HasSubstr("Frames: 1"));
}

TEST(BvhReader, HugeFrameCountDoesNotAllocate) {
  // A header that claims 9,999,999 frames of a 2-row file loads the 2 rows with a warning.
  const std::string text = replaceAll(kMinimal, "Frames: 2", "Frames: 9999999");
  const BvhDocument doc = parseBvh(text, "claim.bvh");
  EXPECT_EQ(doc.frameCount, 2);
  EXPECT_LT(doc.values.capacity(), 1000u);
}

struct MalformedCase {
  const char* name;
  std::string text;
  int line;              // expected line in the message (0: no line)
  const char* problem;   // expected substring
};

std::vector<MalformedCase> malformedCases() {
  const std::string m = kMinimal;
  return {
      {"Empty", "", 0, "empty file"},
      {"WhitespaceOnly", "  \n\t\r\n", 3, "only whitespace"},
      {"Binary", std::string("HIERARCHY\0\x01\x02", 12), 0, "binary data"},
      {"NotBvh", "hello world\n", 1, "expected 'HIERARCHY'"},
      {"MissingOpenBrace", replaceAll(m, "ROOT Hips\n{", "ROOT Hips\n"), 4, "expected '{'"},
      {"MissingCloseBrace", replaceAll(m, "  }\n}\nMOTION", "  }\nMOTION"), 15, "missing '}'"},
      {"ExtraCloseBrace", replaceAll(m, "}\nMOTION", "}\n}\nMOTION"), 16, "unmatched '}'"},
      {"NonNumericOffset", replaceAll(m, "OFFSET 0 5 0\n    CHANNELS", "OFFSET 0 abc 0\n    CHANNELS"), 8,
       "found 'abc'"},
      {"NonNumericMotion", replaceAll(m, "1 2 3 4 5 6 7 8 9", "1 2 3 4 x5 6 7 8 9"), 20,
       "motion value 5 is not a number"},
      {"ShortRow", replaceAll(m, "0 0 0 0 0 0 0 0 0", "0 0 0 0 0 0 0 0"), 19, "has 8 values"},
      // A short last row is where a cut file ends (CutMotionError, tested below).
      {"CutLastRow", replaceAll(m, "1 2 3 4 5 6 7 8 9\n", "1 2 3 4 5 6 7 8"), 20,
       "the motion block is cut short: the file ends inside frame 2 (8 of its 9 values); 1 "
       "complete frame of 2 declared"},
      {"AGlbFile", std::string("glTF\x02\0\0\0\x40\0\0\0", 12), 0,
       "this is a binary glTF (GLB) file, not a BVH file"},
      {"APngImage", std::string("\x89PNG\r\n\x1a\n\0\0", 10), 0,
       "this is a PNG image, not a BVH file"},
      {"AGltfJson", "{\n  \"asset\": {\"version\": \"2.0\"}\n}\n", 0, "a glTF (JSON) file"},
      {"LongRow", replaceAll(m, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9 10"), 20, "more than the 9 values"},
      {"UnknownChannel", replaceAll(m, "Zrotation Xrotation Yrotation\n    End", "Zrotation Xrot Yrotation\n    End"),
       9, "unknown channel 'Xrot'"},
      {"DuplicateChannel", replaceAll(m, "3 Zrotation Xrotation Yrotation", "3 Zrotation Zrotation Yrotation"), 9,
       "lists channel Zrotation twice"},
      {"TooFewChannelsListed", replaceAll(m, "CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation"), 10,
       "declares 3 channels but lists 1"},
      {"DuplicateJoint", replaceAll(m, "JOINT Chest", "JOINT Hips"), 6, "duplicate joint name 'Hips'"},
      {"AbsurdChannelCount", replaceAll(m, "CHANNELS 3", "CHANNELS 4000000000"), 9, "over the limit"},
      {"AbsurdFrameCount", replaceAll(m, "Frames: 2", "Frames: 99999999999"), 17, "over the limit"},
      {"NegativeFrameCount", replaceAll(m, "Frames: 2", "Frames: -3"), 17, "whole number"},
      {"MissingFrames", replaceAll(m, "Frames: 2\n", ""), 17, "expected 'Frames:'"},
      {"NanValue", replaceAll(m, "1 2 3 4 5 6 7 8 9", "1 2 3 nan 5 6 7 8 9"), 20, "motion value 4 is not a number: 'nan'"},
      // Finite but past what any file can hold back (kMaxLengthValue): refused with the line.
      {"HugeOffset", replaceAll(m, "OFFSET 0 5 0\n    CHANNELS", "OFFSET 0 1e39 0\n    CHANNELS"), 8,
       "OFFSET coordinate 1e+39 is over"},
      {"HugeMotionValue", replaceAll(m, "1 2 3 4 5 6 7 8 9", "1 2 3e35 4 5 6 7 8 9"), 20,
       "motion value 3 is 3e+35, over"},
      {"TruncatedHierarchy", m.substr(0, 60), 5, "end of file"},
      {"NoMotion", m.substr(0, m.find("MOTION")), 16, "end of file before MOTION"},
      {"DeepNesting", [] {
         std::string s = "HIERARCHY\nROOT j0\n{\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
         for (int i = 1; i < 400; ++i) s += "JOINT j" + std::to_string(i) + "\n{\n";
         return s;
       }(), 515, "nested deeper than 256"},
  };
}

// A file cut inside its motion block: frame 5 of 6 cut after its 4th value.
std::string cutFile() {
  std::string text = replaceAll(kMinimal, "Frames: 2", "Frames: 6");
  text += "2 2 2 2 2 2 2 2 2\n3 3 3 3 3 3 3 3 3\n4 4 4 4";
  return text;
}

TEST(BvhReader, AFileCutInsideAFrameIsRefusedSayingHowManyFramesAreComplete) {
  try {
    parseBvh(cutFile(), "cut.bvh");
    FAIL() << "parsed without error";
  } catch (const CutMotionError& e) {
    EXPECT_EQ(e.line(), 23);
    EXPECT_EQ(e.completeFrames(), 4);
    EXPECT_EQ(e.declaredFrames(), 6);
    EXPECT_THAT(e.what(), HasSubstr("cut.bvh:23: the motion block is cut short: the file ends "
                                    "inside frame 5 (4 of its 9 values); 4 complete frames of 6 "
                                    "declared"));
  }
}

TEST(BvhReader, AskedToItKeepsTheCompleteFramesOfACutFileWithAWarning) {
  const BvhDocument doc = parseBvh(cutFile(), "cut.bvh", {.keepCompleteFrames = true});
  EXPECT_EQ(doc.frameCount, 4);
  ASSERT_EQ(doc.values.size(), 4u * 9u);
  EXPECT_DOUBLE_EQ(doc.value(3, 8), 3.0);
  ASSERT_EQ(doc.warnings.size(), 1u);
  EXPECT_EQ(doc.warnings[0],
            "cut.bvh:23: the motion block is cut short: the file ends inside frame 5 (4 of its 9 "
            "values); kept the 4 complete frames of 6 declared");
}

TEST(BvhReader, WhereTheCutFallsTheFrameIsNotTakenForComplete) {
  const BvhReadOptions keep{.keepCompleteFrames = true};
  // Inside a number: "-" or "1e" at the end of the file.
  for (const char* end : {"4 4 4 -", "4 4 4 1e", "4 4 4 4 4 4 4 4 4.5e"}) {
    const std::string text = cutFile().substr(0, cutFile().rfind('\n') + 1) + end;
    const BvhDocument doc = parseBvh(text, "cut.bvh", keep);
    EXPECT_EQ(doc.frameCount, 4) << end;
    ASSERT_EQ(doc.warnings.size(), 1u) << end;
    EXPECT_THAT(doc.warnings[0], HasSubstr("cut.bvh:23: the motion block is cut short")) << end;
  }
  // After a digit of the last value, with no line end and frames missing: that value may
  // have lost digits, so its frame is dropped too.
  const std::string lastDigit = cutFile() + " 4 4 4 4 4";
  EXPECT_THROW(parseBvh(lastDigit, "cut.bvh"), CutMotionError);
  const BvhDocument doc = parseBvh(lastDigit, "cut.bvh", keep);
  EXPECT_EQ(doc.frameCount, 4);
  EXPECT_THAT(doc.warnings.at(0), HasSubstr("its last value may be cut"));
  // A whole file without a final line end is not cut.
  std::string whole = kMinimal;
  whole.pop_back();
  EXPECT_TRUE(parseBvh(whole, "whole.bvh").warnings.empty());
  // Nothing complete to keep: refused all the same.
  std::string first = kMinimal;
  first = first.substr(0, first.find("0 0 0 0 0 0 0 0 0")) + "0 0 0";
  EXPECT_THROW(parseBvh(first, "first.bvh", keep), CutMotionError);
}

class BvhMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(BvhMalformed, FailsWithFileLineAndProblem) {
  const MalformedCase& c = GetParam();
  try {
    parseBvh(c.text, "bad.bvh");
    FAIL() << "parsed without error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), "bad.bvh");
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.problem));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BvhMalformed, ::testing::ValuesIn(malformedCases()),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace chaoreo
