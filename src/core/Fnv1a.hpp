#pragma once
// 64-bit FNV-1a over bytes: the content keys of the hydrodynamic cache, the state-space fit cache and the
// campaign journals (names and mismatch checks, not cryptographic).
#include <cstddef>
#include <cstdint>
#include <string>

namespace monotower {

inline constexpr std::uint64_t kFnv1aBasis = 14695981039346656037ull;  // FNV-1a 64 offset basis

/// Continues the digest h over n bytes at p (start with kFnv1aBasis).
inline std::uint64_t fnv1a64(const void* p, std::size_t n, std::uint64_t h = kFnv1aBasis) {
  const auto* c = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= c[i];
    h *= 1099511628211ull;  // FNV prime
  }
  return h;
}

inline std::uint64_t fnv1a64(const std::string& text, std::uint64_t h = kFnv1aBasis) {
  return fnv1a64(text.data(), text.size(), h);
}

}  // namespace monotower
