#pragma once
// Turns a BvhDocument (Euler channels) into a Clip (quaternions, resolved translations).

#include <filesystem>
#include <optional>
#include <string>

#include "core/io/bvh_document.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct PositionConventionGuess {
  PositionConvention convention = PositionConvention::Additive;
  bool conventionsAgree = false;  // every joint with position channels has a zero OFFSET
  std::string reason;             // one sentence for `info` and the import dialog
};

// The documented rule (docs/bvh.md): among joints that have position channels and a
// non-zero OFFSET, a joint votes "replace" when the mean of its position channels over all
// frames lies nearer its OFFSET than the origin, else "additive". Majority wins; a tie or
// no voter gives additive (where no voter exists, both conventions give the same motion).
PositionConventionGuess detectPositionConvention(const BvhDocument& doc);

struct BvhImportOptions {
  std::optional<PositionConvention> positionConvention;  // nullopt: detect
};

// Converts every frame; quaternions are made sign-continuous along time.
Clip clipFromBvh(const BvhDocument& doc, const BvhImportOptions& options = {});

// Reads and converts a file; the clip's warnings hold the document's plus the convention used.
Clip loadBvh(const std::filesystem::path& path, const BvhImportOptions& options = {});

}  // namespace chaoreo
