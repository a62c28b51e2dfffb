#include "app/cli/commands.h"

namespace chaoreo::cli {

void PositionOption::addTo(CLI::App& command) {
  command
      .add_option("--positions", value,
                  "How position channels relate to OFFSET: auto (detect, see docs/bvh.md), "
                  "additive (OFFSET + channels, like three.js) or replace (channels only, like Blender)")
      ->check(CLI::IsMember({"auto", "additive", "replace"}))
      ->capture_default_str();
}

std::optional<PositionConvention> PositionOption::convention() const {
  if (value == "additive") return PositionConvention::Additive;
  if (value == "replace") return PositionConvention::Replace;
  return std::nullopt;
}

}  // namespace chaoreo::cli
