// The GL backend against the CPU reference on the same scenes (needs an EGL context; CI
// runs it on Mesa's llvmpipe). Silhouette pixels (where the object mask differs within
// one pixel) are left out: one backend may hit where the other just misses.
#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/render/renderer.h>
#include "gl/gl_renderer.h"
#include <cs/geom/iso_surface.h>
#include <cs/geom/sphere.h>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "support/shimmer.h"
#include "support/temp_dir.h"

namespace cs::render {
namespace {

// Outliers (a difference above 0.05: a pixel whose hit or level landed elsewhere) are
// counted in bad_fraction; mean is the typical difference over the other pixels, so that a
// handful of outliers neither hides nor dominates it.
struct Stats {
  double mean = 0, max = 0, bad_fraction = 0;
  int pixels = 0;
};

// Writes a and b side by side with their difference (x10) as a PPM, for a failing test.
void write_diff(const std::filesystem::path& file, const Frame& a, const Frame& b) {
  std::ofstream out(file, std::ios::binary);
  out << "P6\n" << 3 * a.width << " " << a.height << "\n255\n";
  for (int y = 0; y < a.height; ++y)
    for (int part = 0; part < 3; ++part)
      for (int x = 0; x < a.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const std::size_t i = a.pixel(x, y) * 3 + c;
          const float v = part == 0 ? a.rgb[i] : part == 1 ? b.rgb[i] : 10 * std::abs(a.rgb[i] - b.rgb[i]);
          out.put(static_cast<char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)));
        }
}

class GlParity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { gl_ = make_renderer("gl").release(); }
  static void TearDownTestSuite() { delete gl_; }
  static Renderer* gl_;

  // Compares channel `c` (AOV index, or -1..-3 for RGB) on interior pixels; with
  // `faded_out_below`, only where the fade AOV (channel 4) reaches it.
  static Stats compare(const Frame& a, const Frame& b, int c, std::size_t mask_channel, float faded_out_below = -1) {
    Stats s;
    for (int y = 1; y + 1 < a.height; ++y)
      for (int x = 1; x + 1 < a.width; ++x) {
        bool edge = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            edge = edge || a.aov(x + dx, y + dy, mask_channel) != a.aov(x, y, mask_channel) ||
                   b.aov(x + dx, y + dy, mask_channel) != a.aov(x, y, mask_channel);
        if (edge || a.aov(x, y, 4) < faded_out_below) continue;
        const double d = c >= 0 ? std::abs(a.aov(x, y, c) - b.aov(x, y, c))
                                : std::abs(a.rgb[a.pixel(x, y) * 3 + (-c - 1)] - b.rgb[b.pixel(x, y) * 3 + (-c - 1)]);
        s.max = std::max(s.max, d), ++s.pixels;
        if (d > 0.05) {
          s.bad_fraction += 1;
        } else {
          s.mean += d;
        }
      }
    s.mean /= std::max(s.pixels - s.bad_fraction, 1.0);
    s.bad_fraction /= std::max(s.pixels, 1);
    return s;
  }

  // `facets`: flat-shaded facets, where a pixel centre on an edge may go to either facet
  // (Embree's and the rasteriser's tie-breaking differ) and so take a wholly other normal;
  // the share of such pixels and the mean grow with the number of edges on screen.
  static void check(const std::string& name, const geom::Scene& scene, RenderSettings s, bool facets = false) {
    s.aovs = {Aov::SC, Aov::SH, Aov::Mask, Aov::Alpha, Aov::Fade};
    const Frame cpu = make_renderer("cpu")->render(scene, s);
    const Frame gpu = gl_->render(scene, s);
    // Tolerances: the shaders work in float32, the CPU in double. Near perfect reflection
    // acos(R.V) in float loses up to ~3e-4 rad, and a 1-degree Gaussian has slopes up to
    // 35/rad, so single pixels may differ by a few 0.01; on average the channels agree to
    // well under 1/255, and fewer than 1% of the pixels differ by more than 0.05 (grazing
    // rays, where the float intersection lands a pixel's worth elsewhere on the surface).
    // s_h is compared where the hatching shows (fade >= 0.5): next to perfect reflection its
    // angle is ill-conditioned, and so is its anti-aliasing level.
    const Stats sc = compare(cpu, gpu, 0, 2), sh = compare(cpu, gpu, 1, 2, 0.5f);
    Stats rgb[3] = {compare(cpu, gpu, -1, 2), compare(cpu, gpu, -2, 2), compare(cpu, gpu, -3, 2)};
    const double mean = facets ? 1e-2 : 2e-3, bad = facets ? 0.02 : 0.01;
    bool ok = sc.mean < mean && sh.mean < mean && sc.bad_fraction < bad && sh.bad_fraction < bad;
    for (const Stats& r : rgb) ok = ok && r.mean < 1.0 / 255 && r.bad_fraction < bad;
    EXPECT_GT(sc.pixels, s.width * s.height / 10) << name;
    EXPECT_TRUE(ok) << name << ": s_c mean " << sc.mean << " max " << sc.max << " bad " << sc.bad_fraction
                    << "; s_h mean " << sh.mean << " bad " << sh.bad_fraction << "; rgb mean " << rgb[1].mean
                    << " bad " << rgb[1].bad_fraction;
    // The object masks agree except on the rim.
    int mask_diff = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) mask_diff += cpu.aov(x, y, 2) != gpu.aov(x, y, 2);
    EXPECT_LT(mask_diff, s.width + s.height) << name;
    if (!ok) {
      const auto file = std::filesystem::path(CS_TEST_OUTPUT_DIR) / ("gl-parity-" + name + ".ppm");
      write_diff(file, cpu, gpu);
      std::printf("cpu | gl | 10 x difference written to %s\n", file.c_str());
    }
  }

  static RenderSettings settings(const geom::Scene& scene, const std::string& preset) {
    RenderSettings s;
    s.width = 120, s.height = 90;
    s.camera = scene.camera;
    s.shading = *core::preset(preset);
    return s;
  }
};
Renderer* GlParity::gl_ = nullptr;

