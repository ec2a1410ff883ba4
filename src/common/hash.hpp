// Stable 64-bit hash of a text (FNV-1a): a pure function of the bytes, for keys that files record
// (trajectory geometry ids, the study's resume key).
#pragma once

#include <cstdint>
#include <string_view>

namespace pedroute {

inline std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64-bit offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  return h;
}

}  // namespace pedroute
