#include "cs/scene/cad_request.h"

#include <boost/algorithm/string/predicate.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <cs/io/io_error.h>

#include "cs/scene/formats.h"
#include "cs/scene/values.h"
#if CS_HAVE_CAD
#include <cs/cad/cad_model.h>
#endif

namespace cs::scene {
namespace fs = std::filesystem;

const std::vector<std::string>& continuity_classes() {
  static const std::vector<std::string> names{"G0", "G1", "G2", "boundary", "seam", "non-manifold"};
  return names;
}

std::optional<std::string> continuity_class(const std::string& name) {
  for (const std::string& c : continuity_classes())
    if (boost::algorithm::iequals(c, name)) return c;
  return std::nullopt;
}

#if CS_HAVE_CAD
namespace {

cad::TessellationOptions tessellation_options(const CadRequest& o) {
  cad::TessellationOptions t;
  if (o.deflection) {
    check_number("--deflection", *o.deflection, exclusive(0, 1e12, "model units"));
    t.deflection = *o.deflection;
  }
  check_number("--angular-deflection", o.angular_deflection, inclusive(0.1, 90, "degrees"));
  t.angular_deflection = core::radians(o.angular_deflection);
  return t;
}

cad::ContinuityOptions continuity_options(const CadRequest& o) {
  check_number("--g1-angle", o.g1_angle, exclusive(0, 90, "degrees"));
  check_number("--g2-curvature", o.g2_curvature, above_at_most(0, 1000, "percent"));
  check_count("--samples", o.samples, 1, 10000, "points an edge");
  return {core::radians(o.g1_angle), o.g2_curvature / 100, o.samples};
}

void warn(Reporter& reporter, const std::string& file, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) reporter.message(Level::Warning, file + ": " + w);
}

std::string format(const char* f, auto... args) {
  char b[256];
  std::snprintf(b, sizeof b, f, args...);
  return b;
}

}  // namespace

geom::Scene load_cad_scene(const std::string& file, const CadRequest& o, bool edges, Reporter& reporter, bool labels,
                           const io::ReadPolicy& policy) {
  const cad::TessellationOptions t = tessellation_options(o);
  const cad::ContinuityOptions c = continuity_options(o);
  // The child process that reads the part meshes it at the defaults too (cad_reader.cpp):
  // the time said is the read's and the tessellation's together.
  reporter.message(Level::Status, format("reading and tessellating %s ...", file.c_str()));
  const auto start = std::chrono::steady_clock::now();
  const cad::CadModel model = cad::CadModel::read(file, policy);
  warn(reporter, file, model.warnings());
  if (reporter.cancelled()) throw Cancelled();
  cad::Tessellation tess = model.tessellate(t);
  warn(reporter, file, tess.warnings);
  std::size_t triangles = 0;
  for (const auto& m : tess.meshes) triangles += m.triangle_count();
  reporter.message(Level::Status, format("%d faces, %zu triangles in %zu objects (deflection %g, %g deg) in %.2f s",
                                         model.face_count(), triangles, tess.meshes.size(), tess.deflection, o.angular_deflection,
                                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
  geom::Scene scene;
  scene.name = fs::path(file).stem().string();
  scene.meshes = std::move(tess.meshes);
  scene.exact_normals = std::move(tess.exact_normals);
  if (!edges) return scene;
  const std::vector<cad::EdgeReport> report = model.continuity(c);
  scene.lines = model.edge_lines(report, tess.deflection);
  // The legend's rows: the classes present, in the reports' order, with what they mean.
  using K = cad::EdgeClass;
  const std::pair<K, const char*> meanings[] = {{K::G0, "G0 crease"},        {K::G1, "G1 tangent"},
                                                {K::G2, "G2 curvature cont."}, {K::Boundary, "boundary (open)"},
                                                {K::Seam, "seam"},           {K::NonManifold, "non-manifold"}};
  for (const auto& [k, meaning] : meanings)
    if (std::any_of(report.begin(), report.end(), [k = k](const cad::EdgeReport& e) { return e.continuity == k; }))
      scene.line_key.emplace_back(meaning, cad::continuity_colour(k));
  if (labels)
    for (const cad::EdgeReport& e : report)
      if (std::isfinite(e.midpoint.x))
        scene.labels.push_back({e.midpoint, std::to_string(e.edge), cad::continuity_colour(e.continuity)});
  return scene;
}

ContinuityReport continuity_report(const std::string& file, const CadRequest& o, Reporter& reporter,
                                   const AnalysisRequest& analysis, const io::ReadPolicy& policy) {
  const cad::ContinuityOptions options = continuity_options(o);
  if (identify(file).reader != Reader::Cad) throw io::IoError(file, "not a CAD file (continuity takes STEP, IGES or BREP parts)");
  const cad::CadModel model = cad::CadModel::read(file, policy);
  warn(reporter, file, model.warnings());
  ContinuityReport r;
  r.file = file;
  r.faces = model.face_count();
  r.solids = model.solid_count();
  r.g1_angle_deg = o.g1_angle;
  r.g2_curvature_percent = o.g2_curvature;
  r.samples = options.samples;
  for (const cad::EdgeReport& e : model.continuity(options))
    r.edges.push_back({e.edge, e.faces, cad::to_string(e.continuity), e.length, e.midpoint, e.start, e.end, e.curve,
                       e.surfaces, core::degrees(e.max_angle), 100 * e.max_curvature_jump, e.max_gap});
  if (o.faces) {
    const core::AnalysisParams a = analysis.params("draft");
    cad::FaceShapeOptions f;
    f.pull = a.pull ? glm::normalize(*a.pull) : core::Vec3{0, 0, 1};
    f.draft_angle = a.draft_angle;
    r.pull = f.pull;
    r.draft_angle_deg = analysis.draft_angle;
    reporter.message(Level::Status, format("measuring %d faces of %s ...", model.face_count(), file.c_str()));
    for (const cad::FaceShape& s : model.face_shapes(f))
      r.faces_shape.push_back({s.face, s.surface, s.area, s.k1_max, s.k2_min, s.min_radius, core::degrees(s.draft_min),
                               core::degrees(s.draft_max), s.draft_share[0], s.draft_share[1], s.draft_share[2],
                               s.draft_share[3]});
  }
  return r;
}

#else

namespace {
[[noreturn]] void no_cad(const std::string& file) {
  throw io::IoError(file, "CAD files need Open CASCADE, which this build lacks (scripts/install-deps installs it)");
}
}  // namespace

geom::Scene load_cad_scene(const std::string& file, const CadRequest&, bool, Reporter&, bool, const io::ReadPolicy&) {
  no_cad(file);
}
ContinuityReport continuity_report(const std::string& file, const CadRequest&, Reporter&, const AnalysisRequest&,
                                   const io::ReadPolicy&) {
  no_cad(file);
}

#endif

}  // namespace cs::scene
