#include "continuity_command.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include <cs/scene/cad_request.h>
#include <cs/scene/values.h>

#include "cli_options.h"
#include "terminal_reporter.h"

namespace cs::app {
namespace {

struct ContinuityCommand {
  std::string file;
  bool json = false, faces = false;
  std::vector<std::string> classes;  // --class: the classes to list (as continuity_classes() spells them); empty: all
  scene::SceneRequest request;       // its CAD tolerances, and the pull for --faces
};

// The rows --class asks for (all without it); the counts stay the whole part's.
std::vector<scene::EdgeRow> shown(const scene::ContinuityReport& r, const std::vector<std::string>& classes) {
  std::vector<scene::EdgeRow> rows;
  for (const auto& e : r.edges)
    if (classes.empty() || std::find(classes.begin(), classes.end(), e.continuity) != classes.end()) rows.push_back(e);
  return rows;
}

// JSON has no NaN or infinity: a value that is not finite is null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json point(const core::Vec3& p) { return {number(p.x), number(p.y), number(p.z)}; }

void print_json(const scene::ContinuityReport& r, const std::map<std::string, int>& counts,
                const std::vector<std::string>& classes) {
  nlohmann::json j;
  j["file"] = r.file;
  j["faces"] = r.faces;
  j["solids"] = r.solids;
  j["tolerances"] = {{"g1_angle_deg", r.g1_angle_deg}, {"g2_curvature_percent", r.g2_curvature_percent},
                     {"samples", r.samples}};
  for (const std::string& c : scene::continuity_classes()) j["counts"][c] = counts.at(c);
  if (!classes.empty()) j["class_filter"] = classes;
  j["edges"] = nlohmann::json::array();
  for (const auto& e : shown(r, classes))
    j["edges"].push_back({{"edge", e.edge}, {"faces", e.faces}, {"class", e.continuity}, {"length", e.length},
                          {"midpoint", point(e.midpoint)}, {"ends", {point(e.start), point(e.end)}},
                          {"curve", e.curve}, {"surfaces", e.surfaces}, {"max_angle_deg", e.max_angle_deg},
                          {"max_curvature_jump_percent", e.max_curvature_jump_percent}, {"max_gap", e.max_gap}});
  if (!r.faces_shape.empty()) {
    j["draft"] = {{"pull", {r.pull.x, r.pull.y, r.pull.z}}, {"angle_deg", r.draft_angle_deg}};
    j["face_shapes"] = nlohmann::json::array();
    for (const auto& f : r.faces_shape)
      j["face_shapes"].push_back(
          {{"face", f.face}, {"surface", f.surface}, {"area", f.area}, {"k1_max", number(f.k1_max)},
           {"k2_min", number(f.k2_min)}, {"min_radius", number(f.min_radius)},
           {"draft_min_deg", number(f.draft_min_deg)}, {"draft_max_deg", number(f.draft_max_deg)},
           {"draft_share", {{"positive", f.positive}, {"negative", f.negative}, {"in-between", f.in_between},
                            {"vertical", f.vertical}}}});
  }
  std::cout << j.dump(2) << "\n";
}

// Items with `sep` between them: faces "3/5" (JSON's [3, 5]), surfaces "plane/cylinder".
template <class T>
std::string joined(const std::vector<T>& items, const char* sep) {
  std::ostringstream s;
  for (std::size_t i = 0; i < items.size(); ++i) s << (i ? sep : "") << items[i];
  return s.str();
}

// "x,y,z" in 4 significant digits: enough to find the edge on the part. Rounding noise
// (below 1e-9 of the largest coordinate: "-1.8e-15" for a point on a plane through 0) is 0.
std::string xyz(const core::Vec3& p) {
  const double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const auto clean = [&](double v) { return std::abs(v) < 1e-9 * scale ? 0.0 : v; };
  std::ostringstream s;
  s << std::setprecision(4) << clean(p.x) << "," << clean(p.y) << "," << clean(p.z);
  return s.str();
}

// The curve's type and the faces' surface types: "line plane/cylinder".
std::string types(const scene::EdgeRow& e) {
  return e.curve + (e.surfaces.empty() ? "" : " " + joined(e.surfaces, "/"));
}

void print_table(const scene::ContinuityReport& r, const std::map<std::string, int>& counts,
                 const std::vector<std::string>& classes) {
  const std::vector<scene::EdgeRow> rows = shown(r, classes);
  std::cout << r.file << ": " << r.solids << " solids, " << r.faces << " faces, " << r.edges.size() << " edges"
            << (classes.empty() ? "" : ", " + std::to_string(rows.size()) + " shown: " + scene::join(classes)) << " (G1 within "
            << r.g1_angle_deg << " deg, G2 within " << r.g2_curvature_percent << "% curvature)\n";
  for (const std::string& c : scene::continuity_classes())
    std::cout << "  " << std::left << std::setw(13) << c << counts.at(c) << "\n";
  std::cout << "\n" << std::right << std::setw(6) << "edge" << std::setw(13) << "faces" << "  " << std::left
            << std::setw(13) << "class" << std::right << std::setw(12) << "length" << std::setw(12) << "angle deg"
            << std::setw(14) << "curv jump %" << std::setw(12) << "gap" << "  " << std::left << std::setw(28)
            << "midpoint x,y,z" << "curve surfaces" << "\n";
  for (const auto& e : rows) {
    std::cout << std::right << std::setw(6) << e.edge << std::setw(13) << (e.faces.empty() ? "-" : joined(e.faces, "/")) << "  " << std::left
              << std::setw(13) << e.continuity << std::right << std::setprecision(4) << std::setw(12) << e.length
              << std::setw(12) << e.max_angle_deg << std::setw(14) << e.max_curvature_jump_percent << std::setw(12)
              << e.max_gap << "  " << std::left << std::setw(28) << xyz(e.midpoint) << types(e) << "\n";
  }
}

void print_faces(const scene::ContinuityReport& r) {
  std::cout << "\nfaces (curvature in 1/length; draft against " << r.pull.x << "," << r.pull.y << "," << r.pull.z
            << ", needing " << r.draft_angle_deg << " deg; shares of the area)\n"
            << std::setw(6) << "face" << "  " << std::left << std::setw(11) << "surface" << std::right << std::setw(11)
            << "area" << std::setw(11) << "k1 max" << std::setw(11) << "k2 min" << std::setw(11) << "min radius"
            << std::setw(16) << "draft deg" << std::setw(9) << "positive" << std::setw(9) << "negative"
            << std::setw(11) << "in between" << std::setw(9) << "vertical" << "\n";
  const auto percent = [](double share) { return std::to_string(static_cast<int>(std::lround(100 * share))) + "%"; };
  for (const auto& f : r.faces_shape) {
    std::ostringstream draft;
    draft << std::fixed << std::setprecision(1) << f.draft_min_deg << ".." << f.draft_max_deg;
    std::cout << std::setw(6) << f.face << "  " << std::left << std::setw(11) << f.surface << std::right
              << std::setprecision(4) << std::setw(11) << f.area << std::setw(11) << f.k1_max << std::setw(11)
              << f.k2_min << std::setw(11) << f.min_radius << std::setw(16) << draft.str() << std::setw(9)
              << percent(f.positive) << std::setw(9) << percent(f.negative) << std::setw(11) << percent(f.in_between)
              << std::setw(9) << percent(f.vertical) << "\n";
  }
}

void run_continuity(const ContinuityCommand& o) {
  TerminalReporter reporter("cycleshade", false);
  scene::CadRequest cad = o.request.cad;
  cad.faces = o.faces;
  const scene::ContinuityReport r = scene::continuity_report(o.file, cad, reporter, o.request.analysis,
                                                                  scene::read_policy(o.request));
  std::map<std::string, int> counts;
  for (const std::string& c : scene::continuity_classes()) counts[c] = 0;
  for (const auto& e : r.edges) ++counts[e.continuity];
  if (o.json) {
    print_json(r, counts, o.classes);
  } else {
    print_table(r, counts, o.classes);
    if (o.faces) print_faces(r);
  }
}

}  // namespace

void add_continuity_command(CLI::App& parent) {
  auto o = std::make_shared<ContinuityCommand>();
  CLI::App* cmd = parent.add_subcommand(
      "continuity", "Classify the edges of a CAD part (STEP, IGES, BREP) as G0 (crease), G1 (tangent) or G2 "
                    "(curvature continuous)");
  cmd->add_option("PART", o->file, "A STEP, IGES or BREP file")->required();
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  cmd->add_flag("--faces", o->faces,
                "Also each face: its surface type, area, extreme curvatures and draft classes against --pull (from "
                "the B-rep; the part is tessellated for it)");
  cmd->add_option("--class", o->classes,
                  "Only list edges of these classes (repeat it, or a comma list): " +
                      scene::join(scene::continuity_classes()) + " (any case); the counts stay the whole part's")
      ->delimiter(',');
  add_options(*cmd, o->request, {scene::Group::Continuity, scene::Group::Files});
  add_options(*cmd, o->request, std::vector<std::string>{"--pull", "--draft-angle"});
  cmd->callback([o] {
    // The classes as the reports spell them (CLI11 leaves a vector option's validators to
    // its results, which a delimiter skips: checked here, a usage error all the same).
    for (std::string& name : o->classes) {
      const std::optional<std::string> c = scene::continuity_class(name);
      if (!c)
        throw CLI::ValidationError("--class: unknown class '" + name + "' (expected " +
                                   scene::join(scene::continuity_classes()) + ")");
      name = *c;
    }
    run_continuity(*o);
  });
}

}  // namespace cs::app
