#pragma once
// The trained-model file (docs/grammar.md): a first line "CHAOREO-GRAMMAR <version>", a
// second line "bytes <n> fnv1a64 <16 hex digits>" describing the payload, then a JSON payload
// (skeleton, mask, settings, vocabularies, transition counts, influence counts, stats).
// Weights are recomputed from counts on load, so they always match the stored policy.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/grammar/grammar_model.h"

namespace chaoreo {

// 2: settings gain bridge_mass and bridge_nearest (the kinematic prior, docs/grammar.md).
inline constexpr int kGrammarModelFormatVersion = 2;
// Version 1 still loads, with the kinematic prior's defaults.
inline constexpr int kOldestGrammarModelFormatVersion = 1;

// Limits a model file must respect (docs/limits.md); each count is checked before anything
// is allocated from it, so a hostile file fails with a FileError instead of exhausting memory.
inline constexpr std::uintmax_t kMaxGrammarModelBytes = std::uintmax_t{256} << 20;  // 256 MiB
inline constexpr int kMaxModelJoints = 10'000;             // as kMaxBvhJoints
inline constexpr int kMaxModelChannelsPerJoint = 6;        // as in BVH
inline constexpr int kMaxModelStatesPerJoint = 100'000;    // vocabulary states
inline constexpr int kMaxModelEdgesPerJoint = 10'000'000;  // transition / influence entries
inline constexpr std::int64_t kMaxModelCount = std::int64_t{1} << 40;  // one edge's count
inline constexpr int kMaxModelJsonDepth = 16;  // nesting of the payload (it needs 5)

// Whether the payload's checksum is verified. The application always verifies; only a fuzz
// target skips it, so that mutated payloads reach the JSON and model checks behind it.
enum class ChecksumPolicy { Verify, Skip };

// Written atomically (writeFileAtomically). Throws FileError.
void saveGrammarModel(const std::filesystem::path& path, const GrammarModel& model);

// The file's contents (header lines and payload) as saveGrammarModel writes them.
std::string formatGrammarModel(const GrammarModel& model);

// Throws FileError naming the file, the line (1 or 2 for header problems, 0 inside the
// payload) and the problem: not a model file, older or newer format version, truncated
// (fewer payload bytes than declared), corrupt (checksum mismatch, bad JSON, missing or
// out-of-range fields).
GrammarModel loadGrammarModel(const std::filesystem::path& path);

// The same from bytes in memory; `sourceName` is the file name FileError reports.
GrammarModel parseGrammarModel(std::span<const std::byte> bytes, const std::string& sourceName,
                               ChecksumPolicy checksum = ChecksumPolicy::Verify);

}  // namespace chaoreo
