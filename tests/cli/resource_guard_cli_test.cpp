// The time-and-memory guard: every size option of every chaoreo-cli command, given the largest
// value its documented limit allows (docs/limits.md), either finishes or refuses within 10 s
// of CPU time and 2 GiB, and a refusal names the limit. Each command runs with RLIMIT_AS =
// 2 GiB (what `prlimit --as` sets; not under AddressSanitizer, whose shadow memory needs more
// address space); its peak resident memory and CPU time (user + system) are read from wait4's
// rusage. CPU time, not wall time, is held to 10 s because the machines this runs on are
// shared (on the 2-core development machine at load 15, 2.2 s of CPU took 25 s of wall time);
// a wall-clock kill at 120 s still catches a hang. The cases run two at a time.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/io/output_budget.h"
#include "core/variation/fill_length.h"
#include "core/video/mp4_writer.h"
#include "tests/support/corpus.h"
#include "tests/support/guarded_run.h"
#include "tests/support/run_command.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::GuardedResult;
using testing::GuardedRun;

std::string cliPath() {
  const char* other = std::getenv("CHAOREO_CLI_UNDER_TEST");
  return other && *other ? other : CHAOREO_CLI;
}

struct GuardCase {
  std::string name;
  std::vector<std::string> arguments;
  // What a refusal must say (the limit's number, or "docs/limits.md" for the estimates);
  // empty: the command must finish (exit 0); kEither: finish, or refuse naming docs/limits.md
  // (whether the estimate refuses depends on the clip).
  std::string limitNamed;
  // Left out under the sanitizers: a case that does real work at its limit (seconds of CPU in
  // the optimised build) and so tests the limit, not memory safety. The sanitizer preset is
  // unoptimised: `export dance --fps 10000` took 2.4 s of CPU optimised and over 56 s there.
  bool heavy = false;
};

constexpr long long kGiB = 1LL << 30;
const std::string kEither = "either";

class ResourceGuard : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test and process: ctest runs these tests side by side.
    dir_ = fs::temp_directory_path() /
           ("chaoreo-resource-guard-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `cases` at most `parallel` at a time and checks each.
  void check(std::vector<GuardCase> cases, int parallel) {
    // Under the sanitizers everything runs 2-3 times slower (unoptimised, up to 25 times)
    // and RLIMIT_AS cannot be used; the resident-memory check still applies.
    const bool sanitized = testing::builtWithSanitizers();
    if (sanitized) std::erase_if(cases, [](const GuardCase& c) { return c.heavy; });
    const double cpuLimit = sanitized ? 30.0 : 10.0;
    const testing::GuardedLimits limits{.seconds = 120.0,
                                        .addressSpaceBytes = sanitized ? 0 : 2 * kGiB};
    for (std::size_t first = 0; first < cases.size(); first += parallel) {
      std::vector<std::unique_ptr<GuardedRun>> runs;
      const std::size_t last = std::min(cases.size(), first + parallel);
      for (std::size_t i = first; i < last; ++i) {
        std::vector<std::string> argv{cliPath()};
        argv.insert(argv.end(), cases[i].arguments.begin(), cases[i].arguments.end());
        runs.push_back(std::make_unique<GuardedRun>(argv, limits));
      }
      for (std::size_t i = first; i < last; ++i) {
        const GuardCase& c = cases[i];
        const GuardedResult r = runs[i - first]->wait();
        std::cout << "[ guard    ] " << c.name << ": exit " << r.exitCode << ", " << r.cpuSeconds
                  << " s CPU, " << r.seconds << " s wall, " << (r.maxRssBytes >> 20) << " MiB\n";
        EXPECT_FALSE(r.timedOut) << c.name << " ran past " << limits.seconds << " s of wall time";
        EXPECT_LT(r.cpuSeconds, cpuLimit) << c.name;
        EXPECT_EQ(r.signal, 0) << c.name << " died of signal " << r.signal << ": " << r.err;
        EXPECT_LT(r.maxRssBytes, 2 * kGiB) << c.name;
        EXPECT_THAT(r.err, ::testing::Not(::testing::HasSubstr("bad_alloc"))) << c.name;
        if (c.limitNamed.empty()) {
          EXPECT_EQ(r.exitCode, 0) << c.name << ": " << r.err;
        } else if (c.limitNamed == kEither) {
          if (r.exitCode != 0) {
            EXPECT_THAT(r.err, ::testing::HasSubstr("docs/limits.md")) << c.name;
          }
        } else {
          EXPECT_TRUE(r.exitCode == 1 || r.exitCode == 2) << c.name << ": exit " << r.exitCode;
          EXPECT_THAT(r.err, ::testing::HasSubstr(c.limitNamed)) << c.name;
        }
      }
    }
  }

  std::string out(const std::string& name) const { return (dir_ / name).string(); }

  // Runs one chaoreo-cli command that prepares an input (small, quick).
  void prepare(const std::string& arguments) {
    const auto r = testing::runCommand(testing::shellQuote(cliPath()) + " " + arguments);
    ASSERT_EQ(r.exitCode, 0) << arguments << ": " << r.err;
  }
  std::string q(const std::string& path) const { return testing::shellQuote(path); }

  fs::path dir_;
  const std::string simple_ = testing::corpusFile("parser-cases/test_simple.bvh").string();
  const std::string dance_ = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh").string();
  const std::string shortDance_ =
      testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh").string();
};

