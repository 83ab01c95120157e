#include "cad_options.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include <cs/io/file_extension.h>
#include <cs/io/io_error.h>
#if CS_HAVE_CAD
#include <cs/cad/cad_model.h>
#endif

namespace cs::app {
namespace fs = std::filesystem;

void CadOptions::add_tessellation_to(CLI::App& app) {
  app.add_option("--deflection", deflection,
                 "CAD: largest distance of a triangle from its face, model units (default 0.1% of the "
                 "part's bounding-box diagonal)");
  app.add_option("--angular-deflection", angular_deflection,
                 "CAD: largest angle between neighbouring vertex normals on a face, degrees")
      ->capture_default_str();
}

void CadOptions::add_continuity_to(CLI::App& app) {
  app.add_option("--g1-angle", g1_angle, "Continuity: normals closer than this are tangent (G1), degrees")
      ->capture_default_str();
  app.add_option("--g2-curvature", g2_curvature,
                 "Continuity: a normal-curvature jump below this is continuous (G2), percent")
      ->capture_default_str();
  app.add_option("--samples", samples, "Continuity: points measured along each edge")->capture_default_str();
}

bool is_cad_file(const std::string& file) {
  const std::string e = io::lower_extension(file);
  return e == ".step" || e == ".stp" || e == ".iges" || e == ".igs" || e == ".brep" || e == ".brp";
}

#if CS_HAVE_CAD
namespace {

cad::TessellationOptions tessellation_options(const CadOptions& o) {
  cad::TessellationOptions t;
  if (o.deflection) {
    if (!(*o.deflection > 0 && *o.deflection < 1e12)) throw std::invalid_argument("--deflection: must be positive");
    t.deflection = *o.deflection;
  }
  if (!(o.angular_deflection >= 0.1 && o.angular_deflection <= 90))
    throw std::invalid_argument("--angular-deflection: must be between 0.1 and 90 degrees");
  t.angular_deflection = core::radians(o.angular_deflection);
  return t;
}

cad::ContinuityOptions continuity_options(const CadOptions& o) {
  if (!(o.g1_angle > 0 && o.g1_angle < 90)) throw std::invalid_argument("--g1-angle: must be between 0 and 90 degrees");
  if (!(o.g2_curvature > 0 && o.g2_curvature <= 1000)) throw std::invalid_argument("--g2-curvature: must be between 0 and 1000 percent");
  if (o.samples < 1 || o.samples > 10000) throw std::invalid_argument("--samples: must be between 1 and 10000");
  return {core::radians(o.g1_angle), o.g2_curvature / 100, o.samples};
}

void warn(const std::string& file, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "cycleshade: warning: %s: %s\n", file.c_str(), w.c_str());
}

}  // namespace

