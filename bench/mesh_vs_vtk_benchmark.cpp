// The paper's car (1,143,796 triangles, 3,431,388 unshared vertices, as an exported STL has
// them) and the 10M-triangle body at 1400x1100: cycleshade's gl backend next to VTK's
// vtkPolyDataMapper (ParaView 5.11's VTK 9.2) on the same triangles, normals, camera and
// window, in one run. VTK's rows: its own Phong (per-fragment lighting, one light fixed to
// the camera where ours is), and the same mapper with our shading spliced into its fragment
// shader (the ParaView plugin's replacements, render/paraview_shaders.h) for cycle and
// hatched shading; pattern anti-aliasing off on both. Each frame is timed to its completion
// (Render and WaitForCompletion, a glFinish, which includes VTK's copy of its frame to the
// window's buffer; ours frame_seconds, a glFinish a frame, into our frame's attachment), the
// model uploaded once, untimed.
// VTK renders through GLX, so run it under Xvfb:
//   xvfb-run -s "-screen 0 1600x1200x24" build/bench/mesh_vs_vtk_benchmark
// CS_BENCH_MODEL=FILE times any mesh that `render` reads instead of the two bodies (loaded as
// `cycleshade bench --model` loads it). With CS_BENCH_IMAGES=DIR each case writes its frame
// there as PNG, to see that both draw the same view.
#include <benchmark/benchmark.h>

#include "bench_context.h"

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkTypeInt64Array.h>
#include <vtkWindowToImageFilter.h>

#include <cs/core/presets.h>
#include <cs/geom/benchmark_scenes.h>
#include <cs/io/image_writers.h>
#include <cs/render/paraview_shaders.h>
#include <cs/render/renderer.h>
#include <cs/scene/scene_request.h>

namespace {

using namespace cs;

constexpr int kWidth = 1400, kHeight = 1100;
constexpr int kWarmup = 2, kFrames = 10;

enum class Model { Car, Big };

// The scene of a case, made once (the 10M body takes seconds); its camera is the one the
// first view of `render` would show.
const geom::Scene& scene_of(Model m) {
  static const std::string file = std::getenv("CS_BENCH_MODEL") ? std::getenv("CS_BENCH_MODEL") : "";
  const auto make = [&](Model which) {
    if (!file.empty()) {
      scene::SceneRequest load;
      load.model = file;
      load.size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
      geom::Scene s = scene::load_scene(load);
      s.camera = scene::render_settings(load, s).camera;
      for (geom::TriangleMesh& mesh : s.meshes)
        if (mesh.normals.empty()) geom::compute_vertex_normals(mesh);  // VTK's rows take point normals
      return s;
    }
    return which == Model::Car ? geom::body_scene(geom::kPaperCarTriangles, false)
                               : geom::body_scene(10'000'000, true);
  };
  if (m == Model::Car) {
    static const geom::Scene car = make(Model::Car);
    return car;
  }
  static const geom::Scene big = make(Model::Big);
  return big;
}

core::ShadingParams mode_params(const std::string& name) {
  if (name == "phong") return *core::preset("phong");
  core::ShadingParams p = *core::preset("default");
  if (name == "hatched") p.pattern = core::Pattern::Hatched;
  return p;
}

constexpr core::Vec3 kLight{0.5, 0.7, 1.0};  // towards the light, camera space (ours and VTK's)

// The scene's meshes as one vtkPolyData: the same float positions, unit normals and
// triangles, vertices shared exactly where ours are.
vtkNew<vtkPolyData> to_vtk(const geom::Scene& scene) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  vtkNew<vtkTypeInt64Array> offsets, connectivity;
  offsets->InsertNextValue(0);
  vtkTypeInt64 base = 0;
  for (const geom::TriangleMesh& m : scene.meshes) {
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      points->InsertNextPoint(m.positions[i].x, m.positions[i].y, m.positions[i].z);
      normals->InsertNextTuple3(m.normals[i].x, m.normals[i].y, m.normals[i].z);
    }
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      for (int k = 0; k < 3; ++k) connectivity->InsertNextValue(base + vtkTypeInt64{m.indices[3 * t + k]});
      offsets->InsertNextValue(connectivity->GetNumberOfValues());
    }
    base += static_cast<vtkTypeInt64>(m.positions.size());
  }
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(offsets, connectivity);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->GetPointData()->SetNormals(normals);
  poly->SetPolys(triangles);
  return poly;
}

void write_vtk_frame(vtkRenderWindow* window, const std::string& name) {
  const char* dir = std::getenv("CS_BENCH_IMAGES");
  if (!dir) return;
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->SetFileName((std::string(dir) + "/vtk-" + name + ".png").c_str());
  png->Write();
}

