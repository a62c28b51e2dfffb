#pragma once
// The exemplar fill's options shared by eval-inbetween (and any command that fills gaps from
// the corpus): --seam-half-life, --warps, --end-weight, --velocity-weight, --likelihood-weight,
// --coordination-weight, --detail-gain, --root-gain, --root-yaw-gain, --root-travel-gain,
// --foot-lock, --foot-lock-fill-speed, --foot-lock-height
// (docs/cli.md, docs/search.md "Exemplar fill").

#include <CLI/CLI.hpp>

#include "core/inbetween/exemplar_fill.h"

namespace chaoreo::cli {

struct FillOptions {
  ExemplarFillOptions exemplar;
  void addTo(CLI::App& command);
};

}  // namespace chaoreo::cli
