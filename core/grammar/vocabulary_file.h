#pragma once
// Human-readable vocabulary files: what a dancer edits to replace a learned vocabulary with
// their own library (docs/grammar.md):
//   {"format": "chaoreo-vocabulary", "version": 1,
//    "joints": {"LeftUpLeg": {"states": [{"q": [w, x, y, z], "label": "passe"}, ...]}, ...}}
// "label" is optional; quaternions need not be unit or canonical (they are normalised).

#include <filesystem>
#include <map>
#include <string>

#include "core/grammar/grammar_model.h"
#include "core/grammar/vocabulary.h"

namespace chaoreo {

// JSON nesting a vocabulary file may have (the format needs 4).
inline constexpr int kMaxVocabularyJsonDepth = 16;

using VocabularySet = std::map<std::string, Vocabulary>;  // joint name -> vocabulary

// Every modelled joint's vocabulary of `model`.
VocabularySet vocabulariesOf(const GrammarModel& model);

// Throws FileError.
void saveVocabularies(const std::filesystem::path& path, const VocabularySet& vocabularies);
// Throws FileError for unreadable files, bad JSON, a wrong format/version, an empty state list
// or a bad quaternion (the problem names the joint and state index).
VocabularySet loadVocabularies(const std::filesystem::path& path);

}  // namespace chaoreo
