// The 256^3 Marschner-Lobb volume at 1024x1024: cycleshade's gl backend next to VTK's GPU
// volume mapper (vtkGPUVolumeRayCastMapper, Phong on the gradient) on the same samples,
// camera, transfer function and step, in one run: DVR through the "hot" transfer function
// and the isosurface at 0.5. VTK renders through GLX, so run it under Xvfb:
//   xvfb-run -s "-screen 0 1280x1280x24" build/bench/volume_vs_vtk_benchmark
// On a machine without a GPU both run on Mesa's llvmpipe (see docs/benchmarks.md). With
// CS_BENCH_IMAGES=DIR each case also writes its frame there as PNG (to see that both draw
// the same view).
#include <benchmark/benchmark.h>

#include "bench_context.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkFloatArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkCamera.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkPNGWriter.h>
#include <vtkWindowToImageFilter.h>

#include <cs/core/presets.h>
#include <cs/geom/benchmark_scenes.h>
#include <cs/geom/iso_surface.h>
#include <cs/io/image_writers.h>
#include <cs/render/renderer.h>

namespace {

constexpr int kSamples = 256, kSize = 1024;

struct Case {
  cs::geom::Scene dvr = cs::geom::volume_bench_scene(kSamples, true);
  cs::geom::Scene iso = cs::geom::volume_bench_scene(kSamples, false);
  vtkNew<vtkImageData> image;
};

const Case& the_case() {
  static const Case c = [] {
    Case k;
    const cs::geom::ScalarVolume& v = *k.dvr.volumes.front().volume;
    const glm::dmat4& m = v.index_to_world();
    k.image->SetDimensions(v.dims().x, v.dims().y, v.dims().z);
    k.image->SetSpacing(m[0][0], m[1][1], m[2][2]);
    k.image->SetOrigin(m[3][0], m[3][1], m[3][2]);
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfValues(static_cast<vtkIdType>(v.values().size()));
    for (std::size_t i = 0; i < v.values().size(); ++i) values->SetValue(static_cast<vtkIdType>(i), v.values()[i]);
    k.image->GetPointData()->SetScalars(values);
    return k;
  }();
  return c;
}

cs::render::RenderSettings settings(const cs::geom::Scene& scene, const char* preset) {
  cs::render::RenderSettings s;
  s.width = s.height = kSize;
  s.camera = scene.camera;
  s.shading = *cs::core::preset(preset);
  return s;
}

void ours(benchmark::State& state, bool dvr, const char* preset, const char* name) {
  const Case& c = the_case();
  static const auto gl = cs::render::make_renderer("gl");
  const cs::geom::Scene& scene = dvr ? c.dvr : c.iso;
  const cs::render::RenderSettings s = settings(scene, preset);
  for (auto _ : state) state.SetIterationTime(gl->frame_seconds(scene, s, 1, 1).front());
  state.SetLabel(gl->device());
  if (const char* dir = std::getenv("CS_BENCH_IMAGES"))
    cs::io::write_png(std::string(dir) + "/ours-" + name + ".png", kSize, kSize,
                      gl->render(scene, s).rgb);
}

// VTK with the same camera, opacity per voxel of path (the unit distance one voxel), the
// same step and colours, Phong on the gradient (VTK's only shading). `jitter`: VTK's ray
// starts jittered as ours always are (its default is off), the like-for-like row.
void vtk_gpu_mapper(benchmark::State& state, bool dvr, bool jitter) {
  const Case& c = the_case();
  const cs::geom::VolumeObject& v = c.dvr.volumes.front();
  const double voxel = v.volume->index_to_world()[0][0];
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(c.image);
  mapper->SetAutoAdjustSampleDistances(false);
  mapper->SetSampleDistance(static_cast<float>(v.step * voxel));
  mapper->SetUseJittering(jitter ? 1 : 0);
  vtkNew<vtkColorTransferFunction> colour;
  vtkNew<vtkPiecewiseFunction> opacity;
  const cs::geom::TransferFunction& tf = *v.transfer;
  for (const cs::geom::TransferPoint& p : tf.points()) {
    const double x = tf.lo() + p.at * (tf.hi() - tf.lo());
    colour->AddRGBPoint(x, p.rgb.r, p.rgb.g, p.rgb.b);
    opacity->AddPoint(x, dvr ? p.opacity : 1.0);
  }
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(voxel);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  if (!dvr) {
    mapper->SetBlendModeToIsoSurface();
    property->GetIsoSurfaceValues()->SetValue(0, 0.5);
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.16, 0.17, 0.2);
  const cs::geom::Camera& cam = c.dvr.camera;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(cam.eye.x, cam.eye.y, cam.eye.z);
  camera->SetFocalPoint(cam.target.x, cam.target.y, cam.target.z);
  camera->SetViewUp(cam.up.x, cam.up.y, cam.up.z);
  camera->SetViewAngle(cam.fov_y * 180 / 3.14159265358979323846);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(kSize, kSize);
  window->AddRenderer(renderer);
  window->Render();  // uploads the volume and compiles the shaders: not timed
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.SetLabel(std::string("vtkGPUVolumeRayCastMapper") + (jitter ? ", jittered" : ""));
  if (const char* dir = std::getenv("CS_BENCH_IMAGES")) {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    png->SetFileName((std::string(dir) + "/vtk-" + (dvr ? "dvr" : "iso") + (jitter ? "-jittered" : "") + ".png").c_str());
    png->Write();
  }
}

}  // namespace

// VTK first: its GLX context cannot be made current once our EGL one has been (Mesa).
BENCHMARK_CAPTURE(vtk_gpu_mapper, dvr_phong, true, false)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(vtk_gpu_mapper, dvr_phong_jittered, true, true)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(vtk_gpu_mapper, iso_phong, false, false)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(vtk_gpu_mapper, iso_phong_jittered, false, true)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(ours, dvr_phong, true, "phong", "dvr-phong")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(ours, dvr_cycle, true, "default", "dvr-cycle")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(ours, dvr_hatched, true, "hatched", "dvr-hatched")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(ours, iso_phong, false, "phong", "iso-phong")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(ours, iso_cycle, false, "default", "iso-cycle")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(ours, iso_hatched, false, "hatched", "iso-hatched")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