TEST_F(GlParity, AnalyticScenesInEveryPreset) {
  for (const std::string& scene_name : geom::builtin_scene_names())
    for (const char* preset : {"default", "hatched", "fig8d", "assessment", "kinks", "zebra", "inspect"}) {
      const geom::Scene scene = *geom::builtin_scene(scene_name);
      check(scene_name + "-" + preset, scene, settings(scene, preset));
    }
}

TEST_F(GlParity, IsophotesAndHighlightLinesAgreeWithTheCpu) {
  for (const std::string scene_name : {"torus", "sphere", "heightfield"})
    for (const core::Mode mode : {core::Mode::Isophotes, core::Mode::HighlightLines}) {
      const geom::Scene scene = *geom::builtin_scene(scene_name);
      RenderSettings s = settings(scene, "default");
      core::apply_mode(s.shading, mode);
      check(scene_name + "-" + core::to_string(s.shading.pattern), scene, s);
    }
}

TEST_F(GlParity, LookupTablesAndOrthographicCamera) {
  const geom::Scene scene = *geom::builtin_scene("torus");
  RenderSettings s = settings(scene, "fig8b");
  s.eval = core::Eval::Lut;
  check("torus-lut", scene, s);
  s.camera.projection = geom::Projection::Orthographic;
  s.camera.view_height = 3.5;
  s.eval = core::Eval::Direct;
  check("torus-ortho", scene, s);
}

TEST_F(GlParity, TessellatedMeshSmoothAndFlat) {
  geom::Scene scene;
  scene.name = "mesh";
  scene.meshes.push_back(geom::tessellate_sphere(core::Vec3{0}, 1.0, 24, 48));
  scene.camera = geom::builtin_scene("sphere")->camera;
  RenderSettings s = settings(scene, "visualization");
  s.aa = false;
  check("mesh-smooth-noaa", scene, s);
  s.aa = true;
  check("mesh-smooth", scene, s);
  s.flat_normals = true;
  check("mesh-flat", scene, s, true);
}