// One test per command family, so that each stays well under the suite's 30 s per test on a
// loaded machine (ctest runs them side by side).

TEST_F(ResourceGuard, VaryAtItsLargestAllowedValuesRefusesQuickly) {
  const std::string outputLimit = "docs/limits.md";
  check(
      {
          // --length up to kMaxBvhFrames, then the memory estimate; the RK4 step budget.
          {"vary dance --length 10000000",
           {"vary", dance_, "-o", out("a.bvh"), "--length", "10000000"},
           outputLimit},
          {"vary simple --length 10000000",
           {"vary", simple_, "-o", out("b.bvh"), "--length", "10000000"},
           outputLimit},
          {"vary simple --transient max",
           {"vary", simple_, "-o", out("c.bvh"), "--transient",
            std::to_string(kMaxIntegrationSteps)},
           std::to_string(kMaxIntegrationSteps)},
          {"vary simple --stride max",
           {"vary", simple_, "-o", out("d.bvh"), "--stride", std::to_string(kMaxIntegrationSteps)},
           std::to_string(kMaxIntegrationSteps)},
      },
      2);
}

TEST_F(ResourceGuard, SmoothAtItsLargestFillFinishesOrRefusesQuickly) {
  // A 120-frame variation (a few transitions): every fill kMaxFillFrames long, kept in length
  // or inserted (insert: the variation plus each fill of 2,400 frames; 15 such fills of the
  // default 296-frame variation took 7.5 s of CPU and 765 MB, measured once).
  prepare("train " + q(shortDance_) + " --max-states 20 -o " + q(out("m.model")));
  prepare("vary " + q(shortDance_) + " --length 120 -o " + q(out("v.bvh")));
  const std::string fillFrames = std::to_string(kMaxFillFrames);
  check(
      {
          {"smooth --fill-frames max",
           {"smooth", out("v.bvh"), "--model", out("m.model"), "-o", out("s.bvh"), "--transitions",
            "all", "--fill-frames", fillFrames},
           kEither},
          {"smooth --mode insert --fill-frames max",
           {"smooth", out("v.bvh"), "--model", out("m.model"), "-o", out("s2.bvh"), "--mode",
            "insert", "--transitions", "all", "--fill-frames", fillFrames},
           kEither},
      },
      2);
}

TEST_F(ResourceGuard, InbetweeningAtItsLargestLengthFinishesOrRefusesQuickly) {
  prepare("train " + q(shortDance_) + " --max-states 20 -o " + q(out("m.model")));
  prepare("train " + q(simple_) + " -o " + q(out("simple.model")));
  const std::string frames = std::to_string(kMaxInbetweenFrames);
  check(
      {
          // In-between frames up to kMaxInbetweenFrames.
          {"interpolate --frames max",
           {"interpolate", "--model", out("simple.model"), "--from", simple_ + ":0", "--to",
            simple_ + ":1", "-o", out("i.bvh"), "--frames", frames},
           ""},
          {"interpolate dance model --frames max",
           {"interpolate", "--model", out("m.model"), "--from", shortDance_ + ":0", "--to",
            shortDance_ + ":9", "-o", out("i2.bvh"), "--frames", frames},
           kEither},
          {"eval-inbetween --fps max --lengths max",
           {"eval-inbetween", "--train", simple_, "--test", simple_, "--fps", "1000", "--lengths",
            frames},
           "too short"},
      },
      2);
}

