#pragma once
// Welding vertices by their exact bits: one vertex per distinct position (and normal), the
// first one kept. Used to weld whole meshes (weld_vertices) and while a file streams in
// (the binary STL reader), so that a triangle soup never has to be held unwelded.
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include <glm/vec3.hpp>

namespace cs::geom {

[[nodiscard]] inline std::array<std::uint32_t, 3> vertex_bits(const glm::vec3& v) {
  std::array<std::uint32_t, 3> b;
  std::memcpy(b.data(), &v, sizeof b);
  return b;
}

// A 64-bit mix of the vector's bits into `h` (a multiply-xor hash: fast, good enough for
// open addressing over float coordinates).
[[nodiscard]] inline std::uint64_t mix_vertex_bits(std::uint64_t h, const glm::vec3& v, std::uint64_t multiplier) {
  for (std::uint32_t b : vertex_bits(v)) h = (h ^ b) * multiplier;
  return h;
}

inline constexpr std::uint64_t kVertexHashSeed = 0x9E3779B97F4A7C15ull;
inline constexpr std::uint64_t kPositionHashMultiplier = 0xFF51AFD7ED558CCDull;
inline constexpr std::uint64_t kNormalHashMultiplier = 0xC4CEB9FE1A85EC53ull;

// Appends positions to `positions` as they come, returning each one's index: an existing
// index for a position seen before (bit for bit), a new one otherwise. The table holds 4
// bytes a slot and is kept at most half full, growing by doubling.
class PositionWelder {
 public:
  // `expected_vertices`: a guess of the distinct positions to come (sizes the first table).
  PositionWelder(std::vector<glm::vec3>& positions, std::size_t expected_vertices);
  [[nodiscard]] std::uint32_t index_of(const glm::vec3& p);

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  [[nodiscard]] std::size_t slot_of(const glm::vec3& p) const;
  void grow();
  std::vector<glm::vec3>& positions_;
  std::vector<std::uint32_t> table_;
};

}  // namespace cs::geom
