// Faults while chaoreo-cli writes a multi-file output (a .gltf and its .bin, a variation's BVH
// and its sidecar): a full disk, a rename that fails, writers racing for one path, a SIGKILL
// in the middle. After each, the output on disk is the old set exactly as it was, or the new
// set complete, never one file of each (docs/limits.md, "Outputs").

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/io/clip_loader.h"
#include "core/io/text_file.h"
#include "core/variation/variation_record.h"
#include "tests/support/corpus.h"
#include "tests/support/guarded_run.h"
#include "tests/support/run_command.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::GuardedRun;
using ::testing::HasSubstr;
using testing::shellQuote;

std::string cliPath() {
  const char* other = std::getenv("CHAOREO_CLI_UNDER_TEST");
  return other && *other ? other : CHAOREO_CLI;
}

std::string q(const fs::path& p) {
  return shellQuote(p.string());
}

CommandResult cli(const std::string& arguments, const std::string& prefix = "") {
  return testing::runCommand(prefix + "timeout -s KILL 60 " + shellQuote(cliPath()) + " " +
                             arguments);
}

// A .gltf as a reader sees it: its JSON (buffer URIs left out, they name the .bin) and the
// bytes of the .bin its first buffer names. nullopt when the .gltf or that .bin is missing or
// the .bin is not as long as the .gltf says.
struct GltfPair {
  nlohmann::json document;
  std::string bin;
  bool operator==(const GltfPair&) const = default;
};

std::optional<GltfPair> readPair(const fs::path& gltf) {
  std::error_code ec;
  if (!fs::is_regular_file(gltf, ec)) return std::nullopt;
  GltfPair pair;
  pair.document = nlohmann::json::parse(readWholeFile(gltf), nullptr, false);
  if (!pair.document.is_object()) return std::nullopt;
  auto& buffer = pair.document["buffers"][0];
  const fs::path bin = gltf.parent_path() / buffer["uri"].get<std::string>();
  if (!fs::is_regular_file(bin, ec)) return std::nullopt;
  pair.bin = readWholeFile(bin);
  if (buffer["byteLength"].get<std::size_t>() != pair.bin.size()) return std::nullopt;
  buffer.erase("uri");
  return pair;
}

// The pair a lone, undisturbed export of `clip` writes.
GltfPair referencePair(const fs::path& clip, const fs::path& dir, const std::string& name) {
  const fs::path out = dir / (name + ".gltf");
  const CommandResult r = cli("export " + q(clip) + " -o " + q(out));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  auto pair = readPair(out);
  EXPECT_TRUE(pair) << "reference export of " << clip;
  return pair.value_or(GltfPair{});
}

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// LeakSanitizer cannot run under ptrace: in the sanitizer build a CLI traced by strace ends with
// "LeakSanitizer has encountered a fatal error" and exit 1 after doing its work. Traced runs go
// without the leak check (every other check stays; the untraced tests keep it).
constexpr const char* kNoLeakCheckUnderPtrace = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1";

// The path of strace when it can trace here (installed, ptrace allowed); empty otherwise.
std::string usableStrace() {
  const CommandResult which = testing::runCommand("command -v strace");
  const std::string strace = which.out.substr(0, which.out.find('\n'));
  if (which.exitCode != 0 || strace.empty() ||
      testing::runCommand(shellQuote(strace) + " -o /dev/null true").exitCode != 0) {
    return {};
  }
  return strace;
}