TEST_F(ResourceGuard, ExportAtItsLargestRateFinishesOrRefusesQuickly) {
  check(
      {
          // --fps up to 10000 multiplies the frames.
          {"export dance --fps 10000",
           {"export", dance_, "-o", out("e.glb"), "--fps", "10000"},
           kEither,
           /*heavy=*/true},
          {"export simple --fps 10000",
           {"export", simple_, "-o", out("e.gltf"), "--fps", "10000"},
           ""},
      },
      2);
}

TEST_F(ResourceGuard, TrainAndFkAtTheirLargestValuesFinishOrRefuseQuickly) {
  check(
      {
          // The largest vocabulary the model file allows; the largest frame number.
          {"train --max-states max",
           {"train", shortDance_, "-o", out("t.model"), "--max-states", "100000", "--threads", "2"},
           ""},
          {"fk --frame max", {"fk", simple_, "--frame", "2147483647"}, "out of range"},
      },
      2);
}

// beats: the most costly window and hop allowed on 20 s of sound (its length's own limit, one
// hour, is measured in docs/limits.md: too long a file for the suite), and the settings just
// past them refused naming their bounds.
TEST_F(ResourceGuard, BeatsAtItsLargestWindowFinishesOrRefusesQuickly) {
  const test::SynthTrack track = test::synthesizeTrack({.name = "guard", .seconds = 20.0});
  const std::string wav = test::writeSoundFile(dir_ / "click.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16,
                                               48000, 1, track.samples)
                              .string();
  check(
      {
          {"beats --window 8192 --hop 512", {"beats", wav, "--window", "8192", "--hop", "512"}, ""},
          {"beats --window 8192 --hop 32",
           {"beats", wav, "--window", "8192", "--hop", "32"},
           "16 onset values"},
          {"beats --window 16384", {"beats", wav, "--window", "16384"}, "256..8192"},
      },
      2);
}

// render-video: the largest frame (kMaxVideoPixels, 4K UHD) at the highest rate with the most
// ghosts on the shortest clip (16 frames of 3840x2160: 3.6 s of CPU, 1.1 GB), a larger frame
// refused before anything is drawn, and the most ghosts over a real dance. Needs an X display
// (CI runs the suite in xvfb-run) and the GUI build (elsewhere render-video is a stub).
// MALLOC_ARENA_MAX=2: glibc reserves 64 MB of address space per thread arena (libx264 and
// llvmpipe start ~10 threads), which RLIMIT_AS counts but which is not memory: 2.0 GiB of
// address space peak with the default arenas, 1.6 GiB with two, the same resident memory.
TEST_F(ResourceGuard, RenderVideoAtItsLargestSizeFinishesOrRefusesQuickly) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) GTEST_SKIP() << "no X display (run in xvfb-run)";
  const auto help = testing::runCommand(testing::shellQuote(cliPath()) + " render-video --help");
  if (help.out.find("--onion") == std::string::npos)
    GTEST_SKIP() << "chaoreo-cli built without the GUI (render-video is a stub)";
  const char* arenas = std::getenv("MALLOC_ARENA_MAX");
  const std::string saved = arenas ? arenas : "";
  ::setenv("MALLOC_ARENA_MAX", "2", 1);
  check(
      {
          {"render-video --size 3840x2160 --fps 240 --onion 30",
           {"render-video", simple_, "-o", out("a.mp4"), "--size", "3840x2160", "--fps", "240",
            "--onion", "30"},
           "",
           /*heavy=*/true},
          {"render-video --size 8192x8192",
           {"render-video", simple_, "-o", out("b.mp4"), "--size", "8192x8192"},
           std::to_string(kMaxVideoPixels)},
          {"render-video dance --onion 30",
           {"render-video", shortDance_, "-o", out("c.mp4"), "--size", "320x240", "--range", "0:59",
            "--onion", "30"},
           ""},
      },
      1);
  if (arenas)
    ::setenv("MALLOC_ARENA_MAX", saved.c_str(), 1);
  else
    ::unsetenv("MALLOC_ARENA_MAX");
}

}  // namespace
}  // namespace chaoreo
