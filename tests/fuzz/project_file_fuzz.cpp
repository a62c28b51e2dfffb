// Fuzz target for the project loader: any text must either load or throw FileError — never
// crash, hang, or allocate by an unchecked count. No base folder, so no path is looked up.

#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/file_error.h"
#include "core/project/project_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const chaoreo::Project project = chaoreo::parseProject(text, {}, "fuzz.chaoreo");
    // What we write, we must read back.
    chaoreo::parseProject(chaoreo::formatProject(project, {}), {}, "fuzz-roundtrip.chaoreo");
  } catch (const chaoreo::FileError&) {
  }
  return 0;
}