TEST_F(GlParity, MeshesAndAnalyticSurfacesOccludeEachOther) {
  // A tessellated sphere pushed half into the analytic one: wherever either is in front,
  // both backends must show the same one (the depths of both passes are consistent).
  geom::Scene scene = *geom::builtin_scene("sphere");
  scene.meshes.push_back(geom::tessellate_sphere(core::Vec3{0.7, 0.2, 0.4}, 0.6, 64, 128));
  check("mixed", scene, settings(scene, "fig8b"));
}

TEST_F(GlParity, LockedPatternsAgreeWithTheCpu) {
  // Lock patterns: both backends shade with the locked camera's V, up and light, and draw
  // the silhouettes where the real view grazes; analytic surfaces and meshes, perspective
  // and orthographic locks.
  geom::Scene scene = *geom::builtin_scene("sphere");
  scene.meshes.push_back(geom::tessellate_sphere(core::Vec3{0.7, 0.2, 0.4}, 0.6, 64, 128));
  RenderSettings s = settings(scene, "fig8b");
  s.shading.silhouette.enabled = true;
  s.pattern_camera = s.camera;
  s.pattern_camera->eye = {2.0, 1.0, 2.5};
  s.aa = false;
  check("locked-perspective-noaa", scene, s);
  s.aa = true;
  check("locked-perspective", scene, s);
  s.pattern_camera->projection = geom::Projection::Orthographic;
  check("locked-orthographic", scene, s);
}

TEST_F(GlParity, ObjectsOfTheirOwnColourAreTintedAlike) {
  // Two meshes, one in a file's colour (a CAD part's), one without: both backends tint
  // only the first, in Phong and in cool/warm.
  geom::Scene scene = *geom::builtin_scene("sphere");
  scene.surfaces.clear();
  scene.meshes.push_back(geom::tessellate_sphere(core::Vec3{-0.5, 0, 0}, 0.6, 48, 96));
  scene.meshes.back().colour = glm::vec3(0.9f, 0.3f, 0.1f);
  scene.meshes.push_back(geom::tessellate_sphere(core::Vec3{0.6, 0, 0}, 0.5, 48, 96));
  RenderSettings s = settings(scene, "default");
  check("tinted-phong", scene, s);
  s.shading.base = core::Base::CoolWarm;
  check("tinted-coolwarm", scene, s);
  // And the tint shows: the left sphere's centre is redder than the right one's.
  s.aovs.clear();
  const Frame f = gl_->render(scene, s);
  const std::size_t left = f.pixel(s.width / 2 - s.width / 8, s.height / 2), right = f.pixel(s.width / 2 + s.width / 8, s.height / 2);
  EXPECT_GT(f.rgb[3 * left] - f.rgb[3 * left + 2], f.rgb[3 * right] - f.rgb[3 * right + 2] + 0.1f);
}

TEST_F(GlParity, CurvesAsRibbonsAgreeWithTheCpu) {
  // A helix 4 px wide, its segments shorter than a pixel on screen, in perspective and
  // orthographically: at the pixels both backends cover fully, alpha agrees (the same
  // nearest-point, tube-ranked arithmetic, float against double).
  geom::Scene scene;
  std::vector<core::Vec3> helix;
  for (int i = 0; i <= 600; ++i) {
    const double t = 6.0 * i / 600;
    helix.push_back({0.9 * std::cos(2 * t), -1.2 + 0.4 * t, 0.9 * std::sin(2 * t)});
  }
  scene.curves.push_back(helix);
  // Reflection lines (zebra) are compared on s_c, their own argument's pattern.
  for (const auto projection : {geom::Projection::Perspective, geom::Projection::Orthographic})
  for (const bool locked : {false, true})
  for (const bool zebra : {false, true}) {
    RenderSettings s;
    s.width = 160, s.height = 120;
    s.camera.eye = {0.3, 0.4, 4.5};
    s.camera.projection = projection;
    s.shading = *core::preset("default");
    if (zebra) s.shading.pattern = core::Pattern::Zebra;
    s.curve_width_px = 4;
    s.aovs = {Aov::SC, Aov::Alpha, Aov::Mask};
    if (locked) {  // lock patterns: shaded as from another eye
      s.pattern_camera = s.camera;
      s.pattern_camera->eye = {3.0, 1.0, 2.5};
    }
    const Frame cpu = make_renderer("cpu")->render(scene, s);
    const Frame gpu = gl_->render(scene, s);
    int both = 0, only_one = 0, bad = 0;
    double sum = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const bool c = cpu.aov(x, y, 2) > 0.99f, g = gpu.aov(x, y, 2) > 0.99f;
        if (c != g) ++only_one;
        if (!c || !g) continue;
        ++both;
        const int channel = zebra ? 0 : 1;
        const double d = std::abs(cpu.aov(x, y, channel) - gpu.aov(x, y, channel));
        sum += d;
        bad += d > 0.01;
      }
    const std::string name = std::string(projection == geom::Projection::Perspective ? "perspective" : "orthographic") +
                             (locked ? ", locked" : "") + (zebra ? ", zebra" : "");
    EXPECT_GT(both, 600) << name;
    EXPECT_LT(sum / both, 2e-3) << name << ": mean alpha difference";
    EXPECT_LT(bad, both / 50) << name << ": " << bad << " of " << both;
    // The cpu's mask is 1 where a ribbon covers half a pixel, gl's alpha is the blended
    // coverage: they differ on the soft one-pixel fringe, not more.
    EXPECT_LT(only_one, both / 2) << name;
  }
}

