#include "bench_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <cs/io/bench_report.h>
#include <cs/render/renderer.h>
#include <cs/scene/benchmark.h>
#include <cs/scene/values.h>

#include "terminal_reporter.h"

namespace cs::app {
namespace {

struct BenchOptions {
  std::string backend = "auto", scenarios = "quad,car", size = "1400x1100", json, model, memory_budget;
  bool scenarios_given = false;
  int frames = 0, warmup = 2;
  long long big_triangles = 10'000'000;
  int volume_samples = 256;
};

void run_bench(const BenchOptions& o) {
  scene::BenchRequest request;
  std::tie(request.width, request.height) = scene::parse_size("--size", o.size);
  request.scenarios.clear();
  // --model alone times the model; with --scenario, the scenarios and then the model.
  std::stringstream list(o.model.empty() || o.scenarios_given ? o.scenarios : "");
  for (std::string s; std::getline(list, s, ',');) request.scenarios.push_back(s);
  request.model = o.model;
  request.model_request.memory_budget = o.memory_budget;
  request.frames = o.frames, request.warmup = o.warmup;
  request.big_triangles = o.big_triangles, request.volume_samples = o.volume_samples;
  std::string note;
  auto renderer = render::make_renderer(o.backend, &note);
  if (!note.empty()) std::fprintf(stderr, "cycleshade: note: %s\n", note.c_str());
  TerminalReporter reporter("cycleshade", true);  // the rows as they are timed
  const std::vector<io::BenchRecord> records = scene::run_benchmark(request, *renderer, reporter);

  // The table, with each row's time relative to Phong in the same scenario.
  std::map<std::string, double> phong;
  for (const auto& r : records)
    if (r.mode == "phong") phong[r.scenario] = r.ms_per_frame;
  std::printf("backend %s, renderer %s, %dx%d\n", renderer->backend().c_str(), renderer->device().c_str(),
              request.width, request.height);
  if (!records.empty())
    std::printf("commit %s, %s build, %s, %d threads\n", records[0].commit.c_str(), records[0].build_type.c_str(),
                records[0].cpu.c_str(), records[0].threads);
  int name_width = 6;  // the scenario column fits its longest name (model:FILE)
  for (const auto& r : records) name_width = std::max(name_width, static_cast<int>(r.scenario.size()));
  std::printf("%-*s %-8s %-6s %-3s %11s %10s %10s %9s %9s %10s %8s\n", name_width, "scen.", "mode", "eval", "aa",
              "triangles", "ms/frame", "median ms", "fps", "Mpix/s", "x Phong", "RSS MB");
  for (const auto& r : records)
    std::printf("%-*s %-8s %-6s %-3s %11lld %10.2f %10.2f %9.1f %9.1f %10.2f %8.0f\n", name_width, r.scenario.c_str(),
                r.mode.c_str(), r.eval.c_str(), r.aa ? "on" : "off", r.triangles, r.ms_per_frame, r.ms_median, r.fps,
                r.mpixel_per_s, phong.count(r.scenario) ? r.ms_per_frame / phong[r.scenario] : 0.0, r.peak_rss_mb);
  if (!o.json.empty()) {
    io::write_bench_json(o.json, records);
    std::printf("%s\n", o.json.c_str());
  }
}

}  // namespace

void add_bench_command(CLI::App& parent) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "bench",
      "Time the paper's scenarios: floor (gl: the quad's formulas in a minimal program, the speed of light), "
      "quad (viewport-filling quadrilateral), car (1,143,796 triangles, "
      "3,431,388 vertices), big (10 million triangles), iso and dvr (a 256^3 Marschner-Lobb volume: its isosurface "
      "at 0.5, or direct volume rendering through the hot transfer function)");
  cmd->add_option("--backend", o->backend, "Renderer: cpu, gl or auto")->capture_default_str();
  cmd->add_option("--scenario", o->scenarios, "Comma-separated: floor, quad, car, big, iso, dvr")->capture_default_str();
  cmd->add_option("--model", o->model,
                  "Also time this model (any format render reads, its first view fitted to --size): alone unless "
                  "--scenario is given; recorded as scenario model:NAME");
  cmd->add_option("--memory-budget", o->memory_budget, "The most the model's data may take (as for render)");
  cmd->add_option("--volume-samples", o->volume_samples, "Samples an axis of the iso and dvr scenarios")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Viewport WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--frames", o->frames, "Timed frames per row (0: about 2 seconds' worth)")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "Untimed frames before timing")->capture_default_str();
  cmd->add_option("--big-triangles", o->big_triangles, "Triangles of the big scenario")->capture_default_str();
  cmd->add_option("--json", o->json,
                  "Also write the records as JSON (with each row's fastest, median and slowest frame, and the "
                  "commit, date, CPU, threads, build type, library versions and command line)");
  cmd->callback([o, cmd] {
    o->scenarios_given = cmd->get_option("--scenario")->count() > 0;
    run_bench(*o);
  });
}

}  // namespace cs::app
