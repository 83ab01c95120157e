#include "streamlines_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <cs/flow/analytic_fields.h>
#include <cs/flow/integrate.h>
#include <cs/io/atomic_write.h>
#include <cs/io/line_export.h>

#include <cs/scene/scene_request.h>

#include "cli_options.h"
#include "terminal_reporter.h"

namespace cs::app {
namespace fs = std::filesystem;
namespace {

struct StreamlineOptions {
  std::string field, output, surface;
  bool verbose = false;
  scene::SceneRequest request;  // its flow options
};

void run_streamlines(const StreamlineOptions& o) {
  const scene::FlowRequest& flow = o.request.flow;
  TerminalReporter reporter("cycleshade", o.verbose);
  const auto field = flow.field(o.field, reporter, scene::read_policy(o.request));
  const fs::path output = o.output.empty() ? fs::path(o.field + ".vtp") : fs::path(o.output);
  const std::string ext = output.extension().string();
  if (ext != ".vtp" && ext != ".csv") throw std::invalid_argument("-o: " + output.string() + ": expected .vtp or .csv");
  if (!flow.seeds_file.empty()) io::ensure_not_same_file(output, flow.seeds_file);
  const auto start = std::chrono::steady_clock::now();
  std::vector<flow::FieldLine> lines;
  if (o.surface.empty()) {
    lines = flow.trace(*field, reporter);
  } else {
    io::ensure_not_same_file(output, o.surface);
    scene::SceneRequest surface;  // read as render reads a MODEL: any mesh or CAD file
    surface.model = o.surface;
    lines = flow.trace_on_surface(*field, scene::load_scene(surface, reporter).meshes, reporter);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (ext == ".csv") io::write_lines_csv(output, lines);
  else io::write_lines_vtp(output, lines);
  std::cout << output.string() << "\n";
  if (reporter.watched()) {
    std::map<std::string, int> ends;
    long long steps = 0;
    for (const auto& l : lines) {
      steps += l.steps;
      if (l.direction != flow::Direction::Backward) ++ends[flow::to_string(l.forward_end)];
      if (l.direction != flow::Direction::Forward) ++ends[flow::to_string(l.backward_end)];
    }
    std::fprintf(stderr, "%zu lines, %lld steps in %.3f s; ends:", lines.size(), steps, seconds);
    for (const auto& [why, n] : ends) std::fprintf(stderr, " %s %d", why.c_str(), n);
    std::fprintf(stderr, "\n");
  }
}

}  // namespace

void add_streamlines_command(CLI::App& parent) {
  auto o = std::make_shared<StreamlineOptions>();
  CLI::App* cmd = parent.add_subcommand("streamlines", "Integrate streamlines or pathlines of a vector field");
  cmd->add_option("FIELD", o->field, "A built-in field (abc, tornado, double-gyre, resolution-change) or a file: .vti, .vtk, .vtu, .nrrd, .nhdr, .pvd, U_###.vti")->required();
  cmd->add_option("-o,--output", o->output, "Lines out: .vtp (VTK PolyData, for ParaView) or .csv (default FIELD.vtp)");
  add_options(*cmd, o->request, {scene::Group::Flow, scene::Group::Files});
  cmd->add_option("--seed", o->request.flow.seed, "Random generator seed")->capture_default_str();
  cmd->add_option("--surface", o->surface, "Trace on this mesh's surface (the field projected onto it): a mesh file");
  cmd->add_flag("-v,--verbose", o->verbose, "Report lines, steps, time and why lines ended");
  cmd->callback([o] { run_streamlines(*o); });
}

}  // namespace cs::app
