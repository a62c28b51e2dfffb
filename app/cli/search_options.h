#pragma once
// The in-betweening search options shared by interpolate, eval-inbetween and smooth:
// --strategy, --weight, --beam, --max-nodes, --max-expansions, --time-ms (docs/cli.md).

#include <CLI/CLI.hpp>
#include <string>

#include "core/search/search_settings.h"

namespace chaoreo::cli {

struct SearchOptions {
  std::string strategy = "wastar";
  SearchSettings settings;

  // `budgetScope` ends the budget options' help, e.g. "per search" or "per transition".
  void addTo(CLI::App& command, const std::string& budgetScope);
  // The settings with the parsed strategy (CLI11 has checked that the name is one).
  SearchSettings resolved() const;
};

}  // namespace chaoreo::cli
