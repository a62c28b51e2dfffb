#pragma once
// The one way tests and benchmarks find the shared real-world corpus: $CHAOREO_CORPUS if
// set, else ../shared/corpus beside the source tree. It is never copied into the repo.

#include <filesystem>
#include <string>
#include <vector>

namespace chaoreo::testing {

// Throws std::runtime_error (a test failure, not a skip) when the corpus is missing.
std::filesystem::path corpusRoot();

// corpusRoot() / relative, which must exist.
std::filesystem::path corpusFile(const std::string& relative);

// Every *.bvh under the corpus, sorted.
std::vector<std::filesystem::path> corpusBvhFiles();

// The largest *.bvh under the corpus (for throughput benchmarks).
std::filesystem::path largestCorpusBvh();

}  // namespace chaoreo::testing
