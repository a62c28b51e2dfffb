#pragma once
// FNV-1a, 64 bits: enough to tell a damaged or mismatched file from the intended one (not a
// security hash). Used by the model file's payload check and the names and records that tie
// multi-file outputs together (a .gltf's .bin, a variation's BVH).

#include <cstdint>
#include <string_view>

namespace chaoreo {

inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace chaoreo
