#pragma once
// FBX files nested `depth` levels deep, ASCII and binary, for the tests of fbx_precheck.h:
// Assimp's recursive FBX parsers overflow the stack on deep ones.

#include <cstdint>
#include <string>

namespace chaoreo::testing {

// An ASCII FBX with `depth` nested scopes (braces in a comment and in strings, one spanning
// two lines, that are not scopes).
inline std::string asciiFbx(int depth) {
  std::string text = "; FBX 7.4.0 project file\n; a { in a comment\nObjects:  {\n";
  for (int i = 0; i < depth - 1; ++i) text += "  A: \"a { in a \n string\" {\n";
  for (int i = 0; i < depth; ++i) text += "}\n";
  return text;
}

// The same nesting as asciiFbx behind an FBX string `"\"`, which a JSON reader takes for the
// start of a string that never ends (no bracket counted): the file Assimp's FBX importer gets
// when it is named .gltf and the glTF importers decline it.
inline std::string asciiFbxBehindAJsonString(int depth) {
  std::string text = "; FBX 7.4.0 project file\nObjects: \"\\\" {\n";
  for (int i = 0; i < depth - 1; ++i) text += "  A: {\n";
  for (int i = 0; i < depth; ++i) text += "}\n";
  return text;
}

inline void appendU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// A binary FBX (version 7400, 32-bit offsets) of `depth` records nested in one another, each
// named "A" with no properties, each nested list closed by its 13-byte null sentinel. With
// `zeroWordFirst`, the outermost record's nested list starts with a zero end offset, which
// Assimp steps over (and a walker that took it for the list's end did not descend).
inline std::string binaryFbx(int depth, bool zeroWordFirst = false) {
  std::string out("Kaydara FBX Binary  \0\x1a\0", 23);
  appendU32(out, 7400);
  constexpr std::uint32_t kRecord = 13 + 1;  // header + the name "A"
  const std::uint32_t gap = zeroWordFirst && depth > 1 ? 4 : 0;
  const auto start = static_cast<std::uint32_t>(out.size());
  const auto n = static_cast<std::uint32_t>(depth);
  // Record k (0 outermost) nests record k+1. The innermost nests nothing and ends where the
  // sentinels begin; record k ends after the n-1-k sentinels of the records inside it and
  // its own.
  for (std::uint32_t k = 0; k < n; ++k) {
    appendU32(out, start + n * kRecord + gap + (n - 1 - k) * 13u);
    appendU32(out, 0);  // properties
    appendU32(out, 0);  // property bytes
    out.push_back(1);
    out.push_back('A');
    if (k == 0) out.append(gap, '\0');
  }
  for (std::uint32_t k = 0; k + 1 < n; ++k) out.append(13, '\0');
  out.append(13, '\0');  // the footer's zero that ends the top level
  return out;
}

}  // namespace chaoreo::testing
