// Issue 15's hostile inputs, one test per case seen: outputs that overwrite their inputs, sizes
// that ran for a minute or took gigabytes, numbers that reached files as inf/nan, silent
// no-ops, exit codes and unclear messages. Each fails on the build before the fix
// (CHAOREO_CLI_UNDER_TEST=/path/to/old/chaoreo-cli runs them against another binary).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "core/io/bvh_import.h"
#include "core/io/output_budget.h"
#include "core/io/text_file.h"
#include "core/variation/fill_length.h"
#include "core/variation/variation_record.h"
#include "tests/support/bounded_cli.h"
#include "tests/support/corpus.h"
#include "tests/support/guarded_run.h"
#include "tests/support/run_command.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::shellQuote;

// Bounded: tests/support/bounded_cli.h.
CommandResult cli(const std::string& arguments) {
  return testing::runBoundedCli(arguments);
}

std::string q(const fs::path& p) {
  return shellQuote(p.string());
}

constexpr const char* kSimpleHierarchy = R"(HIERARCHY
ROOT Base
{
    OFFSET 0.0 0.0 0.0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    JOINT End
    {
        OFFSET 0.0 0.0 15.0
        CHANNELS 3 Zrotation Xrotation Yrotation
        End Site
        {
            OFFSET 0.0 0.0 30.0
        }
    }
}
MOTION
)";

// test_simple.bvh with another Frame Time (and optionally no frames).
std::string simpleBvh(const std::string& frameTime, int frames = 2) {
  std::string text = kSimpleHierarchy;
  text += "Frames: " + std::to_string(frames) + "\nFrame Time: " + frameTime + "\n";
  for (int f = 0; f < frames; ++f) text += f % 2 ? "1 1 1 1 1 1 1 1 1\n" : "0 0 0 0 0 0 0 0 0\n";
  return text;
}

class RobustnessCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("chaoreo-robustness-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    writeFileAtomically(dir_ / name, text);
    return dir_ / name;
  }
  static std::string bytesOf(const fs::path& p) { return readWholeFile(p); }

  fs::path dir_;
  const fs::path simple_ = testing::corpusFile("parser-cases/test_simple.bvh");
  const fs::path dance_ = testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh");
};

// --- inputs never overwritten -------------------------------------------------------------

