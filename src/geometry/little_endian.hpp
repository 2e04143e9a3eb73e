// Reading little-endian words from bytes, whatever the host's byte order (the
// binary STL reader).
#pragma once
#include <cstdint>

namespace pv {

inline std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}
inline std::uint32_t le32(const char* p) { return le32(reinterpret_cast<const unsigned char*>(p)); }

}  // namespace pv