// The distance field of the torus R = 1, r = 0.4 about z on n samples of a grid turned by
// `angle` about (1, 2, 0.5) over [-1.6, 1.6]^2 x [-0.8, 0.8] (anisotropic voxels); with
// `unit` > 0 as integers of 1/unit, as a CT scan's (codes of 16 bits on gl).
std::shared_ptr<geom::ScalarVolume> rotated_torus(double angle, const glm::ivec3& n, double unit = 0) {
  glm::dmat4 m = glm::rotate(glm::dmat4(1.0), angle, glm::normalize(glm::dvec3(1, 2, 0.5)));
  m = glm::translate(m, glm::dvec3(-1.6, -1.6, -0.8));
  m = glm::scale(m, glm::dvec3(3.2, 3.2, 1.6) / glm::dvec3(n - 1));
  std::vector<float> v;
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      for (int i = 0; i < n.x; ++i) {
        const glm::dvec3 p(m * glm::dvec4(i, j, k, 1));
        const double d = std::hypot(std::hypot(p.x, p.y) - 1.0, p.z) - 0.4;
        v.push_back(static_cast<float>(unit > 0 ? std::round(unit * d) : d));
      }
  return std::make_shared<geom::ScalarVolume>(n, std::move(v), m, "torus");
}

TEST_F(GlParity, IsosurfacesOfVolumesAgreeWithTheCpu) {
  // The same marching, bisection and gradient in float on gl (iso_volume.glsl) as in double
  // on the cpu, on a smooth and a wildly oscillating volume.
  geom::SceneOptions o;
  o.volume_samples = 48;
  for (const char* name : {"sphere-sdf", "marschner-lobb"}) {
    const geom::Scene scene = *geom::builtin_scene(name, o);
    for (const char* preset : {"default", "hatched"}) check(std::string(name) + "-" + preset, scene, settings(scene, preset), true);
  }
  // A torus' distance field on a rotated grid of anisotropic voxels: the gradient goes
  // through the inverse transpose of the index-to-world map on both.
  geom::Scene torus;
  torus.name = "rotated-torus-sdf";
  torus.surfaces.push_back(std::make_shared<geom::IsoSurface>(rotated_torus(0.6, {40, 30, 20}), 0.0));
  torus.camera = geom::framing_camera(torus.bounds(), {0.8, -1.4, 1.0}, core::radians(40));
  check("rotated-torus-sdf", torus, settings(torus, "default"), true);
}

