#include "cs/scene/benchmark.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>

#include <cs/core/presets.h>
#include <cs/geom/benchmark_scenes.h>

#include "cs/scene/values.h"
#include "cs/scene/volume_request.h"

namespace cs::scene {
namespace {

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

}  // namespace

const std::vector<std::string>& benchmark_scenarios() {
  static const std::vector<std::string> names{"quad", "car", "big", "iso", "dvr"};
  return names;
}

std::vector<io::BenchRecord> run_benchmark(const BenchRequest& o, render::Renderer& renderer, Reporter& reporter) {
  const int width = o.width, height = o.height;
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("--size: 1 to 16384 pixels a side");
  if (o.frames < 0 || o.frames > 100000) throw std::invalid_argument("--frames: must be 0 (automatic) to 100000");
  if (o.warmup < 0 || o.warmup > 1000) throw std::invalid_argument("--warmup: must be 0 to 1000");
  VolumeRequest::check_samples(o.volume_samples);
  if (o.big_triangles < 2 || o.big_triangles > 200'000'000)
    throw std::invalid_argument("--big-triangles: must be between 2 and 200000000");
  const auto& known = benchmark_scenarios();
  for (const std::string& s : o.scenarios)
    if (std::find(known.begin(), known.end(), s) == known.end())
      throw std::invalid_argument("--scenario: unknown scenario '" + s + "' (" + join(known) + ")");
  if (o.scenarios.empty()) throw std::invalid_argument("--scenario: no scenario given");

  std::vector<io::BenchRecord> records;
  for (const std::string& scenario : o.scenarios) {
    geom::Scene scene;
    std::vector<Mode> modes;
    if (scenario == "quad") {
      scene = geom::quad_scene(static_cast<double>(width) / height);
      modes = {{"phong", "direct", false}, {"cycle", "lut", false}, {"cycle", "direct", false},
               {"hatched", "lut", false}, {"cycle", "lut", true}, {"zebra", "lut", false}};
    } else if (scenario == "iso" || scenario == "dvr") {
      reporter.message(Level::Status, "sampling the " + std::to_string(o.volume_samples) + "^3 volume...");
      scene = geom::volume_bench_scene(o.volume_samples, scenario == "dvr");
      modes = {{"phong", "lut", false}, {"cycle", "lut", false}, {"hatched", "lut", false}};
    } else {
      reporter.message(Level::Status, "building the " + scenario + " mesh...");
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
        const double one = renderer.seconds_per_frame(scene, s, o.warmup, 1);
        frames = static_cast<int>(std::clamp(2.0 / std::max(one, 1e-6), 3.0, 500.0));
      }
      const double seconds = renderer.seconds_per_frame(scene, s, o.warmup, frames);
      io::BenchRecord r;
      r.scenario = scenario, r.mode = mode.name, r.eval = mode.eval, r.aa = mode.aa;
      r.backend = renderer.backend(), r.renderer = renderer.device();
      r.width = width, r.height = height, r.triangles = triangles, r.frames = frames;
      r.ms_per_frame = 1000 * seconds, r.fps = 1 / seconds;
      r.mpixel_per_s = width * static_cast<double>(height) / seconds / 1e6;
      r.mtriangle_per_s = static_cast<double>(triangles) / seconds / 1e6;
      r.peak_rss_mb = peak_rss_mb();
      char line[128];
      std::snprintf(line, sizeof line, "%-5s %-8s %-6s aa=%-3s %9.2f ms/frame", scenario.c_str(), mode.name.c_str(),
                    mode.eval.c_str(), mode.aa ? "on" : "off", r.ms_per_frame);
      reporter.message(Level::Status, line);
      records.push_back(r);
      if (reporter.cancelled()) throw Cancelled();
    }
  }
  return records;
}

}  // namespace cs::scene

