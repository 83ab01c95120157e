#pragma once
// The CAD options shared by `render` and `continuity`, and loading a CAD part as a scene.
#include <optional>
#include <string>

#include <CLI/App.hpp>

#include <cs/geom/scene.h>

namespace cs::app {

struct CadOptions {
  std::optional<double> deflection;  // model units; default: 0.1% of the part's diagonal
  double angular_deflection = 12;    // degrees
  double g1_angle = 1;               // degrees
  double g2_curvature = 5;           // percent
  int samples = 16;
  bool report = false;  // say on stderr what is being tessellated, and how long it took

  void add_tessellation_to(CLI::App& app);
  void add_continuity_to(CLI::App& app);
};

// True if `file` is read by Open CASCADE (STEP, IGES, BREP), whether or not this build has it.
[[nodiscard]] bool is_cad_file(const std::string& file);

// The part's faces as meshes with exact normals; with `edges`, its edges as lines
// coloured by continuity. Warnings go to stderr. Throws IoError / invalid_argument.
[[nodiscard]] geom::Scene load_cad_scene(const std::string& file, const CadOptions& options, bool edges);

// `cycleshade continuity PART`: the table of edges by continuity class.
void add_continuity_command(CLI::App& parent);

}  // namespace cs::app