// A torus distance field (on a rotated grid of anisotropic voxels) drawn by DVR or MIP,
// with the unit-radius sphere's upper half poking through it and a line crossing it.
geom::Scene volume_scene(geom::VolumeMode mode, bool integer_codes, geom::GradientFilter gradients) {
  auto volume = rotated_torus(0.5, {32, 24, 16}, integer_codes ? 1000 : 0);
  volume->set_gradient_filter(gradients);
  const auto [lo, hi] = volume->range();
  geom::Scene scene;
  scene.name = "torus-volume";
  // Opaque inside the torus, clear outside: a shaded shell with soft edges.
  const double unit = integer_codes ? 1000 : 1;
  const double surface = -lo / (hi - lo), fringe = (0.15 * unit - lo) / (hi - lo);
  const std::vector<geom::TransferPoint> points{
      {0, {1, 0.9, 0.6}, 0.9}, {surface, {0.9, 0.4, 0.2}, 0.3}, {fringe, {0.2, 0.3, 0.8}, 0}, {1, {0.2, 0.3, 0.8}, 0}};
  scene.volumes.push_back({volume, mode, std::make_shared<geom::TransferFunction>(points, lo, hi), 0.5, 0.002, 0.02});
  scene.surfaces.push_back(std::make_shared<geom::Sphere>(core::Vec3{0, 0, -0.5}, 0.7));
  scene.curves.push_back({{-1.8, -0.3, 0.1}, {0, 0.1, 0.3}, {1.8, 0.4, 0.0}});
  scene.camera = geom::framing_camera({{-1.4, -1.4, -0.4}, {1.4, 1.4, 0.4}}, {0.5, -1.2, 1.4}, core::radians(40));
  return scene;
}

TEST_F(GlParity, DirectVolumeRenderingAndMipAgreeWithTheCpu) {
  // The same sampling, jitter (an integer hash on both), transfer function, opacity
  // correction, gradient ramp and shading in float on gl (volume.frag) as in double on the
  // cpu; rays stop at the sphere and the line on both. Float marching lands samples about
  // 1e-5 voxels apart, so colours agree to well under 1/255 on average; at most 2% of the
  // channel values (silhouettes of the sphere and the line, where one backend's sample
  // falls on the other side) differ by more than 0.05.
  struct Case {
    const char* name;
    geom::VolumeMode mode;
    bool codes;
    geom::GradientFilter gradients;
    const char* preset;
  };
  for (const Case& c : {Case{"dvr-float-central", geom::VolumeMode::Dvr, false, geom::GradientFilter::Central, "default"},
                        Case{"dvr-codes-sobel", geom::VolumeMode::Dvr, true, geom::GradientFilter::Sobel, "hatched"},
                        Case{"dvr-codes-central-precomputed", geom::VolumeMode::Dvr, true,
                             geom::GradientFilter::CentralPrecomputed, "phong"},
                        Case{"mip-codes", geom::VolumeMode::Mip, true, geom::GradientFilter::Central, "default"}}) {
    const geom::Scene scene = volume_scene(c.mode, c.codes, c.gradients);
    RenderSettings s = settings(scene, c.preset);
    s.width = 128, s.height = 96;
    s.curve_width_px = 3;
    const Frame cpu = make_renderer("cpu")->render(scene, s);
    const Frame gpu = gl_->render(scene, s);
    double sum = 0;
    int bad = 0, changed = 0;
    for (std::size_t i = 0; i < cpu.rgb.size(); ++i) {
      const double d = std::abs(cpu.rgb[i] - gpu.rgb[i]);
      sum += d;
      bad += d > 0.05;
      changed += std::abs(cpu.rgb[i] - s.background[static_cast<int>(i % 3)]) > 0.1;
    }
    const auto n = static_cast<double>(cpu.rgb.size());
    EXPECT_GT(changed, n / 8) << c.name << ": the volume is in view";
    EXPECT_LT(sum / n, 1.0 / 255) << c.name << ": mean difference";
    EXPECT_LT(bad, n / 50) << c.name << ": " << bad << " channel values differ by more than 0.05";
    if (sum / n >= 1.0 / 255 || bad >= n / 50) {
      const auto file = std::filesystem::path(CS_TEST_OUTPUT_DIR) / ("gl-parity-" + std::string(c.name) + ".ppm");
      write_diff(file, cpu, gpu);
      std::printf("cpu | gl | 10 x difference written to %s\n", file.c_str());
    }
  }
}

