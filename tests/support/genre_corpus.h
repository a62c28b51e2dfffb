#pragma once
// One genre of the shared corpus (one folder, one skeleton) as a training corpus, for the
// benchmarks and tests that train on it. Found through corpus.h like every corpus file.

#include <string>

#include "core/grammar/corpus.h"

namespace chaoreo::testing {

// Every *.bvh directly in corpusRoot() / folder, e.g. "cmu-salsa-beemsoft".
Corpus loadGenreCorpus(const std::string& folder);

}  // namespace chaoreo::testing
