#include "cs/geom/vertex_welder.h"

#include <limits>
#include <stdexcept>

namespace cs::geom {

PositionWelder::PositionWelder(std::vector<glm::vec3>& positions, std::size_t expected_vertices)
    : positions_(positions) {
  std::size_t capacity = 16;
  while (capacity < 2 * expected_vertices) capacity *= 2;
  table_.assign(capacity, kEmpty);
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const std::size_t slot = slot_of(positions_[i]);
    if (table_[slot] == kEmpty) table_[slot] = static_cast<std::uint32_t>(i);
  }
}

std::size_t PositionWelder::slot_of(const glm::vec3& p) const {
  const std::uint64_t h = mix_vertex_bits(kVertexHashSeed, p, kPositionHashMultiplier);
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = static_cast<std::size_t>(h ^ (h >> 29)) & mask;
  while (table_[slot] != kEmpty && vertex_bits(positions_[table_[slot]]) != vertex_bits(p)) slot = (slot + 1) & mask;
  return slot;
}

void PositionWelder::grow() {
  table_.assign(2 * table_.size(), kEmpty);
  for (std::size_t i = 0; i < positions_.size(); ++i) table_[slot_of(positions_[i])] = static_cast<std::uint32_t>(i);
}

std::uint32_t PositionWelder::index_of(const glm::vec3& p) {
  std::size_t slot = slot_of(p);
  if (table_[slot] != kEmpty) return table_[slot];
  if (positions_.size() >= std::numeric_limits<std::uint32_t>::max() - 1)
    throw std::length_error("more than 2^32 - 2 distinct vertices");
  if (2 * (positions_.size() + 1) > table_.size()) {
    grow();
    slot = slot_of(p);
  }
  table_[slot] = static_cast<std::uint32_t>(positions_.size());
  positions_.push_back(p);
  return table_[slot];
}

}  // namespace cs::geom
