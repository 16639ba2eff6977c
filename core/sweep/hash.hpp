#pragma once
// FNV-1a (64 bit) as hex: the content hash of a sweep file, of a case's resolved scene and of a case's
// parameters (its id). It detects changes; it is not a cryptographic hash and need not be one here.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace sievelab::sweep {

inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

inline std::string hex_hash(std::string_view bytes, int digits = 16) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return std::string(s, static_cast<std::size_t>(digits));
}

}  // namespace sievelab::sweep