class FaultInjection : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("chaoreo-faults-" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "ref");
    fs::create_directories(root_ / "out");
    out_ = root_ / "out";
  }
  void TearDown() override {
    if (mounted_) ::umount2(out_.c_str(), MNT_DETACH);
    fs::remove_all(root_);
  }

  // A disk at out_ with room for `bytes` (rounded up to pages): a tmpfs when we may mount
  // (root, as in CI); else the caller limits the file size instead (RLIMIT_FSIZE with SIGXFSZ
  // ignored, so that write() fails with EFBIG as on a full disk rather than killing the
  // process), which only catches a file larger than the limit. Returns the shell prefix.
  std::string smallDiskPrefix(std::uintmax_t bytes) {
    const std::string size = "size=" + std::to_string((bytes + 4095) / 4096 * 4096);
    if (::geteuid() == 0 && ::mount("tmpfs", out_.c_str(), "tmpfs", 0, size.c_str()) == 0) {
      mounted_ = true;
      return "";
    }
    return "trap '' XFSZ; ulimit -f 256; ";
  }

  // What the files in `dir` take on a tmpfs: whole 4 kB pages.
  static std::uintmax_t pagesIn(const fs::path& dir) {
    std::uintmax_t total = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.is_regular_file()) total += (entry.file_size() + 4095) / 4096 * 4096;
    }
    return total;
  }
  static std::uintmax_t pagesOf(const fs::path& file) {
    return (fs::file_size(file) + 4095) / 4096 * 4096;
  }

  fs::path root_;
  fs::path out_;
  bool mounted_ = false;
  const fs::path small_ = testing::corpusFile("parser-cases/test_simple.bvh");
  const fs::path medium_ = testing::corpusFile("cmu-modern-dance-iclone/005_11.bvh");
  const fs::path large_ = testing::corpusFile("cmu-modern-dance-iclone/005_02.bvh");
};

TEST_F(FaultInjection, AFullDiskLeavesTheOldGltfPairWhole) {
  // Room for the old pair and the new .bin but not the new .gltf: the disk fills between the
  // two files, where a .bin written over the old one would leave the old .gltf mismatched.
  const fs::path ref = root_ / "ref";
  fs::create_directories(ref / "new");
  ASSERT_EQ(cli("export " + q(small_) + " -o " + q(ref / "old.gltf")).exitCode, 0);
  ASSERT_EQ(cli("export " + q(large_) + " -o " + q(ref / "new" / "p.gltf")).exitCode, 0);
  const std::uintmax_t newGltf = pagesOf(ref / "new" / "p.gltf");
  ASSERT_GT(newGltf, 16384u);
  const std::string prefix = smallDiskPrefix(pagesIn(ref) + pagesIn(ref / "new") - newGltf + 8192);
  const fs::path p = out_ / "p.gltf";
  CommandResult r = cli("export " + q(small_) + " -o " + q(p));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto before = readPair(p);
  ASSERT_TRUE(before);
  const auto filesBefore = filesIn(out_);
  r = cli("export " + q(large_) + " -o " + q(p), prefix);
  EXPECT_EQ(r.exitCode, 1) << (mounted_ ? "tmpfs" : "RLIMIT_FSIZE") << ": " << r.out;
  EXPECT_THAT(r.err, HasSubstr("write failed"));
  EXPECT_EQ(readPair(p), before) << "the old .gltf and the .bin it names are unchanged";
  EXPECT_EQ(filesIn(out_), filesBefore) << "no temporary or new .bin left behind";
  EXPECT_EQ(loadClip(p).motion.frameCount(), 2);
}

TEST_F(FaultInjection, AFullDiskLeavesTheOldVariationAndSidecarWhole) {
  // Room for the old pair and the new BVH but not the new sidecar.
  const fs::path ref = root_ / "ref";
  fs::create_directories(ref / "new");
  ASSERT_EQ(cli("vary " + q(small_) + " -o " + q(ref / "old.bvh")).exitCode, 0);
  ASSERT_EQ(
      cli("vary " + q(large_) + " -o " + q(ref / "new" / "v.bvh") + " --length 3000").exitCode, 0);
  const std::uintmax_t newSidecar = pagesOf(variationSidecarPath(ref / "new" / "v.bvh"));
  ASSERT_GT(newSidecar, 16384u);
  const std::string prefix =
      smallDiskPrefix(pagesIn(ref) + pagesIn(ref / "new") - newSidecar + 8192);
  const fs::path v = out_ / "v.bvh";
  CommandResult r = cli("vary " + q(small_) + " -o " + q(v));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string bvh = readWholeFile(v);
  const std::string sidecar = readWholeFile(variationSidecarPath(v));
  const auto filesBefore = filesIn(out_);
  r = cli("vary " + q(large_) + " -o " + q(v) + " --length 3000", prefix);
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_EQ(readWholeFile(v), bvh);
  EXPECT_EQ(readWholeFile(variationSidecarPath(v)), sidecar);
  EXPECT_EQ(filesIn(out_), filesBefore);
}

