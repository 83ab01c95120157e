#pragma once
// CAD parts (STEP, IGES, BREP through cs::cad): how they are tessellated and how their edges
// are classified, a part as a scene, and the table of its edges by continuity.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <cs/geom/scene.h>
#include <cs/io/read_policy.h>

#include "cs/scene/analysis_request.h"
#include "cs/scene/reporter.h"

namespace cs::scene {

struct CadRequest {
  std::optional<double> deflection;  // model units; default: 0.1% of the part's diagonal
  double angular_deflection = 12;    // degrees
  double g1_angle = 1;               // degrees
  double g2_curvature = 5;           // percent
  int samples = 16;
  bool faces = false;  // continuity: also each face's shape (FaceRow)
};

// The part's faces as meshes with exact normals; with `edges`, its edges as lines
// coloured by continuity, and with `labels` also each edge's number at its midpoint in the
// same colour (geom::Scene::labels, for render --edge-labels). Warnings and the
// tessellation's status go to `reporter`. Throws io::IoError (the file) or
// std::invalid_argument (an option, named).
[[nodiscard]] geom::Scene load_cad_scene(const std::string& file, const CadRequest& request, bool edges,
                                         Reporter& reporter, bool labels = false,
                                         const io::ReadPolicy& policy = {});

// One edge of a part, as `cycleshade continuity` lists it.
struct EdgeRow {
  int edge = 0;  // 1-based, in Open CASCADE's order
  // 1-based, as the edge's sides meet (cad::EdgeReport::faces): [a, b] between two faces,
  // [a, a] for a seam (a face meeting itself), [a] for a boundary, [] for a free edge, three
  // or more for a non-manifold edge. The table writes them joined by '/', JSON as a list.
  std::vector<int> faces;
  std::string continuity;    // G0, G1, G2, boundary, seam, non-manifold
  double length = 0;         // model units
  // Model units; NaN where the edge's curve cannot be evaluated: the point halfway along its
  // length, and the start and end of its curve's parameter range.
  core::Vec3 midpoint{NAN}, start{NAN}, end{NAN};
  std::string curve;                  // line, circle, ellipse, ..., bspline, other
  std::vector<std::string> surfaces;  // each face's surface type (plane, cylinder, ...), as `faces`
  double max_angle_deg = 0;  // the largest normal jump along the edge
  double max_curvature_jump_percent = 0;
  double max_gap = 0;  // model units
};

// One face of a part, as `cycleshade continuity --faces` lists it: its surface type, and
// from its B-rep over its triangles the extreme curvatures and the draft classes' shares
// of its area against the pull.
struct FaceRow {
  int face = 0;  // 1-based, as EdgeRow's
  std::string surface;
  double area = 0;
  double k1_max = 0, k2_min = 0, min_radius = 0;  // NaN / inf where the face has no curvature
  double draft_min_deg = 0, draft_max_deg = 0;
  double positive = 0, negative = 0, in_between = 0, vertical = 0;  // shares of the area
};

struct ContinuityReport {
  std::string file;
  int faces = 0, solids = 0;
  double g1_angle_deg = 0, g2_curvature_percent = 0;
  int samples = 0;
  std::vector<EdgeRow> edges;
  std::vector<FaceRow> faces_shape;  // with CadRequest::faces
  core::Vec3 pull{0, 0, 1};  // the faces' draft against it
  double draft_angle_deg = 3;
};

// The classes in the order reports list them.
[[nodiscard]] const std::vector<std::string>& continuity_classes();
// The class of that name, spelled as continuity_classes() spells it ("g1" is G1, "Seam" is
// seam); nullopt if there is none.
[[nodiscard]] std::optional<std::string> continuity_class(const std::string& name);

// Every edge of the part classified by `request`'s tolerances, and with request.faces each
// face's shape, its draft against analysis.pull (default z) and analysis.draft_angle.
// Throws as load_cad_scene.
[[nodiscard]] ContinuityReport continuity_report(const std::string& file, const CadRequest& request,
                                                 Reporter& reporter, const AnalysisRequest& analysis = {},
                                                 const io::ReadPolicy& policy = {});

}  // namespace cs::scene
