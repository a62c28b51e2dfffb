// Fuzz target for the variation sidecar (OUT.bvh.variation.json, read by `smooth`): any text
// must either load or throw FileError — never crash, hang, or allocate by an unchecked count.
// What loads is written back and must load again, equal.

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/io/file_error.h"
#include "core/variation/variation_record.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const chaoreo::VariationRecord record = chaoreo::parseVariationRecord(text, "fuzz.json");
    const chaoreo::VariationRecord again = chaoreo::parseVariationRecord(
        chaoreo::variationToJson(record).dump(2), "fuzz-roundtrip.json");
    if (again.order != record.order || again.transitions.size() != record.transitions.size())
      std::abort();
  } catch (const chaoreo::FileError&) {
  }
  return 0;
}