TEST_F(GlParity, A512CubedSixteenBitVolumeRendersOnGl) {
  // The size the issue asks for (512^3 samples of 16 bits, as a CT scan): 256 MiB of
  // integer codes on the GPU. The sphere distance field in units of 1/1000, offset as
  // Hounsfield units are; its isosurface at the offset is the unit sphere on both backends.
  constexpr int n = 512;
  const double h = 3.0 / (n - 1);
  std::vector<float> v(static_cast<std::size_t>(n) * n * n);
  std::size_t i = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        v[i++] = static_cast<float>(std::round(1000 * (glm::length(glm::dvec3(x, y, z) * h - 1.5) - 1.0)) - 1024);
  glm::dmat4 m = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(-1.5)), glm::dvec3(h));
  auto volume = std::make_shared<geom::ScalarVolume>(glm::ivec3(n), std::move(v), m, "ct");
  ASSERT_TRUE(geom::integer_coding(*volume));
  EXPECT_EQ(geom::integer_coding(*volume)->bits, 16);
  geom::Scene scene;
  scene.name = "ct";
  scene.surfaces.push_back(std::make_shared<geom::IsoSurface>(volume, -1024.0));
  RenderSettings s;
  s.width = 48, s.height = 36;
  s.camera.eye = {0.6, -1.2, 3.2};
  s.shading = *core::preset("default");
  s.aovs = {Aov::Mask, Aov::NX, Aov::NY, Aov::NZ, Aov::SC};
  const Frame gpu = gl_->render(scene, s);
  const Frame cpu = make_renderer("cpu")->render(scene, s);
  // Interior pixels: at the rim a quad's neighbour misses and the anti-aliasing levels
  // differ (as compare() leaves out).
  int both = 0, bad = 0;
  for (int y = 1; y + 1 < s.height; ++y)
    for (int x = 1; x + 1 < s.width; ++x) {
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) inside = inside && gpu.aov(x + dx, y + dy, 0) == 1 && cpu.aov(x + dx, y + dy, 0) == 1;
      if (!inside) continue;
      ++both;
      double dot = 0;
      for (int c = 1; c <= 3; ++c) dot += gpu.aov(x, y, c) * cpu.aov(x, y, c);
      bad += dot < std::cos(0.01) || std::abs(gpu.aov(x, y, 4) - cpu.aov(x, y, 4)) > 0.05;
    }
  EXPECT_GT(both, 300);
  EXPECT_LT(bad, both / 50) << bad << " of " << both << " pixels differ";
}

TEST_F(GlParity, CurveColoursAndHalosAgreeWithTheCpu) {
  // Lines coloured along their length, crossing at depths inside and outside the halo gap,
  // with 3 px halos: the colours agree pixel by pixel, but for the soft fringes (where gl
  // blends every overlapping fragment and the cpu keeps the nearest).
  geom::Scene scene;
  scene.curves.push_back({{-1.4, 0, 1}, {0, 0.2, 1}, {1.4, 0, 1}});
  scene.curves.push_back({{0, -1.4, -1}, {0, 1.4, -1}});
  scene.curves.push_back({{0.5, -1.4, 0.98}, {0.5, 1.4, 0.98}});
  scene.curve_colours = {{{1, 0.2, 0.2}, {0.2, 1, 0.2}, {0.2, 0.2, 1}}, {{1, 1, 0}, {0, 1, 1}}, {{1, 1, 1}, {1, 0, 1}}};
  RenderSettings s;
  s.width = 160, s.height = 120;
  s.camera.projection = geom::Projection::Orthographic;
  s.camera.eye = {0, 0, 5};
  s.camera.view_height = 3;
  s.shading = *core::preset("default");
  s.curve_width_px = 4;
  s.curve_halo_px = 3;
  const Frame cpu = make_renderer("cpu")->render(scene, s);
  const Frame gpu = gl_->render(scene, s);
  int bad = 0, lit = 0;
  double sum = 0;
  for (std::size_t i = 0; i < cpu.rgb.size(); ++i) {
    const double d = std::abs(cpu.rgb[i] - gpu.rgb[i]);
    sum += d;
    bad += d > 0.05;
    lit += cpu.rgb[i] > 0.3f;
  }
  EXPECT_GT(lit, 1500);  // the lines are there
  EXPECT_LT(sum / static_cast<double>(cpu.rgb.size()), 2.0 / 255) << "mean difference";
  EXPECT_LT(bad, static_cast<int>(cpu.rgb.size()) / 40) << bad << " channel values differ by more than 0.05";
  // The far line is cut beside the near one on both (4 px off its centre: in the halo).
  const std::size_t cut = cpu.pixel(s.width / 2, s.height / 2 - 4) * 3 + 1;
  EXPECT_NEAR(cpu.rgb[cut], s.background.g, 1e-6);
  EXPECT_NEAR(gpu.rgb[cut], s.background.g, 1e-3);
}

