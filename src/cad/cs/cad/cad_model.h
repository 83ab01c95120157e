#pragma once
// CAD parts (STEP, IGES, BREP) through Open CASCADE: reading, tessellation with exact
// normals, and the continuity of the edges between faces. Open CASCADE stays inside
// src/cad; this header shows none of it.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <cs/core/math.h>
#include <cs/geom/exact_normals.h>
#include <cs/geom/scene.h>
#include <cs/geom/triangle_mesh.h>
#include <cs/io/read_policy.h>

namespace cs::cad {

struct TessellationOptions {
  // Largest distance between a triangle and its surface, model units; 0: 0.1% of the
  // part's bounding-box diagonal.
  double deflection = 0;
  // Largest angle between the normals of neighbouring triangle vertices on a face.
  double angular_deflection = core::radians(12);
  // Refine faces until the deflection also holds inside them, not only along their edges
  // (slow on large B-spline faces).
  bool control_surface_deflection = false;
};

struct Tessellation {
  std::vector<geom::TriangleMesh> meshes;  // one per solid and colour; free faces together
  std::shared_ptr<const geom::ExactNormals> exact_normals;  // the faces' surfaces, for the meshes
  double deflection = 0;  // the linear deflection used
  std::vector<std::string> warnings;  // faces skipped (no triangulation, failed evaluation)
};

// How two faces meet along an edge (from the largest jumps found along it).
enum class EdgeClass {
  G0,           // position only: a crease (the normals jump by more than the angle tolerance)
  G1,           // tangent: normals agree, the normal curvature across the edge jumps
  G2,           // curvature continuous
  Boundary,     // only one face: an open edge of a shell
  Seam,         // a face meets itself (the seam of a closed surface)
  NonManifold,  // more than two faces
};
[[nodiscard]] std::string to_string(EdgeClass c);
// The colour an edge of this class is drawn with (docs/cli.md: red, yellow, green, ...).
[[nodiscard]] core::Rgb continuity_colour(EdgeClass c);

struct ContinuityOptions {
  double g1_angle = core::radians(1.0);  // normals closer than this are tangent
  // Curvatures whose jump is below this fraction are continuous: |k1 - k2| / max(|k1|, |k2|, 1/L)
  // with L the part's bounding-box diagonal (so nearly flat curvatures count as equal).
  double g2_curvature = 0.05;
  int samples = 16;  // points along each edge
};

struct EdgeReport {
  int edge = 0;  // 1-based, in the order Open CASCADE explores the shape
  // The faces along the edge (1-based, in Open CASCADE's order), as they meet
  // there: two for an edge between faces, the same face twice for a seam (the face meets
  // itself), one for a boundary, none for a free edge, three or more for a non-manifold one.
  std::vector<int> faces;
  EdgeClass continuity = EdgeClass::G2;
  double length = 0;
  // Where it is (model units; NaN where the edge's curve cannot be evaluated): the point
  // halfway along its length, and the points at the start and end of its curve's parameter
  // range (the same point for a closed curve).
  core::Vec3 midpoint{NAN}, start{NAN}, end{NAN};
  // Its curve's type: line, circle, ellipse, hyperbola, parabola, bezier, bspline, offset,
  // other ("none" where the edge has no curve to evaluate); and the surface type of each of
  // `faces` (as FaceShape::surface).
  std::string curve = "none";
  std::vector<std::string> surfaces;
  double max_angle = 0;            // radians, largest normal jump along the edge
  double max_curvature_jump = 0;   // relative (see ContinuityOptions::g2_curvature)
  double max_gap = 0;              // model units, largest distance between the two faces' points
};

// A face's shape from its B-rep, over its triangles (centres and corners): what a CAD user
// checks beside the stripes. Curvatures signed as core/curvature.h's (positive where the
// face bends away from its outside).
struct FaceShape {
  int face = 0;          // 1-based, as EdgeReport's
  std::string surface;   // plane, cylinder, cone, sphere, torus, bezier, bspline, revolution, extrusion, offset, other, none
  double area = 0;       // of its triangles, model units^2
  double k1_max = NAN, k2_min = NAN;  // the largest k1 and the smallest k2 found (NaN: none defined)
  double min_radius = INFINITY;       // 1 / the largest |k| found
  double draft_min = NAN, draft_max = NAN;  // radians, against the pull
  // Shares of its area (by triangle centres) per core::DraftClass: positive, negative, in between, vertical.
  double draft_share[4] = {0, 0, 0, 0};
};

struct FaceShapeOptions {
  core::Vec3 pull{0, 0, 1};             // unit
  double draft_angle = core::radians(3);
};

class CadModel {
 public:
  // Reads a STEP, IGES or BREP file (by extension). Throws io::IoError naming the file and
  // the problem (missing, unreadable, not the format its extension claims, no faces; the
  // reader crashing, hanging or running past the policy's memory budget in its child).
  [[nodiscard]] static CadModel read(const std::filesystem::path& file, const io::ReadPolicy& policy = {});
  ~CadModel();
  CadModel(CadModel&&) noexcept;
  CadModel& operator=(CadModel&&) noexcept;

  [[nodiscard]] int solid_count() const;
  [[nodiscard]] int face_count() const;
  [[nodiscard]] int edge_count() const;  // distinct edges, degenerate ones left out
  [[nodiscard]] geom::Bounds bounds() const;
  [[nodiscard]] const std::vector<std::string>& warnings() const;  // from reading

  // Triangulates every face (in parallel) with the exact surface normal at every vertex.
  [[nodiscard]] Tessellation tessellate(const TessellationOptions& options = {}) const;
  // Every face's shape (tessellating the part at the default deflection first if it has
  // no triangulation yet).
  [[nodiscard]] std::vector<FaceShape> face_shapes(const FaceShapeOptions& options) const;
  // Every non-degenerate edge, classified.
  [[nodiscard]] std::vector<EdgeReport> continuity(const ContinuityOptions& options = {}) const;
  // The edges as polylines within `deflection`, coloured by continuity_colour.
  [[nodiscard]] std::vector<geom::Polyline> edge_lines(const std::vector<EdgeReport>& edges,
                                                       double deflection) const;

  struct Impl;

 private:
  explicit CadModel(std::shared_ptr<Impl> impl);
  std::shared_ptr<Impl> impl_;  // shared with the exact normals, which keep the faces alive
};

}  // namespace cs::cad
