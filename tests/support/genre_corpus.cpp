#include "tests/support/genre_corpus.h"

#include <vector>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"

namespace chaoreo::testing {

Corpus loadGenreCorpus(const std::string& folder) {
  std::vector<Clip> clips;
  for (const auto& path : corpusBvhFiles()) {
    if (path.parent_path().filename() == folder) clips.push_back(loadBvh(path));
  }
  return Corpus(std::move(clips));
}

}  // namespace chaoreo::testing
