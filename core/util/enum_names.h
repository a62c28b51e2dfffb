#pragma once
// One way to name an enum's values for files, flags and JSON, and to read the names back:
// a table of {value, name} pairs per enum, and the two look-ups below over it. Every table
// lists all of its enum's values, so the fallback of enumName is only reached by a value
// made with a cast; each caller documents what it falls back to (the enum's default value's
// name where a name must stay readable by enumFromName, "?" where it is only shown).

#include <cstddef>
#include <optional>
#include <string_view>

namespace chaoreo {

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

// The name of `value` in `table`, or `fallback` when the table lacks it.
template <class Enum, std::size_t N>
constexpr std::string_view enumName(const EnumName<Enum> (&table)[N], Enum value,
                                    std::string_view fallback) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return fallback;
}

// The value named `name` in `table` (exact, case-sensitive), or nullopt.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> enumFromName(const EnumName<Enum> (&table)[N],
                                           std::string_view name) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

}  // namespace chaoreo
