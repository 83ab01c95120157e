// Field lines (docs/benchmarks.md, "Field lines"): 10,000 random seeds traced both ways by
// RK45 at the default tolerance, through the calls `cycleshade streamlines FIELD --random
// 10000 -v` makes (scene::FlowRequest::field outside the timing, then its trace), on the
// closed-form `abc` field and the motorbike's U_near_128x51x51.vtk; and the drawing of
// 10,000 motorbike lines (U_near_128x51x51.vti) at 800x600 on cpu and gl, as
// `cycleshade render --field FILE --random 10000 [--aa off | --colour-by speed | --halo 1.5]`
// draws them (the lines traced outside the timing; one untimed frame first, so that
// first-use costs such as gl's shader compiles are not the frame's).
//   build/bench/field_lines_benchmark --benchmark_out=docs/bench/field-lines-2core.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <cs/render/line_overlay.h>
#include <cs/render/renderer.h>
#include <cs/scene/scene_request.h>

#include "bench_context.h"

namespace {

using namespace cs;
namespace fs = std::filesystem;

constexpr int kSeeds = 10'000;
const fs::path kMotorbike = fs::path(CS_SOURCE_DIR) / "../shared/data/motorbike";

// A file field that is not here skips its benchmark, naming the file.
bool missing(benchmark::State& state, const std::string& field) {
  if (field.find('/') == std::string::npos || fs::exists(field)) return false;
  state.SkipWithError((fs::weakly_canonical(field).string() + " is not here").c_str());
  return true;
}

void trace(benchmark::State& state, const std::string& field_name) {
  if (missing(state, field_name)) return;
  scene::FlowRequest flow;  // RK45, both directions, the default tolerance (1e-6 D) and seed
  flow.random = kSeeds;
  const auto field = flow.field(field_name, scene::silent());
  double lines = 0, steps = 0;
  for (auto _ : state) {
    const std::vector<flow::FieldLine> traced = flow.trace(*field, scene::silent());
    lines = static_cast<double>(traced.size());
    steps = 0;
    for (const flow::FieldLine& l : traced) steps += l.steps;
  }
  state.counters["lines"] = lines;
  state.counters["steps"] = steps;
  state.counters["lines_per_second"] = benchmark::Counter(lines, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_second"] = benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
}

// One renderer a backend for the whole run (a gl context is made once); null where the
// backend cannot be made here, with the reason in `why`.
render::Renderer* renderer(const std::string& backend, std::string* why = nullptr) {
  static std::map<std::string, std::unique_ptr<render::Renderer>> made;
  static std::map<std::string, std::string> failed;
  if (!made.count(backend) && !failed.count(backend)) {
    try {
      made[backend] = render::make_renderer(backend);
    } catch (const std::exception& e) {
      failed[backend] = e.what();
    }
  }
  if (why && failed.count(backend)) *why = failed[backend];
  return made.count(backend) ? made[backend].get() : nullptr;
}

// `variant`: "plain", "aa_off", "colour_by_speed" or "halo_1.5".
void draw(benchmark::State& state, const std::string& backend, const std::string& variant) {
  const std::string file = (kMotorbike / "U_near_128x51x51.vti").string();
  if (missing(state, file)) return;
  std::string why;
  render::Renderer* r = renderer(backend, &why);
  if (!r) {
    state.SkipWithError((backend + ": " + why).c_str());
    return;
  }
  scene::SceneRequest request;  // size 800x600, lines 2 pixels wide: the CLI's defaults
  request.field = file;
  request.flow.random = kSeeds;
  if (variant == "aa_off") request.aa = "off";
  if (variant == "colour_by_speed") request.curves.colour_by = "speed";
  if (variant == "halo_1.5") request.curves.halo = 1.5;
  const geom::Scene scene = scene::load_scene(request);
  const render::RenderSettings settings = scene::render_settings(request, scene);
  benchmark::DoNotOptimize(render::render_with_lines(*r, scene, settings, scene::line_style(scene)));
  for (auto _ : state) benchmark::DoNotOptimize(render::render_with_lines(*r, scene, settings, scene::line_style(scene)));
  double segments = 0;
  for (const auto& c : scene.curves) segments += c.size() > 1 ? static_cast<double>(c.size() - 1) : 0;
  state.counters["lines"] = static_cast<double>(scene.curves.size());
  state.counters["segments"] = segments;
  state.SetLabel(r->device());
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("trace/abc", trace, std::string("abc"))
      ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
  benchmark::RegisterBenchmark("trace/motorbike", trace, (kMotorbike / "U_near_128x51x51.vtk").string())
      ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
  for (const char* backend : {"cpu", "gl"})
    for (const char* variant : {"plain", "aa_off", "colour_by_speed", "halo_1.5"})
      benchmark::RegisterBenchmark((std::string("draw/") + backend + "/" + variant).c_str(), draw,
                                   std::string(backend), std::string(variant))
          ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
  std::string renderers;
  for (const char* backend : {"cpu", "gl"})
    if (render::Renderer* r = renderer(backend))
      renderers += (renderers.empty() ? "" : " and ") + r->device() + " on the " + backend + " backend";
  benchmark::AddCustomContext("renderer", renderers.empty() ? "none could be made" : renderers);
  return cs::bench::run(argc, argv);
}
