#include "continuity_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include <cs/scene/cad_request.h>

#include "cli_options.h"
#include "terminal_reporter.h"

namespace cs::app {
namespace {

struct ContinuityCommand {
  std::string file;
  bool json = false, faces = false;
  scene::SceneRequest request;  // its CAD tolerances, and the pull for --faces
};

void print_json(const scene::ContinuityReport& r, const std::map<std::string, int>& counts) {
  nlohmann::json j;
  j["file"] = r.file;
  j["faces"] = r.faces;
  j["solids"] = r.solids;
  j["tolerances"] = {{"g1_angle_deg", r.g1_angle_deg}, {"g2_curvature_percent", r.g2_curvature_percent},
                     {"samples", r.samples}};
  for (const std::string& c : scene::continuity_classes()) j["counts"][c] = counts.at(c);
  j["edges"] = nlohmann::json::array();
  for (const auto& e : r.edges)
    j["edges"].push_back({{"edge", e.edge}, {"faces", {e.face_a, e.face_b}}, {"class", e.continuity},
                          {"length", e.length}, {"max_angle_deg", e.max_angle_deg},
                          {"max_curvature_jump_percent", e.max_curvature_jump_percent}, {"max_gap", e.max_gap}});
  if (!r.faces_shape.empty()) {
    j["draft"] = {{"pull", {r.pull.x, r.pull.y, r.pull.z}}, {"angle_deg", r.draft_angle_deg}};
    j["face_shapes"] = nlohmann::json::array();
    // JSON has no NaN or infinity: a face without curvature (or draft) has null there.
    const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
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

void print_table(const scene::ContinuityReport& r, const std::map<std::string, int>& counts) {
  std::cout << r.file << ": " << r.solids << " solids, " << r.faces << " faces, " << r.edges.size()
            << " edges (G1 within " << r.g1_angle_deg << " deg, G2 within " << r.g2_curvature_percent
            << "% curvature)\n";
  for (const std::string& c : scene::continuity_classes())
    std::cout << "  " << std::left << std::setw(13) << c << counts.at(c) << "\n";
  std::cout << "\n" << std::right << std::setw(6) << "edge" << std::setw(13) << "faces" << "  " << std::left
            << std::setw(13) << "class" << std::right << std::setw(12) << "length" << std::setw(12) << "angle deg"
            << std::setw(14) << "curv jump %" << std::setw(12) << "gap" << "\n";
  for (const auto& e : r.edges) {
    const std::string faces = std::to_string(e.face_a) + (e.face_b ? "/" + std::to_string(e.face_b) : "");
    std::cout << std::setw(6) << e.edge << std::setw(13) << faces << "  " << std::left << std::setw(13)
              << e.continuity << std::right << std::setprecision(4) << std::setw(12) << e.length << std::setw(12)
              << e.max_angle_deg << std::setw(14) << e.max_curvature_jump_percent << std::setw(12) << e.max_gap
              << "\n";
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
  const scene::ContinuityReport r = scene::continuity_report(o.file, cad, reporter, o.request.analysis);
  std::map<std::string, int> counts;
  for (const std::string& c : scene::continuity_classes()) counts[c] = 0;
  for (const auto& e : r.edges) ++counts[e.continuity];
  if (o.json) {
    print_json(r, counts);
  } else {
    print_table(r, counts);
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
  add_options(*cmd, o->request, {scene::Group::Continuity});
  add_options(*cmd, o->request, std::vector<std::string>{"--pull", "--draft-angle"});
  cmd->callback([o] { run_continuity(*o); });
}

}  // namespace cs::app
