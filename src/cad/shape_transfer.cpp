#include "shape_transfer.h"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <BinTools.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

namespace cs::cad {
namespace {

// One colour: its shape's 1-based index among all the sub-shapes (TopExp::MapShapes' order),
// its kind (TopAbs_ShapeEnum, checked on the way back) and the linear RGB.
struct PackedColour {
  std::int32_t index;
  std::int32_t kind;
  float rgb[3];
};

struct PackedMeshing {
  std::uint8_t meshed;  // 0: no triangulations
  std::uint8_t control_surface_deflection;
  double deflection, angle;
};

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
T take(const std::string& in, std::size_t& at) {
  if (in.size() - at < sizeof(T)) throw std::runtime_error("the reader's shapes end early");
  T value;
  std::memcpy(&value, in.data() + at, sizeof value);
  at += sizeof value;
  return value;
}

}  // namespace

std::string pack_shapes(const PackedShapes& shapes) {
  std::ostringstream brep(std::ios::binary);
  BinTools::Write(shapes.shape, brep, Standard_True, Standard_False, BinTools_FormatVersion_CURRENT);  // with triangles
  const std::string bytes = brep.str();
  TopTools_IndexedMapOfShape all;
  TopExp::MapShapes(shapes.shape, all);
  std::vector<PackedColour> packed;
  for (const auto& [s, c] : shapes.colours)
    if (const Standard_Integer i = all.FindIndex(s); i > 0) packed.push_back({i, s.ShapeType(), {c.r, c.g, c.b}});
  PackedMeshing meshing{};
  if (shapes.meshed_with) {
    meshing.meshed = 1;
    meshing.deflection = shapes.meshed_with->deflection;
    meshing.angle = shapes.meshed_with->angular_deflection;
    meshing.control_surface_deflection = shapes.meshed_with->control_surface_deflection ? 1 : 0;
  }
  std::string out;
  put(out, meshing);
  put(out, static_cast<std::uint64_t>(bytes.size()));
  out += bytes;
  put(out, static_cast<std::uint64_t>(packed.size()));
  for (const PackedColour& p : packed) put(out, p);
  return out;
}

PackedShapes unpack_shapes(const std::string& bytes) {
  PackedShapes shapes;
  std::size_t at = 0;
  const auto meshing = take<PackedMeshing>(bytes, at);
  if (meshing.meshed) shapes.meshed_with = MeshedWith{meshing.deflection, meshing.angle, meshing.control_surface_deflection != 0};
  const auto size = take<std::uint64_t>(bytes, at);
  if (size > bytes.size() - at) throw std::runtime_error("the reader's shapes end early");
  std::istringstream brep(bytes.substr(at, size), std::ios::binary);
  at += size;
  BinTools::Read(shapes.shape, brep);
  if (!brep || shapes.shape.IsNull()) throw std::runtime_error("the reader's shapes could not be read back");
  const auto count = take<std::uint64_t>(bytes, at);
  if (count != (bytes.size() - at) / sizeof(PackedColour) || (bytes.size() - at) % sizeof(PackedColour) != 0)
    throw std::runtime_error("the reader's colours are not ours");
  TopTools_IndexedMapOfShape all;
  TopExp::MapShapes(shapes.shape, all);
  for (std::uint64_t k = 0; k < count; ++k) {
    const auto p = take<PackedColour>(bytes, at);
    if (p.index < 1 || p.index > all.Extent() || all(p.index).ShapeType() != p.kind)
      throw std::runtime_error("the reader's colours are not ours");
    shapes.colours.emplace_back(all(p.index), glm::vec3(p.rgb[0], p.rgb[1], p.rgb[2]));
  }
  return shapes;
}

}  // namespace cs::cad
