#pragma once
// Checks an .fbx for nesting deeper than Assimp 5.2's recursive FBX parsers survive, before
// Assimp reads it: an ASCII FBX of 1,000,000 nested `A: {` scopes overflowed its stack (a
// segfault in `chaoreo-cli info`, issue 15), and the binary format nests records the same way.

#include <filesystem>
#include <string_view>

namespace chaoreo {

// Nesting an FBX may have: real files use under 10 (Objects > Geometry > LayerElement > ...).
inline constexpr int kMaxFbxDepth = 64;

// Throws FileError naming the file (and the line of an ASCII file, the byte of a binary one)
// when scopes or records nest deeper than kMaxFbxDepth in a file Assimp would read as FBX:
// one with the binary FBX magic, or an .fbx, or one whose head names FBX (Assimp falls back
// to that check when a .gltf/.glb is no glTF). Anything else malformed is left to Assimp,
// which reports it.
void precheckFbxForAssimp(const std::filesystem::path& path, std::string_view bytes);

}  // namespace chaoreo
