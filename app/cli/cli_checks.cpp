#include "app/cli/cli_checks.h"

#include <fmt/format.h>

#include <cctype>
#include <iostream>

#include "core/io/clip_loader.h"
#include "core/io/file_error.h"
#include "core/io/output_budget.h"
#include "core/io/same_file.h"

namespace chaoreo::cli {

void refuseOverwritingInputs(const std::vector<std::filesystem::path>& outputs,
                             const std::vector<std::filesystem::path>& inputs, bool force) {
  if (force) return;
  for (const auto& input : inputs) {
    for (const auto& output : outputs) {
      if (!isSameFile(output, input)) continue;
      throw UsageError(fmt::format(
          "{}: the output is the input file {}; writing it would destroy what is being read "
          "(choose another output, or add --force)",
          output.string(), input.string()));
    }
  }
}

void checkExactSearchSize(const GrammarModel& model, long long steps, const std::string& what) {
  long long states = 0;
  for (int j = 0; j < model.jointCount(); ++j) {
    if (model.isModelled(j)) states += model.stateCount(j);
  }
  const long long bytes = states * (steps + 1) * static_cast<long long>(sizeof(double));
  if (bytes > static_cast<long long>(kMaxOutputBytes)) {
    throw std::runtime_error(fmt::format(
        "{}: an exact-length search of {} steps over the model's {} states would need about {} "
        "MiB for its heuristic, over the output limit of {} MiB (docs/limits.md; use fewer "
        "frames or --free-length)",
        what, steps, states, bytes >> 20, kMaxOutputBytes >> 20));
  }
}

void requireBvhInput(const std::filesystem::path& path, std::string_view command) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".bvh" || !isLoadableClip(path)) return;
  std::filesystem::path bvh = path;
  bvh.replace_extension(".bvh");
  throw FileError(path.string(), 0,
                  fmt::format("a {} clip; {} reads BVH files only: convert it first with "
                              "`chaoreo-cli export {} -o {}`",
                              ext.substr(1), command, path.string(), bvh.string()));
}

void printWarnings(const Clip& clip) {
  for (const auto& w : clip.warnings) std::cerr << "warning: " << w << "\n";
}

}  // namespace chaoreo::cli
