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

// One colour: its shape's kind (TopAbs_ShapeEnum), its 1-based index among the shapes of
// that kind (TopExp::MapShapes' order), and the linear RGB.
struct PackedColour {
  std::int32_t kind;
  std::int32_t index;
  float rgb[3];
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

std::string pack_shapes(const TopoDS_Shape& shape, const ShapeColours& colours) {
  std::ostringstream brep(std::ios::binary);
  BinTools::Write(shape, brep, Standard_True, Standard_False, BinTools_FormatVersion_CURRENT);  // with triangles
  const std::string shapes = brep.str();
  std::vector<PackedColour> packed;
  TopTools_IndexedMapOfShape of_kind[TopAbs_SHAPE + 1];
  for (const auto& [s, c] : colours) {
    const int kind = s.ShapeType();
    if (of_kind[kind].IsEmpty()) TopExp::MapShapes(shape, s.ShapeType(), of_kind[kind]);
    if (const Standard_Integer i = of_kind[kind].FindIndex(s); i > 0) packed.push_back({kind, i, {c.r, c.g, c.b}});
  }
  std::string out;
  put(out, static_cast<std::uint64_t>(shapes.size()));
  out += shapes;
  put(out, static_cast<std::uint64_t>(packed.size()));
  for (const PackedColour& p : packed) put(out, p);
  return out;
}

void unpack_shapes(const std::string& bytes, TopoDS_Shape& shape, ShapeColours& colours) {
  std::size_t at = 0;
  const auto size = take<std::uint64_t>(bytes, at);
  if (size > bytes.size() - at) throw std::runtime_error("the reader's shapes end early");
  std::istringstream brep(bytes.substr(at, size), std::ios::binary);
  at += size;
  BinTools::Read(shape, brep);
  const auto count = take<std::uint64_t>(bytes, at);
  if (count > (bytes.size() - at) / sizeof(PackedColour)) throw std::runtime_error("the reader's colours end early");
  TopTools_IndexedMapOfShape of_kind[TopAbs_SHAPE + 1];
  colours.clear();
  for (std::uint64_t k = 0; k < count; ++k) {
    const auto p = take<PackedColour>(bytes, at);
    if (p.kind < 0 || p.kind > TopAbs_SHAPE) throw std::runtime_error("the reader's colours are not ours");
    auto& map = of_kind[p.kind];
    if (map.IsEmpty()) TopExp::MapShapes(shape, static_cast<TopAbs_ShapeEnum>(p.kind), map);
    if (p.index < 1 || p.index > map.Extent()) throw std::runtime_error("the reader's colours are not ours");
    colours.emplace_back(map(p.index), glm::vec3(p.rgb[0], p.rgb[1], p.rgb[2]));
  }
}

}  // namespace cs::cad
