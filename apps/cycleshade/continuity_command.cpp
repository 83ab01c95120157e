#include "continuity_command.h"

#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include <cs/scene/cad_request.h>

#include "cli_options.h"
#include "terminal_reporter.h"

namespace cs::app {
namespace {

struct ContinuityCommand {
  std::string file;
  bool json = false;
  scene::SceneRequest request;  // its CAD tolerances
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

void run_continuity(const ContinuityCommand& o) {
  TerminalReporter reporter("cycleshade", false);
  const scene::ContinuityReport r = scene::continuity_report(o.file, o.request.cad, reporter);
  std::map<std::string, int> counts;
  for (const std::string& c : scene::continuity_classes()) counts[c] = 0;
  for (const auto& e : r.edges) ++counts[e.continuity];
  if (o.json) print_json(r, counts);
  else print_table(r, counts);
}

}  // namespace

void add_continuity_command(CLI::App& parent) {
  auto o = std::make_shared<ContinuityCommand>();
  CLI::App* cmd = parent.add_subcommand(
      "continuity", "Classify the edges of a CAD part (STEP, IGES, BREP) as G0 (crease), G1 (tangent) or G2 "
                    "(curvature continuous)");
  cmd->add_option("PART", o->file, "A STEP, IGES or BREP file")->required();
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  add_options(*cmd, o->request, {scene::Group::Continuity});
  cmd->callback([o] { run_continuity(*o); });
}

}  // namespace cs::app
