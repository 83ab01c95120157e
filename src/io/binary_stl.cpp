#include "cs/io/binary_stl.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <cs/geom/vertex_welder.h>

#include "cs/io/io_error.h"

namespace cs::io {

namespace {

constexpr std::uintmax_t kHeaderBytes = 84;  // 80 bytes of text, a 32-bit facet count
constexpr std::uintmax_t kFacetBytes = 50;   // normal, three corners (12 floats), 2 attribute bytes

std::uint32_t little_endian_u32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

float little_endian_float(const unsigned char* b) { return std::bit_cast<float>(little_endian_u32(b)); }

bool starts_as_ascii(const char* head, std::size_t size) {
  std::size_t i = 0;
  while (i < size && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  return size - i >= 5 && std::memcmp(head + i, "solid", 5) == 0;
}

}  // namespace

std::optional<std::uint32_t> binary_stl_triangles(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw IoError(file, "cannot read its size (" + ec.message() + ")");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file, "cannot open it");
  std::array<char, kHeaderBytes> head{};
  in.read(head.data(), head.size());
  const auto got = static_cast<std::size_t>(in.gcount());
  // ASCII STL holds no zero byte; a binary header that starts with "solid" usually does
  // (its count, or padding), and then a size that disagrees gets the binary message.
  const bool has_zero = std::find(head.begin(), head.begin() + static_cast<std::ptrdiff_t>(got), '\0') !=
                        head.begin() + static_cast<std::ptrdiff_t>(got);
  if (starts_as_ascii(head.data(), got) && !(has_zero && got == kHeaderBytes)) {
    // Some binary writers start the header with "solid" too: the size decides.
    if (got == kHeaderBytes &&
        size == kHeaderBytes + kFacetBytes * little_endian_u32(reinterpret_cast<unsigned char*>(head.data()) + 80))
      return little_endian_u32(reinterpret_cast<unsigned char*>(head.data()) + 80);
    return std::nullopt;
  }
  if (got < kHeaderBytes)
    throw IoError(file, "is not an STL: " + std::to_string(size) + " bytes, shorter than a binary STL's 84-byte header"
                        " and not ASCII STL (which starts with \"solid\")");
  const std::uint32_t count = little_endian_u32(reinterpret_cast<unsigned char*>(head.data()) + 80);
  const std::uintmax_t facets_held = (size - kHeaderBytes) / kFacetBytes;
  if (size != kHeaderBytes + kFacetBytes * count)
    throw IoError(file, "binary STL header claims " + std::to_string(count) + " triangles; the file has room for " +
                        std::to_string(facets_held) +
                        (facets_held < count ? " (it ends early)" : " (it has bytes after them)"));
  return count;
}

BinaryStl read_binary_stl(const std::filesystem::path& file, std::uint32_t triangles,
                          const std::function<void(double)>& progress) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file, "cannot open it");
  in.seekg(static_cast<std::streamoff>(kHeaderBytes));
  BinaryStl out;
  geom::TriangleMesh& mesh = out.mesh;
  // A closed mesh has about half as many vertices as triangles (Euler); more just grow.
  mesh.positions.reserve(triangles / 2 + 16);
  mesh.indices.reserve(3 * static_cast<std::size_t>(triangles));
  geom::PositionWelder welder(mesh.positions, triangles / 2 + 16);
  constexpr std::uint32_t kChunk = 1 << 16;  // facets a read: 3.2 MB
  std::vector<unsigned char> buffer(kChunk * kFacetBytes);
  for (std::uint64_t first = 0; first < triangles; first += kChunk) {  // 64 bits: no wrap near 2^32
    const auto n = static_cast<std::uint32_t>(std::min<std::uint64_t>(kChunk, triangles - first));
    in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(n * kFacetBytes));
    if (static_cast<std::uintmax_t>(in.gcount()) != n * kFacetBytes)
      throw IoError(file, "binary STL ends in facet " +
                              std::to_string(first + static_cast<std::uintmax_t>(in.gcount()) / kFacetBytes + 1) +
                              " of " + std::to_string(triangles) + " (was it changed while being read?)");
    for (std::uint32_t f = 0; f < n; ++f) {
      const unsigned char* facet = buffer.data() + f * kFacetBytes + 12;  // the facet normal is not used
      glm::vec3 corner[3];
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) {
          corner[k][c] = little_endian_float(facet + 12 * k + 4 * c);
          if (!std::isfinite(corner[k][c]))
            throw IoError(file, "non-finite coordinates (NaN or infinity) in facet " + std::to_string(first + f + 1));
        }
      const glm::dvec3 a(corner[0]), b(corner[1]), c(corner[2]);
      if (glm::length(glm::cross(b - a, c - a)) == 0.0) {  // repeated or collinear corners
        ++out.degenerate;
        continue;
      }
      for (const glm::vec3& p : corner) mesh.indices.push_back(welder.index_of(p));
    }
    if (progress) progress(static_cast<double>(first + n) / triangles);
  }
  return out;
}

}  // namespace cs::io
