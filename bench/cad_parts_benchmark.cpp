// CAD parts from Debian's occt-misc (docs/benchmarks.md, "CAD parts"): the tessellation at
// the defaults, and one 800x600 frame on the cpu backend with and without exact normals,
// through the calls `cycleshade render PART --size 800x600 [--exact-normals]` makes
// (scene::load_scene, render_settings, render_with_lines). "read_and_tessellate" times
// CadModel::read and CadModel::tessellate at the defaults together: the child process that
// reads the file meshes it at the defaults (src/cad/cad_reader.cpp), and tessellate then
// builds the meshes from its triangulations. Each frame benchmark draws
// one untimed frame first, so that first-use costs are not the frame's.
//   build/bench/cad_parts_benchmark --benchmark_out=docs/bench/cad-parts-2core.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>
#include <string>

#include <cs/cad/cad_model.h>
#include <cs/render/line_overlay.h>
#include <cs/render/renderer.h>
#include <cs/scene/scene_request.h>

#include "bench_context.h"

namespace {

using namespace cs;
namespace fs = std::filesystem;

const fs::path kData = "/usr/share/opencascade/data";

bool missing(benchmark::State& state, const fs::path& file) {
  if (fs::exists(file)) return false;
  state.SkipWithError((file.string() + " is not here (Debian's occt-misc)").c_str());
  return true;
}

double triangle_count(const std::vector<geom::TriangleMesh>& meshes) {
  double n = 0;
  for (const auto& m : meshes) n += static_cast<double>(m.triangle_count());
  return n;
}

void tessellate(benchmark::State& state, const fs::path& file) {
  if (missing(state, file)) return;
  std::optional<cad::CadModel> model;
  cad::Tessellation tess;
  for (auto _ : state) {
    state.PauseTiming();
    tess = {};
    model.reset();
    state.ResumeTiming();
    model.emplace(cad::CadModel::read(file));
    tess = model->tessellate();  // the defaults are the CLI's: 0.1% of the diagonal, 12 degrees
  }
  state.counters["faces"] = model->face_count();
  state.counters["triangles"] = triangle_count(tess.meshes);
}

void frame(benchmark::State& state, const fs::path& file, bool exact_normals) {
  if (missing(state, file)) return;
  scene::SceneRequest request;  // size 800x600 and every other option at the CLI's default
  request.model = file.string();
  request.exact_normals = exact_normals;
  const geom::Scene scene = scene::load_scene(request);
  const render::RenderSettings settings = scene::render_settings(request, scene);
  const auto renderer = render::make_renderer("cpu");
  benchmark::DoNotOptimize(render::render_with_lines(*renderer, scene, settings, scene::line_style(scene)));
  for (auto _ : state)
    benchmark::DoNotOptimize(render::render_with_lines(*renderer, scene, settings, scene::line_style(scene)));
  state.counters["triangles"] = triangle_count(scene.meshes);
}

}  // namespace

int main(int argc, char** argv) {
  // occ/MAT.brep: one large face, tessellation only (as the table has it).
  for (const char* part : {"occ/bottle.brep", "step/linkrods.step", "iges/bearing.iges", "occ/MAT.brep"})
    benchmark::RegisterBenchmark((std::string("read_and_tessellate/") + part).c_str(), tessellate, kData / part)
        ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);
  for (const char* part : {"occ/bottle.brep", "step/linkrods.step", "iges/bearing.iges"})
    for (const bool exact : {false, true})
      benchmark::RegisterBenchmark((std::string(exact ? "frame_exact_normals/" : "frame/") + part).c_str(), frame,
                                   kData / part, exact)
          ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);
  benchmark::AddCustomContext("renderer", render::make_renderer("cpu")->device() + " on the cpu backend");
  return cs::bench::run(argc, argv);
}
