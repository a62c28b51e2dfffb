// Fuzz target for the grammar model loader: any bytes must either load or throw FileError —
// never crash, hang, or allocate by an unchecked count. The checksum is skipped so mutated
// payloads reach the JSON and model checks behind it (the application always verifies).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/grammar/model_file.h"
#include "core/io/file_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
    const chaoreo::GrammarModel model =
        chaoreo::parseGrammarModel(bytes, "fuzz.model", chaoreo::ChecksumPolicy::Skip);
    // What we write, we must read back, checksum and all.
    const std::string saved = chaoreo::formatGrammarModel(model);
    chaoreo::parseGrammarModel(std::as_bytes(std::span(saved)), "fuzz-roundtrip.model");
  } catch (const chaoreo::FileError&) {
  }
  return 0;
}
