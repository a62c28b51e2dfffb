#pragma once
// What the dancer chose in the editor's smoothing controls, saved in the project: how long a
// fill is (the search's natural length, frames, seconds or musical counts) and whether it
// keeps the dance's length or is inserted (fill_length.h). Counts are beats of the project's
// sound track, so they become seconds only against its tempo, when a fill is made. The project
// keeps it in the editor's part of its view ("view": {"editor": {"smoothing": ...}}): the CLI
// takes the same choice from its options (--fill-frames, --fill-seconds, --mode).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "core/variation/fill_length.h"

namespace chaoreo {

struct SmoothingChoice {
  enum class Unit { Natural, Frames, Seconds, Counts };
  SmoothingMode mode = SmoothingMode::KeepLength;
  Unit unit = Unit::Natural;
  double value = 0.0;  // frames, seconds or counts; unused for Natural

  // The fill length to smooth with: counts at `tempoBpm` beats per minute. nullopt when the
  // choice is in counts and the tempo is unknown (<= 0), or the choice is not valid.
  std::optional<FillLength> fillLength(double tempoBpm) const;
  // A sentence naming the problem (not positive, not finite, fractional frames, too long), or
  // nullopt.
  std::optional<std::string> validate() const;
  // "natural length", "24 frames", "0.5 s", "4 counts".
  std::string describe() const;

  bool operator==(const SmoothingChoice&) const = default;
};

std::string_view smoothingUnitName(SmoothingChoice::Unit unit);  // natural|frames|seconds|counts
std::optional<SmoothingChoice::Unit> smoothingUnitFromName(std::string_view name);

// {"mode": "keep-length"|"insert", "unit": "natural"|..., "value": number}.
nlohmann::json smoothingChoiceToJson(const SmoothingChoice& choice);
// Throws std::invalid_argument with a sentence naming the member under `where` and what is
// wrong with it (missing, of the wrong type, an unknown name, a value validate() refuses).
SmoothingChoice smoothingChoiceFromJson(const nlohmann::json& object, const std::string& where);

}  // namespace chaoreo