// VTK's mapper, `mode` "vtk-phong" (its own shading) or a mode of ours spliced in.
// With CS_BENCH_MODEL the file is timed in the car rows alone.
bool skipped(benchmark::State& state, Model model) {
  if (model != Model::Big || !std::getenv("CS_BENCH_MODEL")) return false;
  state.SkipWithError("CS_BENCH_MODEL: its file is timed in the car rows");
  return true;
}

void vtk_mapper(benchmark::State& state, Model model, const std::string& mode) {
  if (skipped(state, model)) return;
  const geom::Scene& scene = scene_of(model);
  const vtkNew<vtkPolyData> poly = to_vtk(scene);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  const core::ShadingParams phong = *core::preset("phong");
  vtkProperty* p = actor->GetProperty();
  p->SetInterpolationToPhong();
  p->SetColor(phong.phong.colour.r, phong.phong.colour.g, phong.phong.colour.b);
  p->SetAmbient(phong.phong.ka), p->SetDiffuse(phong.phong.kd), p->SetSpecular(phong.phong.ks);
  p->SetSpecularPower(phong.phong.ns);
  if (mode != "vtk-phong") {
    render::ParaViewShading s;
    s.params = mode_params(mode);
    s.light = kLight;
    s.aa_spacing_px = 0.0;
    for (const render::ShaderReplacement& r : render::paraview_surface_replacements(s))
      actor->GetShaderProperty()->AddFragmentShaderReplacement(r.original, true, r.replacement, false);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.16, 0.17, 0.2);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(kLight.x, kLight.y, kLight.z);
  light->SetFocalPoint(0, 0, 0);
  renderer->AddLight(light);
  const geom::Camera& cam = scene.camera;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(cam.eye.x, cam.eye.y, cam.eye.z);
  camera->SetFocalPoint(cam.target.x, cam.target.y, cam.target.z);
  camera->SetViewUp(cam.up.x, cam.up.y, cam.up.z);
  camera->SetViewAngle(cam.fov_y * 180 / 3.14159265358979323846);
  if (cam.projection == geom::Projection::Orthographic) {
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.5 * cam.view_height);
  }
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);  // one sample a pixel, as ours
  window->SetOffScreenRendering(1);
  window->SetSize(kWidth, kHeight);
  window->AddRenderer(renderer);
  for (int i = 0; i < kWarmup; ++i) window->Render();  // uploads the mesh, compiles: untimed
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.SetLabel(mode == "vtk-phong" ? "vtkPolyDataMapper, its Phong" : "vtkPolyDataMapper, ours spliced in");
  state.counters["triangles"] = static_cast<double>(poly->GetNumberOfPolys());
  write_vtk_frame(window, std::string(model == Model::Car ? "car-" : "big-") + mode);
}

void ours(benchmark::State& state, Model model, const std::string& mode) {
  if (skipped(state, model)) return;
  static const auto gl = render::make_renderer("gl");
  const geom::Scene& scene = scene_of(model);
  render::RenderSettings s;
  s.width = kWidth, s.height = kHeight;
  s.camera = scene.camera;
  s.shading = mode_params(mode);
  s.light.direction = kLight;
  s.aa = false;  // as VTK's rows with our shading (their anti-aliasing is off too)
  gl->keep_uploaded(&scene);
  (void)gl->frame_seconds(scene, s, kWarmup, 1);  // uploads, compiles: untimed
  for (auto _ : state) state.SetIterationTime(gl->frame_seconds(scene, s, 0, 1).front());
  state.SetLabel(gl->device());
  if (const char* dir = std::getenv("CS_BENCH_IMAGES")) {
    io::write_png(std::string(dir) + "/ours-" + (model == Model::Car ? "car-" : "big-") + mode + ".png", kWidth,
                  kHeight, gl->render(scene, s).rgb);
  }
  gl->keep_uploaded(nullptr);
}

}  // namespace

// VTK first: its GLX context cannot be made current once our EGL one has been (Mesa).
#define CS_VTK_ROW(model, mode, name) \
  BENCHMARK_CAPTURE(vtk_mapper, name, model, mode)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(kFrames)
#define CS_OUR_ROW(model, mode, name) \
  BENCHMARK_CAPTURE(ours, name, model, mode)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(kFrames)
CS_VTK_ROW(Model::Car, "vtk-phong", car_phong);
CS_VTK_ROW(Model::Car, "default", car_cycle);
CS_VTK_ROW(Model::Car, "hatched", car_hatched);
CS_VTK_ROW(Model::Big, "vtk-phong", big_phong);
CS_VTK_ROW(Model::Big, "default", big_cycle);
CS_OUR_ROW(Model::Car, "phong", car_phong);
CS_OUR_ROW(Model::Car, "default", car_cycle);
CS_OUR_ROW(Model::Car, "hatched", car_hatched);
CS_OUR_ROW(Model::Big, "phong", big_phong);
CS_OUR_ROW(Model::Big, "default", big_cycle);

int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
