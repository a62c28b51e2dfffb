#pragma once
// Checks every chaoreo-cli command makes before it writes (docs/cli.md, "Exit codes").

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/motion/motion.h"

namespace chaoreo::cli {

// A command line that cannot be run as given: main() exits with code 2, like CLI11's own
// parse errors. Everything else a command throws (bad input, I/O) exits with code 1.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws UsageError when an output is one of the inputs (same device and inode), unless
// `force`: the input would be replaced before (or while) it is read.
void refuseOverwritingInputs(const std::vector<std::filesystem::path>& outputs,
                             const std::vector<std::filesystem::path>& inputs, bool force);

// Throws std::runtime_error (exit 1) when an exact-length search of `steps` steps over `model`
// would need a heuristic table over the output limit (docs/limits.md): one double per state
// of every modelled joint and step (core/search/synchronised_heuristic.h).
void checkExactSearchSize(const GrammarModel& model, long long steps, const std::string& what);

// Throws FileError (exit 1) when `path` is a clip of another format by its extension (.gltf,
// .glb, .fbx, .dae): `command` reads BVH only, and the message says how to convert the clip
// (the BVH reader would only say what it expected).
void requireBvhInput(const std::filesystem::path& path, std::string_view command);

// The clip's load warnings (a Frame Time of 0 read as 1/30 s, ...) on stderr, one per line.
void printWarnings(const Clip& clip);

}  // namespace chaoreo::cli
