#include "bench_command.h"

#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <cs/core/presets.h>
#include <cs/geom/benchmark_scenes.h>
#include <cs/io/bench_report.h>
#include <cs/render/renderer.h>

#include <cs/scene/values.h>

namespace cs::app {
namespace {

struct BenchOptions {
  std::string backend = "auto", scenarios = "quad,car", size = "1400x1100", json;
  int frames = 0, warmup = 2;
  long long big_triangles = 10'000'000;
  int volume_samples = 256;
};

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports KiB
}

struct Mode {
  std::string name, eval;
  bool aa;
};

core::ShadingParams mode_params(const std::string& name) {
  if (name == "phong") return *core::preset("phong");
  core::ShadingParams p = *core::preset("default");
  if (name == "hatched") p.pattern = core::Pattern::Hatched;
  if (name == "zebra") p.pattern = core::Pattern::Zebra;  // the same mapping function, another argument
  return p;
}

void run_bench(const BenchOptions& o) {
  const auto [width, height] = scene::parse_size("--size", o.size);
  if (o.frames < 0 || o.frames > 100000) throw std::invalid_argument("--frames: must be 0 (automatic) to 100000");
  if (o.warmup < 0 || o.warmup > 1000) throw std::invalid_argument("--warmup: must be 0 to 1000");
  if (o.volume_samples < 2 || o.volume_samples > 1024) throw std::invalid_argument("--volume-samples: 2 to 1024");
  if (o.big_triangles < 2 || o.big_triangles > 200'000'000)
    throw std::invalid_argument("--big-triangles: must be between 2 and 200000000");
  std::string note;
  auto renderer = render::make_renderer(o.backend, &note);
  if (!note.empty()) std::fprintf(stderr, "cycleshade: note: %s\n", note.c_str());

  std::vector<std::string> scenarios;
  std::stringstream list(o.scenarios);
  for (std::string s; std::getline(list, s, ',');) {
    if (s != "quad" && s != "car" && s != "big" && s != "iso" && s != "dvr")
      throw std::invalid_argument("--scenario: unknown scenario '" + s + "' (quad, car, big, iso, dvr)");
    scenarios.push_back(s);
  }

  std::vector<io::BenchRecord> records;
  for (const std::string& scenario : scenarios) {
    geom::Scene scene;
    std::vector<Mode> modes;
    if (scenario == "quad") {
      scene = geom::quad_scene(static_cast<double>(width) / height);
      modes = {{"phong", "direct", false}, {"cycle", "lut", false}, {"cycle", "direct", false},
               {"hatched", "lut", false}, {"cycle", "lut", true}, {"zebra", "lut", false}};
    } else if (scenario == "iso" || scenario == "dvr") {
      std::fprintf(stderr, "sampling the %d^3 volume...\n", o.volume_samples);
      scene = geom::volume_bench_scene(o.volume_samples, scenario == "dvr");
      modes = {{"phong", "lut", false}, {"cycle", "lut", false}, {"hatched", "lut", false}};
    } else {
      std::fprintf(stderr, "building the %s mesh...\n", scenario.c_str());
      scene = scenario == "car" ? geom::body_scene(geom::kPaperCarTriangles, false)
                                : geom::body_scene(static_cast<std::size_t>(o.big_triangles), true);
      modes = {{"phong", "lut", false}, {"cycle", "lut", false}, {"hatched", "lut", false}};
    }
    long long triangles = 0;
    for (const auto& m : scene.meshes) triangles += static_cast<long long>(m.triangle_count());
    for (const Mode& mode : modes) {
      render::RenderSettings s;
      s.width = width, s.height = height;
      s.camera = scene.camera;
      s.shading = mode_params(mode.name);
      s.eval = mode.eval == "lut" ? core::Eval::Lut : core::Eval::Direct;
      s.aa = mode.aa;
      if (auto e = render::validate(s); !e.empty()) throw std::invalid_argument(e);
      int frames = o.frames;
      if (frames == 0) {  // automatic: about two seconds of frames, at least 3
        const double one = renderer->seconds_per_frame(scene, s, o.warmup, 1);
        frames = static_cast<int>(std::clamp(2.0 / std::max(one, 1e-6), 3.0, 500.0));
      }
      const double seconds = renderer->seconds_per_frame(scene, s, o.warmup, frames);
      io::BenchRecord r;
      r.scenario = scenario, r.mode = mode.name, r.eval = mode.eval, r.aa = mode.aa;
      r.backend = renderer->backend(), r.renderer = renderer->device();
      r.width = width, r.height = height, r.triangles = triangles, r.frames = frames;
      r.ms_per_frame = 1000 * seconds, r.fps = 1 / seconds;
      r.mpixel_per_s = width * static_cast<double>(height) / seconds / 1e6;
      r.mtriangle_per_s = static_cast<double>(triangles) / seconds / 1e6;
      r.peak_rss_mb = peak_rss_mb();
      std::fprintf(stderr, "%-5s %-8s %-6s aa=%-3s %9.2f ms/frame\n", scenario.c_str(), mode.name.c_str(),
                   mode.eval.c_str(), mode.aa ? "on" : "off", r.ms_per_frame);
      records.push_back(r);
    }
  }

  // The table, with each row's time relative to Phong in the same scenario.
  std::map<std::string, double> phong;
  for (const auto& r : records)
    if (r.mode == "phong") phong[r.scenario] = r.ms_per_frame;
  std::printf("backend %s, renderer %s, %dx%d\n", renderer->backend().c_str(), renderer->device().c_str(), width,
              height);
  std::printf("%-6s %-8s %-6s %-3s %11s %10s %9s %9s %10s %8s\n", "scen.", "mode", "eval", "aa", "triangles",
              "ms/frame", "fps", "Mpix/s", "x Phong", "RSS MB");
  for (const auto& r : records)
    std::printf("%-6s %-8s %-6s %-3s %11lld %10.2f %9.1f %9.1f %10.2f %8.0f\n", r.scenario.c_str(), r.mode.c_str(),
                r.eval.c_str(), r.aa ? "on" : "off", r.triangles, r.ms_per_frame, r.fps, r.mpixel_per_s,
                phong.count(r.scenario) ? r.ms_per_frame / phong[r.scenario] : 0.0, r.peak_rss_mb);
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
      "Time the paper's scenarios: quad (viewport-filling quadrilateral), car (1,143,796 triangles, "
      "3,431,388 vertices), big (10 million triangles), iso and dvr (a 256^3 Marschner-Lobb volume: its isosurface "
      "at 0.5, or direct volume rendering through the hot transfer function)");
  cmd->add_option("--backend", o->backend, "Renderer: cpu, gl or auto")->capture_default_str();
  cmd->add_option("--scenario", o->scenarios, "Comma-separated: quad, car, big, iso, dvr")->capture_default_str();
  cmd->add_option("--volume-samples", o->volume_samples, "Samples an axis of the iso and dvr scenarios")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Viewport WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--frames", o->frames, "Timed frames per row (0: about 2 seconds' worth)")->capture_default_str();
  cmd->add_option("--warmup", o->warmup, "Untimed frames before timing")->capture_default_str();
  cmd->add_option("--big-triangles", o->big_triangles, "Triangles of the big scenario")->capture_default_str();
  cmd->add_option("--json", o->json, "Also write the records as JSON");
  cmd->callback([o] { run_bench(*o); });
}

}  // namespace cs::app
