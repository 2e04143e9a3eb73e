// Exact-position welding with a flat hash table (linear probing).
#include "geometry/position_weld.hpp"

#include <cstring>
#include <stdexcept>

namespace pv {
namespace {

std::uint64_t position_hash(const glm::dvec3& p) {
  std::uint64_t b[3];
  std::memcpy(b, &p, sizeof b);
  std::uint64_t h = b[0] * 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 29) ^ b[1]) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 31) ^ b[2]) * 0x94d049bb133111ebull;
  // A final avalanche: a double read from a float has 29 zero low bits, and
  // without it such positions crowd into a few slots (long probe runs).
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  return h ^ (h >> 33);
}

bool same_bits(const glm::dvec3& a, const glm::dvec3& b) {
  std::uint64_t x[3], y[3];
  std::memcpy(x, &a, sizeof x);
  std::memcpy(y, &b, sizeof y);
  return ((x[0] ^ y[0]) | (x[1] ^ y[1]) | (x[2] ^ y[2])) == 0;
}

std::size_t table_size(std::size_t expected) {
  std::size_t size = 64;
  while (size < 2 * expected) size *= 2;
  return size;
}

}  // namespace

PositionWelder::PositionWelder(std::vector<glm::dvec3>& positions, std::size_t expected)
    : positions_(positions), slots_(table_size(expected), kEmpty), recent_(kRecent) {}

namespace {
std::uint32_t slot_tag(std::uint64_t hash) { return std::uint32_t(hash >> 57) << 25; }  // the top 7 bits
}  // namespace

void PositionWelder::grow() {
  const std::size_t size = 2 * slots_.size();
  std::vector<std::uint32_t>().swap(slots_);
  slots_.assign(size, kEmpty);
  const std::size_t mask = size - 1;
  for (std::uint32_t i = 0; i < positions_.size(); ++i) {
    const std::uint64_t h = position_hash(positions_[i]);
    std::size_t s = h & mask;
    while (slots_[s] != kEmpty) s = (s + 1) & mask;
    slots_[s] = slot_tag(h) | i;
  }
}

std::uint32_t PositionWelder::add(glm::dvec3 p) {
  p += glm::dvec3(0.0);  // -0 + 0 = +0
  const std::uint64_t h = position_hash(p);
  Recent& r = recent_[recent_slot(h)];
  if (r.index != kEmpty && same_bits(r.p, p)) return r.index;
  r.index = add_to_table(p, h);
  r.p = p;
  return r.index;
}

std::uint32_t PositionWelder::add_to_table(const glm::dvec3& p, std::uint64_t hash) {
  const std::size_t mask = slots_.size() - 1;
  const std::uint32_t tag = slot_tag(hash);
  std::size_t s = hash & mask;
  for (; slots_[s] != kEmpty; s = (s + 1) & mask) {
    const std::uint32_t i = slots_[s] & kIndexMask;
    if ((slots_[s] & ~kIndexMask) == tag && same_bits(positions_[i], p)) return i;
  }
  const auto i = static_cast<std::uint32_t>(positions_.size());
  if (i > kIndexMask - 1) throw std::length_error("PositionWelder: more than 2^25 - 1 positions");
  positions_.push_back(p);
  slots_[s] = tag | i;
  if (2 * positions_.size() > slots_.size()) grow();
  return i;
}

}  // namespace pv