geom::Scene load_cad_scene(const std::string& file, const CadOptions& o, bool edges) {
  const cad::TessellationOptions t = tessellation_options(o);
  const cad::ContinuityOptions c = continuity_options(o);
  const cad::CadModel model = cad::CadModel::read(file);
  warn(file, model.warnings());
  if (o.report)
    std::fprintf(stderr, "tessellating %d faces of %s ...\n", model.face_count(), file.c_str());
  const auto start = std::chrono::steady_clock::now();
  cad::Tessellation tess = model.tessellate(t);
  warn(file, tess.warnings);
  if (o.report) {
    std::size_t triangles = 0;
    for (const auto& m : tess.meshes) triangles += m.triangle_count();
    std::fprintf(stderr, "%zu triangles in %zu objects (deflection %g, %g deg) in %.2f s\n", triangles,
                 tess.meshes.size(), tess.deflection, o.angular_deflection,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  geom::Scene scene;
  scene.name = fs::path(file).stem().string();
  scene.meshes = std::move(tess.meshes);
  scene.exact_normals = std::move(tess.exact_normals);
  if (edges) scene.lines = model.edge_lines(model.continuity(c), tess.deflection);
  return scene;
}

namespace {

struct ContinuityCommand {
  std::string file;
  bool json = false;
  CadOptions cad;
};

void run_continuity(const ContinuityCommand& o) {
  const cad::ContinuityOptions options = continuity_options(o.cad);
  const cad::CadModel model = cad::CadModel::read(o.file);
  warn(o.file, model.warnings());
  const std::vector<cad::EdgeReport> edges = model.continuity(options);
  std::map<cad::EdgeClass, int> counts;
  for (const auto& e : edges) ++counts[e.continuity];
  const cad::EdgeClass classes[] = {cad::EdgeClass::G0, cad::EdgeClass::G1, cad::EdgeClass::G2,
                                    cad::EdgeClass::Boundary, cad::EdgeClass::Seam, cad::EdgeClass::NonManifold};
  if (o.json) {
    nlohmann::json j;
    j["file"] = o.file;
    j["faces"] = model.face_count();
    j["solids"] = model.solid_count();
    j["tolerances"] = {{"g1_angle_deg", o.cad.g1_angle}, {"g2_curvature_percent", o.cad.g2_curvature},
                       {"samples", options.samples}};
    for (cad::EdgeClass c : classes) j["counts"][cad::to_string(c)] = counts[c];
    j["edges"] = nlohmann::json::array();
    for (const auto& e : edges)
      j["edges"].push_back({{"edge", e.edge}, {"faces", {e.face_a, e.face_b}}, {"class", cad::to_string(e.continuity)},
                            {"length", e.length}, {"max_angle_deg", core::degrees(e.max_angle)},
                            {"max_curvature_jump_percent", 100 * e.max_curvature_jump}, {"max_gap", e.max_gap}});
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << o.file << ": " << model.solid_count() << " solids, " << model.face_count() << " faces, "
            << edges.size() << " edges (G1 within " << o.cad.g1_angle << " deg, G2 within " << o.cad.g2_curvature
            << "% curvature)\n";
  for (cad::EdgeClass c : classes) std::cout << "  " << std::left << std::setw(13) << cad::to_string(c) << counts[c] << "\n";
  std::cout << "\n" << std::right << std::setw(6) << "edge" << std::setw(13) << "faces" << "  " << std::left
            << std::setw(13) << "class" << std::right << std::setw(12) << "length" << std::setw(12) << "angle deg"
            << std::setw(14) << "curv jump %" << std::setw(12) << "gap" << "\n";
  for (const auto& e : edges) {
    const std::string faces = std::to_string(e.face_a) + (e.face_b ? "/" + std::to_string(e.face_b) : "");
    std::cout << std::setw(6) << e.edge << std::setw(13) << faces << "  " << std::left << std::setw(13)
              << cad::to_string(e.continuity) << std::right << std::setprecision(4) << std::setw(12) << e.length
              << std::setw(12) << core::degrees(e.max_angle) << std::setw(14) << 100 * e.max_curvature_jump
              << std::setw(12) << e.max_gap << "\n";
  }
}

}  // namespace

#else

geom::Scene load_cad_scene(const std::string& file, const CadOptions&, bool) {
  throw io::IoError(file, "CAD files need Open CASCADE, which this build lacks (scripts/install-deps installs it)");
}

namespace {
struct ContinuityCommand {
  std::string file;
  bool json = false;
  CadOptions cad;
};
void run_continuity(const ContinuityCommand& o) { (void)load_cad_scene(o.file, o.cad, true); }
}  // namespace

#endif

void add_continuity_command(CLI::App& parent) {
  auto o = std::make_shared<ContinuityCommand>();
  CLI::App* cmd = parent.add_subcommand(
      "continuity", "Classify the edges of a CAD part (STEP, IGES, BREP) as G0 (crease), G1 (tangent) or G2 "
                    "(curvature continuous)");
  cmd->add_option("PART", o->file, "A STEP, IGES or BREP file")->required();
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  o->cad.add_continuity_to(*cmd);
  cmd->callback([o] { run_continuity(*o); });
}

}  // namespace cs::app
