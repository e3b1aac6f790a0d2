// FNV-1a, 64 bit: the one hash of bytes the project uses (space file checksums, demo space
// keys, the pin store's file keys). Fast and stable across builds; not cryptographic.
#pragma once
#include <cstdint>
#include <string_view>

namespace manimo {

constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;  // the standard offset basis

// Hash of `bytes`, continuing from `h` (so several pieces can be hashed as one stream).
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1a64Offset) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace manimo
