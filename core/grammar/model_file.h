#pragma once
// The trained-model file (docs/grammar.md): a first line "CHAOREO-GRAMMAR <version>", a
// second line "bytes <n> fnv1a64 <16 hex digits>" describing the payload, then a JSON payload
// (skeleton, mask, settings, vocabularies, transition counts, influence counts, stats).
// Weights are recomputed from counts on load, so they always match the stored policy.

#include <filesystem>

#include "core/grammar/grammar_model.h"

namespace chaoreo {

inline constexpr int kGrammarModelFormatVersion = 1;

// Written atomically (writeFileAtomically). Throws FileError.
void saveGrammarModel(const std::filesystem::path& path, const GrammarModel& model);

// Throws FileError naming the file, the line (1 or 2 for header problems, 0 inside the
// payload) and the problem: not a model file, older or newer format version, truncated
// (fewer payload bytes than declared), corrupt (checksum mismatch, bad JSON, missing or
// out-of-range fields).
GrammarModel loadGrammarModel(const std::filesystem::path& path);

}  // namespace chaoreo
