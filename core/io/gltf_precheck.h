#pragma once
// Checks a .gltf or .glb for what Assimp 5.2 (the importer we link) crashes on, before Assimp
// reads it: found by fuzz_gltf_import (docs/fuzzing.md). Assimp dereferences a null pointer
// for a skin without `inverseBindMatrices` (optional in glTF 2.0, identity matrices), and
// allocates whatever a .glb's chunk header declares (up to 4 GB for a file of a few bytes),
// and its recursive JSON parser overflows the stack on deeply nested brackets.

#include <filesystem>
#include <string_view>

namespace chaoreo {

// JSON nesting a glTF may have (its schema needs 6 or so; `extras` are free-form): deeper is
// refused before Assimp's recursive parser sees it (2,000,000 levels crashed it).
inline constexpr int kMaxGltfJsonDepth = 64;

// Throws FileError naming the file and the problem; files that are not glTF (by extension) and
// glTF whose JSON cannot be found or parsed are left to Assimp, which reports them itself.
void precheckGltfForAssimp(const std::filesystem::path& path, std::string_view bytes);

}  // namespace chaoreo
