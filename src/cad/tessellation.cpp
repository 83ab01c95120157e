// Tessellation with BRepMesh and the exact normals of the faces' surfaces.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cs/io/io_error.h>

#include "cad_impl.h"
#include "surface_normals.h"

namespace cs::cad {
namespace {

constexpr std::uint32_t kNoFace = std::numeric_limits<std::uint32_t>::max();

// Per mesh: which face each triangle lies on, and each vertex's (u, v) on that face.
struct MeshParameters {
  std::vector<std::uint32_t> indices;      // a copy of the mesh's
  std::vector<std::uint32_t> triangle_face;  // into CadExactNormals::faces_, or kNoFace
  std::vector<glm::dvec2> uv;
};

class CadExactNormals final : public geom::ExactNormals {
 public:
  std::vector<FaceSurface> faces_;
  std::vector<MeshParameters> meshes_;

  std::optional<geom::Vec3> normal(unsigned mesh, unsigned triangle, double u, double v,
                                   const geom::Ray* ray) const override {
    return on_surface(mesh, triangle, u, v, ray,
                      [](const FaceSurface& f, double fu, double fv) { return f.normal(fu, fv); });
  }

  std::optional<core::Curvature> curvature(unsigned mesh, unsigned triangle, double u, double v,
                                           const geom::Ray* ray) const override {
    return on_surface(mesh, triangle, u, v, ray,
                      [](const FaceSurface& f, double fu, double fv) { return f.curvature(fu, fv); });
  }

 private:
  struct SurfacePoint {
    std::uint32_t face;
    double u, v;
  };
  // `evaluate(face, u, v)` where `ray` meets the face (found from the triangle's point), or
  // at the triangle's point itself without a ray or where Newton does not converge.
  template <class Evaluate>
  auto on_surface(unsigned mesh, unsigned triangle, double u, double v, const geom::Ray* ray,
                  const Evaluate& evaluate) const -> decltype(evaluate(faces_[0], 0.0, 0.0)) {
    const auto at = surface_point(mesh, triangle, u, v);
    if (!at) return std::nullopt;
    const FaceSurface& face = faces_[at->face];
    if (ray)
      if (auto hit = face.locate(*ray, at->u, at->v)) return evaluate(face, hit->first, hit->second);
    return evaluate(face, at->u, at->v);
  }

