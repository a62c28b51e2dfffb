#include "core/variation/smoothing_choice.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace chaoreo {

std::string_view smoothingUnitName(SmoothingChoice::Unit unit) {
  switch (unit) {
    case SmoothingChoice::Unit::Frames:
      return "frames";
    case SmoothingChoice::Unit::Seconds:
      return "seconds";
    case SmoothingChoice::Unit::Counts:
      return "counts";
    case SmoothingChoice::Unit::Natural:
      break;
  }
  return "natural";
}

std::optional<SmoothingChoice::Unit> smoothingUnitFromName(std::string_view name) {
  for (const auto unit : {SmoothingChoice::Unit::Natural, SmoothingChoice::Unit::Frames,
                          SmoothingChoice::Unit::Seconds, SmoothingChoice::Unit::Counts}) {
    if (name == smoothingUnitName(unit)) return unit;
  }
  return std::nullopt;
}

std::optional<FillLength> SmoothingChoice::fillLength(double tempoBpm) const {
  if (validate()) return std::nullopt;
  switch (unit) {
    case Unit::Frames:
      return FillLength::frames(static_cast<int>(value));
    case Unit::Seconds:
      return FillLength::seconds(value);
    case Unit::Counts:
      if (!(tempoBpm > 0.0)) return std::nullopt;
      return FillLength::seconds(value * 60.0 / tempoBpm);
    case Unit::Natural:
      break;
  }
  return FillLength::natural();
}

std::optional<std::string> SmoothingChoice::validate() const {
  switch (unit) {
    case Unit::Natural:
      return std::nullopt;
    case Unit::Frames:
      return FillLength{FillLength::Unit::Frames, value}.validate();
    case Unit::Seconds:
      return FillLength::seconds(value).validate();
    case Unit::Counts:
      if (!std::isfinite(value) || value <= 0.0)
        return fmt::format("a fill length must be positive, not {}", value);
      // As many counts as an hour at the fastest tempo anyone dances to (300 bpm).
      if (value > 18000.0) return fmt::format("a fill of {} counts is over an hour", value);
      return std::nullopt;
  }
  return std::nullopt;
}

std::string SmoothingChoice::describe() const {
  switch (unit) {
    case Unit::Frames:
      return fmt::format("{} frames", static_cast<int>(value));
    case Unit::Seconds:
      return fmt::format("{} s", value);
    case Unit::Counts:
      return fmt::format("{} counts", value);
    case Unit::Natural:
      break;
  }
  return "natural length";
}

nlohmann::json smoothingChoiceToJson(const SmoothingChoice& choice) {
  return {{"mode", smoothingModeName(choice.mode)},
          {"unit", smoothingUnitName(choice.unit)},
          {"value", choice.value}};
}

SmoothingChoice smoothingChoiceFromJson(const nlohmann::json& object, const std::string& where) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("{}: {}", where, what));
  };
  if (!object.is_object()) fail("is not an object");
  const auto text = [&](const char* key) {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_string()) fail(fmt::format("\"{}\" is missing or not a string", key));
    return it->get<std::string>();
  };
  SmoothingChoice choice;
  const std::string mode = text("mode");
  const auto m = smoothingModeFromName(mode);
  if (!m) fail(fmt::format("mode \"{}\" is not keep-length or insert", mode));
  const std::string unit = text("unit");
  const auto u = smoothingUnitFromName(unit);
  if (!u) fail(fmt::format("unit \"{}\" is not natural, frames, seconds or counts", unit));
  const auto value = object.find("value");
  if (value == object.end() || !value->is_number()) fail("\"value\" is missing or not a number");
  choice.mode = *m;
  choice.unit = *u;
  choice.value = value->get<double>();
  if (auto problem = choice.validate()) fail(*problem);
  return choice;
}

}  // namespace chaoreo
