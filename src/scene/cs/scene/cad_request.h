#pragma once
// CAD parts (STEP, IGES, BREP through cs::cad): how they are tessellated and how their edges
// are classified, a part as a scene, and the table of its edges by continuity.
#include <optional>
#include <string>
#include <vector>

#include <cs/geom/scene.h>

#include "cs/scene/reporter.h"

namespace cs::scene {

struct CadRequest {
  std::optional<double> deflection;  // model units; default: 0.1% of the part's diagonal
  double angular_deflection = 12;    // degrees
  double g1_angle = 1;               // degrees
  double g2_curvature = 5;           // percent
  int samples = 16;
};

// The part's faces as meshes with exact normals; with `edges`, its edges as lines
// coloured by continuity. Warnings and the tessellation's status go to `reporter`.
// Throws io::IoError (the file) or std::invalid_argument (an option, named).
[[nodiscard]] geom::Scene load_cad_scene(const std::string& file, const CadRequest& request, bool edges,
                                         Reporter& reporter);

// One edge of a part, as `cycleshade continuity` lists it.
struct EdgeRow {
  int edge = 0;              // 1-based, in Open CASCADE's order
  int face_a = 0, face_b = 0;  // 1-based; face_b 0 where the edge bounds one face
  std::string continuity;    // G0, G1, G2, boundary, seam, non-manifold
  double length = 0;         // model units
  double max_angle_deg = 0;  // the largest normal jump along the edge
  double max_curvature_jump_percent = 0;
  double max_gap = 0;  // model units
};

struct ContinuityReport {
  std::string file;
  int faces = 0, solids = 0;
  double g1_angle_deg = 0, g2_curvature_percent = 0;
  int samples = 0;
  std::vector<EdgeRow> edges;
};

// The classes in the order reports list them.
[[nodiscard]] const std::vector<std::string>& continuity_classes();

// Every edge of the part classified by `request`'s tolerances. Throws as load_cad_scene.
[[nodiscard]] ContinuityReport continuity_report(const std::string& file, const CadRequest& request,
                                                 Reporter& reporter);

}  // namespace cs::scene