TEST_F(RobustnessCli, VaryRefusesToOverwriteItsOwnSourceUnlessForced) {
  const fs::path source = dir_ / "a.bvh";
  fs::copy_file(dance_, source);
  const std::string before = bytesOf(source);
  CommandResult r = cli("vary " + q(source) + " -o " + q(source));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--force"));
  EXPECT_EQ(bytesOf(source), before);
  EXPECT_FALSE(fs::exists(variationSidecarPath(source)));
  // Another spelling of the same file is the same file.
  r = cli("vary " + q(source) + " -o " + q(dir_ / "." / "a.bvh"));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(bytesOf(source), before);
  r = cli("vary " + q(source) + " -o " + q(source) + " --force");
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(RobustnessCli, ExportRefusesToOverwriteItsInputUnlessForced) {
  const fs::path source = dir_ / "a.bvh";
  fs::copy_file(simple_, source);
  const std::string before = bytesOf(source);
  CommandResult r = cli("export " + q(source) + " -o " + q(source) + " --scale 2");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(bytesOf(source), before);
  fs::create_hard_link(source, dir_ / "link.bvh");
  r = cli("export " + q(source) + " -o " + q(dir_ / "link.bvh"));
  EXPECT_EQ(r.exitCode, 2) << "a hard link is the same file: " << r.err;
  r = cli("export " + q(source) + " -o " + q(source) + " --scale 2 --force");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(bytesOf(source), before);
}

TEST_F(RobustnessCli, TrainAndInterpolateRefuseToOverwriteAnInput) {
  const fs::path source = dir_ / "a.bvh";
  fs::copy_file(simple_, source);
  const std::string before = bytesOf(source);
  CommandResult r = cli("train " + q(source) + " -o " + q(source));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(bytesOf(source), before);
  r = cli("train " + q(source) + " -o " + q(dir_ / "m.model"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string model = bytesOf(dir_ / "m.model");
  r = cli("interpolate --model " + q(dir_ / "m.model") + " --from " + q(source.string() + ":0") +
          " --to " + q(source.string() + ":1") + " -o " + q(dir_ / "m.model"));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(bytesOf(dir_ / "m.model"), model);
}

// The sidecar records the source's checksum: a source replaced since (same frame count) is
// an error, not a silently different smoothing.
TEST_F(RobustnessCli, SmoothNoticesASourceChangedSinceTheVariation) {
  const fs::path source = dir_ / "a.bvh";
  fs::copy_file(dance_, source);
  CommandResult r = cli("train " + q(source) + " --max-states 20 -o " + q(dir_ / "m.model"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli("vary " + q(source) + " -o " + q(dir_ / "v.bvh"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli("smooth " + q(dir_ / "v.bvh") + " --model " + q(dir_ / "m.model") + " -o " +
          q(dir_ / "s.bvh"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The issue's sequence overwrote the source with a vary of it (same number of frames); that
  // needs --force now, so the replacement is made beside it and copied over (as a user might).
  r = cli("vary " + q(source) + " -o " + q(dir_ / "other.bvh") + " --perturb 0.3,0,0");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  fs::copy_file(dir_ / "other.bvh", source, fs::copy_options::overwrite_existing);
  r = cli("smooth " + q(dir_ / "v.bvh") + " --model " + q(dir_ / "m.model") + " -o " +
          q(dir_ / "s2.bvh"));
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_THAT(r.err, HasSubstr("changed"));
  EXPECT_FALSE(fs::exists(dir_ / "s2.bvh"));
}

// --- sizes bounded before allocating --------------------------------------------------------

TEST_F(RobustnessCli, VaryLengthIsBoundedBeforeAnythingIsAllocated) {
  for (const char* length : {"100000000", "10000001"}) {
    const CommandResult r =
        cli("vary " + q(dance_) + " -o " + q(dir_ / "x.bvh") + " --length " + length);
    EXPECT_EQ(r.exitCode, 2) << length << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("10000000")) << "names the limit";
  }
  // The largest length the option allows is refused at once by the step budget or the memory
  // estimate, which name the limit.
  const CommandResult r =
      cli("vary " + q(dance_) + " -o " + q(dir_ / "x.bvh") + " --length 10000000");
  EXPECT_TRUE(r.exitCode == 1 || r.exitCode == 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("docs/limits.md"));
  EXPECT_THAT(r.err, Not(HasSubstr("bad_alloc")));
  EXPECT_FALSE(fs::exists(dir_ / "x.bvh"));
}

TEST_F(RobustnessCli, SmoothFramesAreBoundedLikeInterpolates) {
  CommandResult r = cli("train " + q(dance_) + " --max-states 20 -o " + q(dir_ / "m.model"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli("vary " + q(dance_) + " -o " + q(dir_ / "v.bvh"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli("smooth " + q(dir_ / "v.bvh") + " --model " + q(dir_ / "m.model") + " -o " +
          q(dir_ / "s.bvh") + " --frames 100000");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(std::to_string(kMaxFillFrames)));
  // A length in seconds is checked at the variation's rate before anything is searched.
  r = cli("smooth " + q(dir_ / "v.bvh") + " --model " + q(dir_ / "m.model") + " -o " +
          q(dir_ / "s.bvh") + " --fill-seconds 3000");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(std::to_string(kMaxFillFrames)));
  EXPECT_FALSE(fs::exists(dir_ / "s.bvh"));
  r = cli("interpolate --model " + q(dir_ / "m.model") + " --from " + q(dance_.string() + ":0") +
          " --to " + q(dance_.string() + ":9") + " -o " + q(dir_ / "i.bvh") + " --frames 100000");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(std::to_string(kMaxInbetweenFrames)));
}

// --- numbers that reach a file are finite and in range --------------------------------------

TEST_F(RobustnessCli, FrameTimesOutsideTheRangeAreRefusedWithFileAndLine) {
  for (const char* frameTime : {"1e-300", "1e300", "1e-7", "10"}) {
    const fs::path in = write("t.bvh", simpleBvh(frameTime));
    for (const std::string extra : {"", " --fps 30"}) {
      const CommandResult r = cli("export " + q(in) + " -o " + q(dir_ / "p.gltf") + extra);
      EXPECT_EQ(r.exitCode, 1) << frameTime << extra << ": " << r.err;
      EXPECT_THAT(r.err, HasSubstr(in.string() + ":18:")) << "file and line of Frame Time";
      EXPECT_THAT(r.err, HasSubstr("Frame Time"));
      EXPECT_THAT(r.err, Not(HasSubstr("max_size")));
      EXPECT_FALSE(fs::exists(dir_ / "p.gltf"));
    }
  }
}

// The same range for a glTF's key times (they have no line: the file is named, and the frame
// time). Key times 1e-6 of the exported ones: a frame time of 33 ns; key times stretched to a
// year: more frames than an import may make.
TEST_F(RobustnessCli, GltfKeyTimesOutsideTheRangeAreRefusedWithTheFile) {
  const fs::path gltf = dir_ / "p.gltf";
  CommandResult r = cli("export " + q(simple_) + " -o " + q(gltf));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(readWholeFile(gltf));
  const fs::path bin = dir_ / doc["buffers"][0]["uri"].get<std::string>();
  const std::string original = readWholeFile(bin);
  for (const double factor : {1e-6, 1e9}) {
    std::string bytes = original;
    // Every sampler's input accessor: tightly packed float seconds.
    for (const auto& sampler : doc["animations"][0]["samplers"]) {
      const auto& accessor = doc["accessors"][sampler["input"].get<int>()];
      const auto& view = doc["bufferViews"][accessor["bufferView"].get<int>()];
      const std::size_t begin =
          view.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0});
      for (std::size_t k = 0; k < accessor["count"].get<std::size_t>(); ++k) {
        float t = 0.0f;
        std::memcpy(&t, bytes.data() + begin + 4 * k, 4);
        t = static_cast<float>(t * factor);
        std::memcpy(bytes.data() + begin + 4 * k, &t, 4);
      }
    }
    writeFileAtomically(bin, bytes);
    for (const std::string& command :
         {"info " + q(gltf), "export " + q(gltf) + " -o " + q(dir_ / "back.bvh")}) {
      r = cli(command);
      EXPECT_EQ(r.exitCode, 1) << factor << " " << command << ": " << r.err;
      EXPECT_THAT(r.err, HasSubstr(gltf.string())) << factor << " " << command;
      EXPECT_THAT(r.err, HasSubstr(factor < 1 ? "frame time" : "frames (limit"))
          << factor << " " << command;
      EXPECT_FALSE(fs::exists(dir_ / "back.bvh"));
    }
  }
}

TEST_F(RobustnessCli, ANonFiniteScaleIsRefusedAndNothingIsWritten) {
  for (const char* out : {"s.gltf", "s.bvh", "s.glb"}) {
    const CommandResult r = cli("export " + q(dance_) + " -o " + q(dir_ / out) + " --scale 1e39");
    EXPECT_EQ(r.exitCode, 1) << out << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("finite"));
    EXPECT_FALSE(fs::exists(dir_ / out));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

// The issue's second half of --scale 1e39: a glTF holding such a number (a float of 1e39 reads
// as inf) re-exported to BVH wrote `OFFSET inf -nan -nan`. It is refused when read, naming
// the file.
TEST_F(RobustnessCli, AGltfWithANonFiniteOffsetIsRefusedNamingTheFile) {
  const fs::path gltf = dir_ / "p.gltf";
  CommandResult r = cli("export " + q(simple_) + " -o " + q(gltf));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  nlohmann::json doc = nlohmann::json::parse(readWholeFile(gltf));
  bool edited = false;
  for (auto& node : doc["nodes"]) {
    if (node.value("name", "") != "End") continue;
    node["translation"] = {1e39, 0.0, 0.0};
    edited = true;
  }
  ASSERT_TRUE(edited) << "no node 'End' in the export";
  writeFileAtomically(gltf, doc.dump(1));
  for (const std::string& command :
       {"export " + q(gltf) + " -o " + q(dir_ / "back.bvh"), "info " + q(gltf)}) {
    r = cli(command);
    EXPECT_EQ(r.exitCode, 1) << command << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(gltf.string() + ": the OFFSET of joint 'End'")) << command;
    EXPECT_THAT(r.err, HasSubstr("finite")) << command;
  }
  EXPECT_FALSE(fs::exists(dir_ / "back.bvh"));
}

// Found while closing the issue: Assimp's recursive JSON parser overflowed the stack on a
// .gltf nested 2,000,000 deep (segfault). The glTF precheck refuses it with the line.
TEST_F(RobustnessCli, ADeeplyNestedGltfIsAnErrorNotACrash) {
  const fs::path deep =
      write("deep.gltf", R"({"asset":{"version":"2.0"},"extras":)" + std::string(2000000, '[') +
                             std::string(2000000, ']') + "}");
  for (const std::string& command :
       {"info " + q(deep), "export " + q(deep) + " -o " + q(dir_ / "d.bvh")}) {
    const CommandResult r = cli(command);
    EXPECT_EQ(r.exitCode, 1) << command << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(deep.string() + ":1: JSON nested deeper than")) << command;
  }
  EXPECT_FALSE(fs::exists(dir_ / "d.bvh"));
}

TEST_F(RobustnessCli, FrameTimeZeroIsWarnedByEveryCommand) {
  const fs::path in = write("zero.bvh", simpleBvh("0"));
  const std::vector<std::string> commands = {
      "export " + q(in) + " -o " + q(dir_ / "z.glb"),
      "vary " + q(in) + " -o " + q(dir_ / "z.bvh"),
      "fk " + q(in) + " --frame 0",
      "info " + q(in),
  };
  for (const auto& command : commands) {
    const CommandResult r = cli(command);
    EXPECT_EQ(r.exitCode, 0) << command << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("Frame Time 0 is not positive; using 1/30 s")) << command;
  }
}

// --- no silent no-ops -----------------------------------------------------------------------

TEST_F(RobustnessCli, TrainRefusesAClipWithoutFramesAsVaryDoes) {
  const fs::path empty = write("empty.bvh", simpleBvh("0.033333", 0));
  CommandResult r = cli("vary " + q(empty) + " -o " + q(dir_ / "v.bvh"));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no frames"));
  // train leaves a file it cannot learn from out of a library and says so (issue 17); alone,
  // it is an error.
  r = cli("train " + q(simple_) + " " + q(empty) + " -o " + q(dir_ / "m.model"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.err,
              HasSubstr("skipped (unreadable): " + empty.string() + ": the clip has no frames"));
  r = cli("train " + q(empty) + " -o " + q(dir_ / "e.model"));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(empty.string() + ": the clip has no frames"));
  EXPECT_FALSE(fs::exists(dir_ / "e.model"));
}

TEST_F(RobustnessCli, SmoothRefusesAnEmptySelectionAndASidecarMissingItsJumps) {
  CommandResult r = cli("train " + q(dance_) + " --max-states 20 -o " + q(dir_ / "m.model"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli("vary " + q(dance_) + " -o " + q(dir_ / "v.bvh"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = cli("smooth " + q(dir_ / "v.bvh") + " --model " + q(dir_ / "m.model") + " -o " +
          q(dir_ / "s.bvh") + " --transitions ''");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--transitions"));
  EXPECT_FALSE(fs::exists(dir_ / "s.bvh"));

  // A sidecar whose order jumps but that lists no transitions (hand-edited or damaged).
  const fs::path sidecar = variationSidecarPath(dir_ / "v.bvh");
  nlohmann::json doc = nlohmann::json::parse(readWholeFile(sidecar));
  ASSERT_FALSE(doc["transitions"].empty());
  doc["transitions"] = nlohmann::json::array();
  doc["transition_count"] = 0;
  doc["jarring_count"] = 0;
  const fs::path edited = write("edited.json", doc.dump(1));
  r = cli("smooth " + q(edited) + " --model " + q(dir_ / "m.model") + " -o " + q(dir_ / "s.bvh") +
          " --transitions all");
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_THAT(r.err, HasSubstr(edited.string()));
  EXPECT_THAT(r.err, HasSubstr("transitions"));
  EXPECT_FALSE(fs::exists(dir_ / "s.bvh"));
}

// --- exit codes and messages ----------------------------------------------------------------

TEST_F(RobustnessCli, AMissingPathOrADirectoryIsBadInputExitOne) {
  const std::string missing = q(dir_ / "missing.bvh");
  const std::string folder = q(dir_);
  for (const std::string& path : {missing, folder}) {
    const std::vector<std::string> commands = {
        "info " + path,
        "fk " + path + " --frame 0",
        "export " + path + " -o " + q(dir_ / "o.glb"),
        "vary " + path + " -o " + q(dir_ / "o.bvh"),
        // train reads a folder's clips (issue 17); this one has none.
        "train " + path + " -o " + q(dir_ / "o.model"),
        "graph " + path + " --joint Hips",
        "smooth " + path + " --model " + path + " -o " + q(dir_ / "o.bvh"),
    };
    for (const auto& command : commands) {
      const CommandResult r = cli(command);
      EXPECT_EQ(r.exitCode, 1) << command << ": " << r.err;
      EXPECT_THAT(r.err,
                  ::testing::AnyOf(HasSubstr("no such file"), HasSubstr("not a regular file"),
                                   HasSubstr("no .bvh files in the folder")))
          << command;
    }
  }
}

// render-video (which came after the issue) holds to the same rules, checked before Qt starts
// (no display needed): its output is not one of its inputs, a missing input is exit 1, and
// --onion is bounded (2^31 ghosts a side looped for minutes on every frame).
TEST_F(RobustnessCli, RenderVideoRefusesItsInputAsOutputAMissingFileAndEndlessGhosts) {
  if (cli("render-video --help").out.find("--onion") == std::string::npos)
    GTEST_SKIP() << "chaoreo-cli built without the GUI (render-video is a stub)";
  const fs::path source = dir_ / "a.bvh";
  fs::copy_file(simple_, source);
  const std::string before = bytesOf(source);
  CommandResult r = cli("render-video " + q(source) + " -o " + q(source));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--force"));
  EXPECT_EQ(bytesOf(source), before);
  r = cli("render-video " + q(dir_ / "missing.bvh") + " -o " + q(dir_ / "v.mp4"));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no such file"));
  r = cli("render-video " + q(source) + " -o " + q(dir_ / "v.mp4") + " --audio " +
          q(dir_ / "missing.wav"));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("missing.wav: no such file"));
  r = cli("render-video " + q(source) + " -o " + q(dir_ / "v.mp4") + " --onion 2147483647");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("30"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

TEST_F(RobustnessCli, BadUsageIsExitTwo) {
  for (const std::string& command : std::vector<std::string>{
           "export " + q(simple_), "export " + q(simple_) + " -o x.glb --no-such-option",
           "vary " + q(simple_) + " -o x.bvh --length 0", "no-such-command", ""}) {
    const CommandResult r = cli(command);
    EXPECT_EQ(r.exitCode, 2) << command << ": " << r.err;
  }
  EXPECT_EQ(cli("--help").exitCode, 0);
  EXPECT_EQ(cli("--version").exitCode, 0);
}

TEST_F(RobustnessCli, InfoReportsTheGoodFilesBesideAMissingOne) {
  CommandResult r = cli("info " + q(simple_) + " " + q(dir_ / "missing.bvh"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.out, HasSubstr("test_simple.bvh"));
  EXPECT_THAT(r.err, HasSubstr("missing.bvh"));
  r = cli("info --json " + q(simple_) + " " + q(dir_ / "missing.bvh"));
  EXPECT_EQ(r.exitCode, 1);
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["files"].size(), 1u);
  EXPECT_EQ(json["files"][0]["frames"], 2);
}

TEST_F(RobustnessCli, RangeMessagesAreReadable) {
  CommandResult r = cli("vary " + q(simple_) + " -o " + q(dir_ / "v.bvh") + " --length 0");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(std::regex_search(r.err, std::regex("[0-9]{20}"))) << r.err;
  EXPECT_THAT(r.err, HasSubstr("10000000"));
  r = cli("train " + q(simple_) + " -o " + q(dir_ / "m.model"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const int frames : {65535, kMaxInbetweenFrames + 1}) {
    r = cli("interpolate --model " + q(dir_ / "m.model") + " --from " + q(simple_.string() + ":0") +
            " --to " + q(simple_.string() + ":1") + " -o " + q(dir_ / "i.bvh") + " --frames " +
            std::to_string(frames));
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::to_string(kMaxInbetweenFrames))) << "the real limit";
    EXPECT_THAT(r.err, Not(HasSubstr("0..65535")));
  }
}

TEST_F(RobustnessCli, CrOnlyLineEndingsRead) {
  std::string text = readWholeFile(simple_);
  std::string cr;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r') continue;
    cr += text[i] == '\n' ? '\r' : text[i];
  }
  const fs::path in = write("mac.bvh", cr);
  const CommandResult r = cli("info --json " + q(in));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["files"][0]["frames"], 2);
  EXPECT_EQ(json["files"][0]["joints"], 2);
}

TEST_F(RobustnessCli, AFileThatReportsSizeZeroIsReadNotCalledEmpty) {
  if (!fs::exists("/proc/cpuinfo")) GTEST_SKIP() << "no /proc/cpuinfo";
  const CommandResult r = cli("info /proc/cpuinfo");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.err, Not(HasSubstr("empty file")));
  EXPECT_THAT(r.err, HasSubstr("HIERARCHY"));
}

}  // namespace
}  // namespace chaoreo