TEST_F(FaultInjection, AFailedRenameLeavesTheOldFilesUntouched) {
  // The .gltf's name is taken by a folder: the rename fails, and the .bin beside it (here a
  // file of the user's with the old fixed name) must not have been replaced first.
  fs::create_directories(out_ / "q.gltf");
  writeFileAtomically(out_ / "q.bin", "the user's bytes");
  CommandResult r = cli("export " + q(medium_) + " -o " + q(out_ / "q.gltf"));
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_THAT(r.err, HasSubstr("q.gltf"));
  EXPECT_EQ(readWholeFile(out_ / "q.bin"), "the user's bytes");
  EXPECT_EQ(filesIn(out_), (std::vector<std::string>{".q.gltf.lock", "q.bin", "q.gltf"}));

  // A variation whose sidecar cannot be renamed into place: the BVH written first is put back.
  const fs::path v = out_ / "v.bvh";
  r = cli("vary " + q(small_) + " -o " + q(v));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string bvh = readWholeFile(v);
  fs::remove(variationSidecarPath(v));
  fs::create_directories(variationSidecarPath(v) / "occupied");
  r = cli("vary " + q(medium_) + " -o " + q(v));
  EXPECT_EQ(r.exitCode, 1) << r.out;
  EXPECT_THAT(r.err, HasSubstr("rename failed"));
  EXPECT_EQ(readWholeFile(v), bvh) << "the BVH was rolled back";
}

TEST_F(FaultInjection, ConcurrentExportsToOnePathLeaveAMatchingPair) {
  const GltfPair a = referencePair(small_, root_ / "ref", "a");
  const GltfPair b = referencePair(medium_, root_ / "ref", "b");
  ASSERT_NE(a, b);
  const fs::path p = out_ / "p.gltf";
  for (int round = 0; round < 6; ++round) {
    std::vector<std::unique_ptr<GuardedRun>> runs;
    for (int k = 0; k < 4; ++k) {
      runs.push_back(std::make_unique<GuardedRun>(
          std::vector<std::string>{cliPath(), "export", (k % 2 ? medium_ : small_).string(), "-o",
                                   p.string()},
          testing::GuardedLimits{.seconds = 60.0}));
    }
    for (auto& run : runs) {
      const auto result = run->wait();
      EXPECT_EQ(result.exitCode, 0) << result.err;
    }
    const auto now = readPair(p);
    ASSERT_TRUE(now) << "round " << round;
    EXPECT_TRUE(*now == a || *now == b) << "round " << round << ": a .gltf with another's .bin";
    // Each export deleted the .bin it replaced: one .gltf and one .bin (beside the lock).
    auto files = filesIn(out_);
    std::erase(files, ".p.gltf.lock");
    EXPECT_EQ(files.size(), 2u) << ::testing::PrintToString(files);
  }
}