TEST_F(GlParity, SupersamplingAveragesLikeTheCpu) {
  const geom::Scene scene = *geom::builtin_scene("sphere");
  RenderSettings s = settings(scene, "default");
  s.spp = 4;
  check("sphere-spp4", scene, s);
}

TEST_F(GlParity, AntialiasingRemovesShimmerAndSparesCloseViews) { test::check_antialiasing(*gl_); }

TEST_F(GlParity, FilteredPatternsMatchTheCpu) {
  const geom::Scene scene = *geom::builtin_scene("heightfield");
  RenderSettings s = test::distant_heightfield();
  s.aovs.clear();
  check("heightfield-aa", scene, s);
}

TEST(GlBackend, ReportsItsRendererAndRejectsUnknownSurfaces) {
  auto gl = make_renderer("gl");
  EXPECT_EQ(gl->backend(), "gl");
  EXPECT_FALSE(gl->device().empty());
  geom::Scene scene;
  scene.name = "custom";
  scene.surfaces.push_back(std::make_shared<geom::HeightField>(
      [](double, double) { return geom::HeightSample{}; }, -1, 1, -1, 1, -0.1, 0.1, 0.0));
  RenderSettings s;
  s.width = s.height = 8;
  try {
    (void)gl->render(scene, s);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot draw scene 'custom'"), std::string::npos) << e.what();
  }
}

TEST(GlBackend, KeptScenesDrawTheirOwnGeometryUntilReplaced) {
  // The viewer keeps its model on the GPU between frames: a kept scene must render as a
  // fresh upload does, frame after frame, and keeping another must drop the first's buffers.
  gl::GlRenderer gl;  // one context at a time, as the parity tests share theirs
  geom::Scene a, b;
  a.meshes.push_back(geom::tessellate_sphere(core::Vec3{-0.4, 0, 0}, 0.6, 24, 48));
  b.meshes.push_back(geom::tessellate_sphere(core::Vec3{0.5, 0.2, 0}, 0.4, 24, 48));
  a.camera = b.camera = geom::builtin_scene("sphere")->camera;
  RenderSettings s;
  s.width = 64, s.height = 48;
  s.camera = a.camera;
  const Frame fresh_a = gl.render(a, s), fresh_b = gl.render(b, s);
  ASSERT_NE(fresh_a.rgb, fresh_b.rgb);
  gl.keep_uploaded(&a);
  EXPECT_EQ(gl.render(a, s).rgb, fresh_a.rgb);
  s.shading.cycle.g.spacing *= 0.5;  // new shading, same kept geometry
  const Frame narrower = gl.render(a, s);
  EXPECT_NE(narrower.rgb, fresh_a.rgb);
  s.shading.cycle.g.spacing *= 2;
  EXPECT_EQ(gl.render(b, s).rgb, fresh_b.rgb);  // not the kept scene: its own upload
  gl.keep_uploaded(&b);
  EXPECT_EQ(gl.render(b, s).rgb, fresh_b.rgb);
  gl.keep_uploaded(nullptr);
  EXPECT_EQ(gl.render(a, s).rgb, fresh_a.rgb);
  s.shading.cycle.g.spacing *= 0.5;
  EXPECT_EQ(gl.render(a, s).rgb, narrower.rgb);
}

}  // namespace
}  // namespace cs::render
