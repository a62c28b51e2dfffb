#include "core/io/fbx_precheck.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/file_error.h"

namespace chaoreo {
namespace {

// Assimp takes a file for binary FBX on these 18 bytes alone (FBXImporter::InternReadFile).
constexpr std::string_view kBinaryMagic = "Kaydara FBX Binary";

[[noreturn]] void tooDeep(const std::filesystem::path& path, int line, const std::string& where) {
  throw FileError(path.string(), line,
                  fmt::format("FBX nested deeper than {} levels{}", kMaxFbxDepth, where));
}

// Whether Assimp may hand the file to its FBX importer: by the extension, or, when the
// importers of the extension (.gltf, .glb) decline it, by its signature check, which looks
// for "fbx" in the first 200 bytes, any case, NUL bytes dropped (FBXImporter::CanRead). A
// .dae goes to COLLADA's importer alone, and a GLB (its magic) to glTF's, whatever they say
// ("FBX2glTF" or "FBX COLLADA exporter" is common in their heads, and the binary chunk of a
// GLB holds braces at random).
bool assimpMayReadAsFbx(const std::filesystem::path& path, std::string_view bytes) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".fbx") return true;
  if (extension == ".dae" || bytes.substr(0, 4) == "glTF") return false;
  std::string head;
  for (const char c : bytes.substr(0, 200)) {
    if (c != '\0') head.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return head.find("fbx") != std::string::npos;
}

// ASCII, as Assimp's tokenizer reads it (FBXTokenizer.cpp): `{` opens a scope and `}` closes
// it; a string runs from `"` to the next `"`, across lines; `;` outside a string comments
// to the end of the line. Where Assimp would stop on a malformed token this goes on, so it
// refuses at least what Assimp's recursive parser would descend.
void checkAscii(const std::filesystem::path& path, std::string_view text) {
  int depth = 0;
  int line = 1;
  bool inString = false;
  bool inComment = false;
  for (const char c : text) {
    if (c == '\n') {
      ++line;
      inComment = false;
    } else if (inComment) {
    } else if (inString) {
      inString = c != '"';
    } else if (c == '"') {
      inString = true;
    } else if (c == ';') {
      inComment = true;
    } else if (c == '{') {
      if (++depth > kMaxFbxDepth) tooDeep(path, line, "");
    } else if (c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
}

std::uint64_t readLittleEndian(std::string_view bytes, std::uint64_t at, std::uint64_t size) {
  std::uint64_t value = 0;
  for (std::uint64_t k = size; k-- > 0;)
    value = (value << 8) | static_cast<unsigned char>(bytes[static_cast<std::size_t>(at + k)]);
  return value;
}

// Binary, as Assimp's ReadScope (FBXBinaryTokenizer.cpp) walks it, with a stack instead of its
// recursion. A record is its end offset, property count, property bytes, a 1-byte name
// length and the name, its properties, then, when it ends later than that, the records nested
// in it, up to a null sentinel of 13 bytes (25 from version 7500) before its end. A zero end
// offset stops the top level, but inside a record Assimp only steps over it and reads on, so
// the walk does too (a walk that took it for the list's end skipped what Assimp descends).
// Where Assimp would throw, the walk stops: its tokenizer then refuses the file before its
// recursive parser runs.
void checkBinary(const std::filesystem::path& path, std::string_view bytes) {
  constexpr std::uint64_t kHeader = 27;  // the magic, 5 bytes Assimp skips, a 4-byte version
  const std::uint64_t size = bytes.size();
  if (size < kHeader) return;
  const std::uint64_t field = readLittleEndian(bytes, 23, 4) >= 7500 ? 8 : 4;
  const std::uint64_t sentinel = 3 * field + 1;
  std::vector<std::uint64_t> childrenEnd;  // per open record: where its nested records stop
  std::uint64_t pos = kHeader;
  while (true) {
    const std::uint64_t limit = childrenEnd.empty() ? size : childrenEnd.back();
    if (pos >= limit) {
      if (childrenEnd.empty()) return;
      pos = limit + sentinel;  // after the sentinel, at the record's end
      childrenEnd.pop_back();
      continue;
    }
    const std::uint64_t start = pos;
    if (limit - pos < field) return;
    const std::uint64_t end = readLittleEndian(bytes, pos, field);
    pos += field;
    if (end == 0) {
      if (childrenEnd.empty()) return;
      continue;
    }
    if (end > limit || end < pos || limit - pos < 2 * field + 1) return;
    const std::uint64_t propertyBytes = readLittleEndian(bytes, pos + field, field);
    const auto nameLength =
        static_cast<unsigned char>(bytes[static_cast<std::size_t>(pos + 2 * field)]);
    pos += 2 * field + 1;
    if (limit - pos < nameLength) return;
    pos += nameLength;
    if (pos > end || end - pos < propertyBytes) return;  // past the record's end: an error
    pos += propertyBytes;
    if (pos == end) continue;
    if (end - pos < sentinel) return;
    // This record is level childrenEnd.size() + 1; the records in it one more.
    if (childrenEnd.size() + 1 >= static_cast<std::size_t>(kMaxFbxDepth)) {
      tooDeep(path, 0, fmt::format(" (the record at byte {})", start));
    }
    childrenEnd.push_back(end - sentinel);
  }
}

}  // namespace

void precheckFbxForAssimp(const std::filesystem::path& path, std::string_view bytes) {
  if (bytes.substr(0, kBinaryMagic.size()) == kBinaryMagic) {
    checkBinary(path, bytes);
  } else if (assimpMayReadAsFbx(path, bytes)) {
    checkAscii(path, bytes);
  }
}

}  // namespace chaoreo
