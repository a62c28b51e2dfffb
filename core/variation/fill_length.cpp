#include "core/variation/fill_length.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace chaoreo {

std::string_view smoothingModeName(SmoothingMode mode) {
  return mode == SmoothingMode::KeepLength ? "keep-length" : "insert";
}

std::optional<SmoothingMode> smoothingModeFromName(std::string_view name) {
  if (name == "keep-length") return SmoothingMode::KeepLength;
  if (name == "insert") return SmoothingMode::Insert;
  return std::nullopt;
}

int FillLength::framesFor(double frameTime, int naturalFrames) const {
  switch (unit) {
    case Unit::Frames:
      return std::max(1, static_cast<int>(value));
    case Unit::Seconds:
      return std::max(1, static_cast<int>(std::lround(value / frameTime)));
    case Unit::Natural:
      break;
  }
  const int minimum =
      std::max(1, static_cast<int>(std::lround(kMinimumNaturalFillSeconds / frameTime)));
  return std::max(naturalFrames, minimum);
}

std::string FillLength::describe() const {
  switch (unit) {
    case Unit::Frames:
      return fmt::format("{} frames", static_cast<int>(value));
    case Unit::Seconds:
      return fmt::format("{} s", value);
    case Unit::Natural:
      break;
  }
  return "natural";
}

std::optional<std::string> FillLength::validate() const {
  if (unit == Unit::Natural) return std::nullopt;
  if (!std::isfinite(value) || value <= 0.0) {
    return fmt::format("a fill length must be positive, not {}", value);
  }
  if (unit == Unit::Frames && value != std::floor(value)) {
    return fmt::format("a fill length in frames must be a whole number, not {}", value);
  }
  if (unit == Unit::Frames && value > kMaxFillFrames) {
    return fmt::format("a fill of {} frames is over the limit of {} frames", value, kMaxFillFrames);
  }
  if (unit == Unit::Seconds && value > 3600.0) {
    return fmt::format("a fill of {} s is over an hour", value);
  }
  return std::nullopt;
}

std::optional<FillLength> parseFillLength(std::string_view text) {
  const bool seconds = text.ends_with('s');
  if (seconds) text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  const FillLength length =
      seconds ? FillLength::seconds(value) : FillLength{FillLength::Unit::Frames, value};
  if (length.validate()) return std::nullopt;
  return length;
}

}  // namespace chaoreo