// The race above made deterministic: strace holds writer A for half a second between its two
// renames (the .bin's, then the .gltf's) while writer B exports another clip to the same path.
// Without a lock and with one fixed .bin name, B's .bin ends up under A's .gltf (seen in 2 of
// 12 rounds of four racing exports; the free race above rarely hits the window). Skipped where
// strace cannot trace (not installed, or ptrace not allowed).
TEST_F(FaultInjection, AWriterHeldBetweenItsRenamesLeavesNoMixedPair) {
  const std::string strace = usableStrace();
  if (strace.empty()) GTEST_SKIP() << "strace cannot run here";
  const GltfPair a = referencePair(small_, root_ / "ref", "a");
  const GltfPair b = referencePair(medium_, root_ / "ref", "b");
  const fs::path p = out_ / "p.gltf";
  GuardedRun held({"/usr/bin/env", kNoLeakCheckUnderPtrace, strace, "-f", "-qq", "-o", "/dev/null",
                   "-e", "trace=rename", "-e", "inject=rename:delay_enter=500000:when=2", cliPath(),
                   "export", small_.string(), "-o", p.string()},
                  {.seconds = 60.0});
  // B starts once A has renamed its .bin into place (A is then held before its .gltf).
  const auto binIn = [&] {
    for (const auto& name : filesIn(out_))
      if (name.ends_with(".bin")) return true;
    return false;
  };
  for (int waited = 0; waited < 200 && !binIn(); ++waited)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(binIn()) << "writer A wrote no .bin within 10 s";
  const CommandResult r = cli("export " + q(medium_) + " -o " + q(p));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  const auto result = held.wait();
  EXPECT_EQ(result.exitCode, 0) << result.err;
  const auto now = readPair(p);
  ASSERT_TRUE(now) << "the .gltf does not match the .bin it names";
  EXPECT_TRUE(*now == a || *now == b) << "a .gltf with another export's .bin";
}

TEST_F(FaultInjection, SigkillDuringAGltfExportLeavesTheOldOrTheNewPair) {
  const GltfPair oldPair = referencePair(small_, root_ / "ref", "old");
  const GltfPair newPair = referencePair(large_, root_ / "ref", "new");
  const fs::path p = out_ / "p.gltf";
  bool sawOld = false;
  // Kill at moments spread over the export (it takes a few hundred ms on the large clip).
  for (int delayMs : {0, 30, 80, 150, 250, 400, 600, 900}) {
    CommandResult r = cli("export " + q(small_) + " -o " + q(p));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    GuardedRun run({cliPath(), "export", large_.string(), "-o", p.string()}, {.seconds = 60.0});
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    run.signal(SIGKILL);
    run.wait();
    const auto now = readPair(p);
    ASSERT_TRUE(now) << "killed after " << delayMs << " ms: no readable pair";
    EXPECT_TRUE(*now == oldPair || *now == newPair)
        << "killed after " << delayMs << " ms: a mixed pair";
    sawOld = sawOld || *now == oldPair;
  }
  EXPECT_TRUE(sawOld) << "no kill landed before the export finished";
}

// The SIGKILL above at the worst moment, every time: strace kills the export right before its
// second rename (the .bin is in place, the .gltf not yet). The old .gltf must still have its
// own .bin; before issue 15 the one fixed .bin name had just been replaced under it.
TEST_F(FaultInjection, ASigkillBetweenTheRenamesLeavesTheOldPair) {
  const std::string strace = usableStrace();
  if (strace.empty()) GTEST_SKIP() << "strace cannot run here";
  const GltfPair oldPair = referencePair(small_, root_ / "ref", "old");
  const fs::path p = out_ / "p.gltf";
  ASSERT_EQ(cli("export " + q(small_) + " -o " + q(p)).exitCode, 0);
  GuardedRun killed({"/usr/bin/env", kNoLeakCheckUnderPtrace, strace, "-f", "-qq", "-o",
                     "/dev/null", "-e", "trace=rename", "-e", "inject=rename:signal=SIGKILL:when=2",
                     cliPath(), "export", medium_.string(), "-o", p.string()},
                    {.seconds = 60.0});
  const auto result = killed.wait();
  EXPECT_NE(result.exitCode, 0) << "the export was not killed";
  const auto now = readPair(p);
  ASSERT_TRUE(now) << "the .gltf does not match the .bin it names";
  EXPECT_EQ(*now, oldPair);
  EXPECT_EQ(loadClip(p).motion.frameCount(), 2);
}

}  // namespace
}  // namespace chaoreo
