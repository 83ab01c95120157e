// What one frame of cycleshade-view costs on the paper's car (1,143,796 triangles): drawn
// into the window's texture on the GPU (render_to_texture, as the viewer draws a frame with
// nothing over it), and the gl backend's render() with its read-back (as the viewer draws a
// map, lines or labels), at the window's size when still and at half of it while dragging;
// render() with the model kept on the GPU (as the viewer does) and uploaded each frame; and
// the frame on the GPU of the same car welded, as a reader leaves a file of it (the STL
// reader and assimp merge a corner's copies: a sixth of the vertices). docs/benchmarks.md
// quotes the figures.
#include <benchmark/benchmark.h>

#include "bench_context.h"

#include <cs/core/presets.h>
#include <cs/geom/benchmark_scenes.h>
#include <cs/geom/camera.h>
#include <cs/geom/triangle_mesh.h>

#include "gl/frame_texture.h"
#include "gl/gl_renderer.h"

namespace {

using namespace cs;

const geom::Scene& car() {
  static const geom::Scene scene = geom::body_scene(geom::kPaperCarTriangles, false);
  return scene;
}

const geom::Scene& welded_car() {
  static const geom::Scene scene = [] {
    geom::Scene s = car();
    for (geom::TriangleMesh& m : s.meshes) geom::weld_vertices(m);
    return s;
  }();
  return scene;
}

render::gl::GlRenderer& renderer() {
  static render::gl::GlRenderer gl;
  return gl;
}

// The frame of a window state.range(0) wide (height 3/4 of it) at 1 / state.range(1) of
// its size (1 still, 2 dragging), default preset.
render::RenderSettings frame_settings(const benchmark::State& state, const geom::Scene& scene) {
  render::RenderSettings s;
  s.width = static_cast<int>(state.range(0) / state.range(1));
  s.height = s.width * 3 / 4;
  s.camera = scene.camera;
  s.shading = *core::preset("default");
  return s;
}

// args: window width (height 3/4 of it), divisor (1 still, 2 dragging), kept on the GPU.
void BM_ViewerFrame(benchmark::State& state) {
  const geom::Scene& scene = car();
  const render::RenderSettings s = frame_settings(state, scene);
  renderer().keep_uploaded(state.range(2) ? &scene : nullptr);
  for (auto _ : state) benchmark::DoNotOptimize(renderer().render(scene, s));
  state.SetLabel(std::to_string(s.width) + "x" + std::to_string(s.height) + (state.range(2) ? " kept" : " uploaded"));
  renderer().keep_uploaded(nullptr);
}
BENCHMARK(BM_ViewerFrame)
    ->ArgsProduct({{800, 1400}, {1, 2}, {1, 0}})
    ->ArgNames({"window", "divisor", "kept"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// The frame as the viewer draws it now: into the texture the window shows, no read-back
// (GlRenderer::render_to_texture), the model kept on the GPU, timed to its completion;
// args: window width, divisor, welded (the car as a reader leaves a file of it).
void BM_ViewerFrameOnTheGpu(benchmark::State& state) {
  const geom::Scene& scene = state.range(2) ? welded_car() : car();
  const render::RenderSettings s = frame_settings(state, scene);
  renderer().keep_uploaded(&scene);
  render::gl::FrameTexture shown;
  for (auto _ : state) {
    renderer().render_to_texture(scene, s, shown);
    renderer().finish();
  }
  state.SetLabel(std::to_string(s.width) + "x" + std::to_string(s.height) + " kept, on the GPU" +
                 (state.range(2) ? ", welded: " + std::to_string(scene.meshes.front().positions.size()) + " vertices" : ""));
  shown.clear();
  renderer().keep_uploaded(nullptr);
}
BENCHMARK(BM_ViewerFrameOnTheGpu)
    ->ArgsProduct({{800, 1400}, {1, 2}, {0, 1}})
    ->ArgNames({"window", "divisor", "welded"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// The same frame as `cycleshade bench` times it (Renderer::frame_seconds: the draw alone,
// its set-up outside), for the ratio of the viewer's frame to bench's in one run.
void BM_BenchFrame(benchmark::State& state) {
  const geom::Scene& scene = car();
  const render::RenderSettings s = frame_settings(state, scene);
  renderer().keep_uploaded(&scene);
  for (auto _ : state) state.SetIterationTime(renderer().frame_seconds(scene, s, 0, 1).front());
  state.SetLabel(std::to_string(s.width) + "x" + std::to_string(s.height) + " as bench times it");
  renderer().keep_uploaded(nullptr);
}
BENCHMARK(BM_BenchFrame)
    ->ArgsProduct({{800, 1400}, {1, 2}})
    ->ArgNames({"window", "divisor"})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("renderer", renderer().device() + " on the gl backend");
  return cs::bench::run(argc, argv);
}
