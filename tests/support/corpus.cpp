#include "tests/support/corpus.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace chaoreo::testing {

std::filesystem::path corpusRoot() {
  const char* env = std::getenv("CHAOREO_CORPUS");
  const std::filesystem::path root =
      env && *env ? std::filesystem::path(env)
                  : std::filesystem::path(CHAOREO_SOURCE_DIR) / ".." / "shared" / "corpus";
  if (!std::filesystem::is_directory(root)) {
    throw std::runtime_error("corpus not found at " + root.string() +
                             " (set CHAOREO_CORPUS to the folder holding the shared BVH corpus)");
  }
  return std::filesystem::weakly_canonical(root);
}

std::filesystem::path corpusFile(const std::string& relative) {
  const auto path = corpusRoot() / relative;
  if (!std::filesystem::exists(path)) throw std::runtime_error("corpus file missing: " + path.string());
  return path;
}

std::vector<std::filesystem::path> corpusBvhFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(corpusRoot())) {
    if (entry.is_regular_file() && entry.path().extension() == ".bvh") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path largestCorpusBvh() {
  const auto files = corpusBvhFiles();
  return *std::max_element(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return std::filesystem::file_size(a) < std::filesystem::file_size(b);
  });
}

}  // namespace chaoreo::testing