  // The face and its (u, v) at barycentric (1 - u - v, u, v) on the triangle.
  [[nodiscard]] std::optional<SurfacePoint> surface_point(unsigned mesh, unsigned triangle, double u, double v) const {
    if (mesh >= meshes_.size()) return std::nullopt;
    const MeshParameters& m = meshes_[mesh];
    if (triangle >= m.triangle_face.size() || m.triangle_face[triangle] == kNoFace) return std::nullopt;
    const std::uint32_t* t = &m.indices[3 * std::size_t{triangle}];
    const glm::dvec2 p = (1.0 - u - v) * m.uv[t[0]] + u * m.uv[t[1]] + v * m.uv[t[2]];
    return SurfacePoint{m.triangle_face[triangle], p.x, p.y};
  }
};

}  // namespace

MeshedWith CadModel::Impl::mesh_parameters(const TessellationOptions& options) const {
  const double deflection = options.deflection > 0 ? options.deflection : 1e-3 * diagonal();
  if (!(deflection > 0) || !std::isfinite(deflection))
    throw io::IoError(file, "cannot choose a deflection (the part has no size)");
  if (!(options.angular_deflection > 0 && options.angular_deflection < core::kPi))
    throw std::invalid_argument("angular deflection must be between 0 and 180 degrees");
  return {deflection, options.angular_deflection, options.control_surface_deflection};
}

void CadModel::Impl::mesh(const MeshedWith& with, bool in_parallel) {
  if (meshed_with == with) return;
  meshed_with.reset();  // until the mesher has finished
  try {
    BRepTools::Clean(shape);  // a new deflection must not keep an older, finer mesh
    IMeshTools_Parameters p;
    p.Deflection = with.deflection;
    p.Angle = with.angular_deflection;
    p.InParallel = in_parallel;
    // Checking the deflection inside B-spline faces again after meshing costs minutes on
    // large noisy faces (a terrain) and buys little: the exact normals carry the shape.
    p.ControlSurfaceDeflection = with.control_surface_deflection;
    BRepMesh_IncrementalMesh mesher(shape, p);
    (void)mesher;
  } catch (const Standard_Failure& e) {
    throw io::IoError(file, std::string("tessellation failed: ") + e.DynamicType()->Name());
  }
  meshed_with = with;
}

Tessellation CadModel::tessellate(const TessellationOptions& options) const {
  Impl& impl = *impl_;
  Tessellation out;
  const MeshedWith with = impl.mesh_parameters(options);
  out.deflection = with.deflection;
  impl.mesh(with);

  auto normals = std::make_shared<CadExactNormals>();
  std::map<std::pair<int, std::optional<std::array<float, 3>>>, std::size_t> mesh_of;  // (solid, colour)
  int skipped = 0, no_uv = 0;
  for (Standard_Integer f = 1; f <= impl.faces.Extent(); ++f) {
    const TopoDS_Face& face = TopoDS::Face(impl.faces(f));
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) {
      ++skipped;
      continue;
    }
    const auto& colour = impl.face_colour[static_cast<std::size_t>(f - 1)];
    std::optional<std::array<float, 3>> key_colour;
    if (colour) key_colour = std::array<float, 3>{colour->x, colour->y, colour->z};
    const auto key = std::make_pair(impl.face_solid[static_cast<std::size_t>(f - 1)], key_colour);
    auto [it, is_new] = mesh_of.try_emplace(key, out.meshes.size());
    if (is_new) {
      out.meshes.emplace_back().colour = colour;
      normals->meshes_.emplace_back();
    }
    geom::TriangleMesh& mesh = out.meshes[it->second];
    MeshParameters& params = normals->meshes_[it->second];

    const std::optional<FaceSurface> surface = face_surface(face);
    const bool exact = surface && tri->HasUVNodes();
    if (!exact) ++no_uv;
    const std::uint32_t face_slot = exact ? static_cast<std::uint32_t>(normals->faces_.size()) : kNoFace;
    if (exact) normals->faces_.push_back(*surface);

    const std::size_t base = mesh.positions.size();
    const Standard_Integer n_nodes = tri->NbNodes();
    if (base + static_cast<std::size_t>(n_nodes) >= kNoFace)
      throw io::IoError(impl.file, "a solid needs more than 2^32 - 1 vertices; raise --deflection");
    const gp_Trsf& to_world = loc.Transformation();
    std::vector<bool> defined(static_cast<std::size_t>(n_nodes), false);
    for (Standard_Integer i = 1; i <= n_nodes; ++i) {
      const gp_Pnt p = tri->Node(i).Transformed(to_world);
      mesh.positions.emplace_back(p.X(), p.Y(), p.Z());
      glm::dvec2 uv{0, 0};
      std::optional<geom::Vec3> n;
      if (exact) {
        const gp_Pnt2d q = tri->UVNode(i);
        uv = {q.X(), q.Y()};
        n = surface->normal(uv.x, uv.y);
      }
      defined[static_cast<std::size_t>(i - 1)] = n.has_value();
      mesh.normals.push_back(n ? glm::vec3(*n) : glm::vec3(0));
      params.uv.push_back(uv);
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (Standard_Integer t = 1; t <= tri->NbTriangles(); ++t) {
      Standard_Integer a, b, c;
      tri->Triangle(t).Get(a, b, c);
      if (a < 1 || b < 1 || c < 1 || a > n_nodes || b > n_nodes || c > n_nodes) continue;
      if (reversed) std::swap(b, c);
      const std::uint32_t ia = static_cast<std::uint32_t>(base) + static_cast<std::uint32_t>(a - 1);
      const std::uint32_t ib = static_cast<std::uint32_t>(base) + static_cast<std::uint32_t>(b - 1);
      const std::uint32_t ic = static_cast<std::uint32_t>(base) + static_cast<std::uint32_t>(c - 1);
      mesh.indices.insert(mesh.indices.end(), {ia, ib, ic});
      params.indices.insert(params.indices.end(), {ia, ib, ic});
      params.triangle_face.push_back(face_slot);
      // Where the surface has no normal (a pole), the vertex takes its triangles' normals.
      const glm::vec3 facet = glm::cross(mesh.positions[ib] - mesh.positions[ia], mesh.positions[ic] - mesh.positions[ia]);
      for (std::uint32_t v : {ia, ib, ic})
        if (!defined[v - base]) mesh.normals[v] += facet;
    }
    for (std::size_t i = 0; i < defined.size(); ++i)
      if (!defined[i]) {
        glm::vec3& n = mesh.normals[base + i];
        const float len = glm::length(n);
        n = len > 0 ? n / len : glm::vec3(0, 0, 1);
      }
  }
  // Drop groups whose faces all lacked triangles (kept no triangle).
  for (std::size_t m = out.meshes.size(); m-- > 0;)
    if (out.meshes[m].indices.empty()) {
      out.meshes.erase(out.meshes.begin() + static_cast<std::ptrdiff_t>(m));
      normals->meshes_.erase(normals->meshes_.begin() + static_cast<std::ptrdiff_t>(m));
    }
  if (skipped > 0)
    out.warnings.push_back(std::to_string(skipped) + " of " + std::to_string(impl.faces.Extent()) +
                           " faces could not be tessellated and are left out");
  if (no_uv > 0)
    out.warnings.push_back(std::to_string(no_uv) + " faces have no surface parameters: their normals are interpolated");
  if (out.meshes.empty()) throw io::IoError(impl.file, "no face could be tessellated");
  out.exact_normals = std::move(normals);
  return out;
}

}  // namespace cs::cad
