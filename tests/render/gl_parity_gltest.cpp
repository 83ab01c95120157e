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

// Two backends "agree" on a value within kAgree: the shaders work in float32, the cpu in
// double; near perfect reflection the float R.V's rounding moves acos(R.V) by up to ~3e-4 rad, and a 1-degree
// Gaussian has slopes up to 35/rad, so a pixel may differ by ~0.01; 0.05 leaves a margin.
constexpr double kAgree = 0.05;

// The comparison of one channel over the pixels on the object in both frames, away from
// its silhouette. Pixels that differ by more than kAgree are counted by their cause; the
// pixels of a stated cause are left out of the mean (they may differ by anything).
struct Stats {
  double mean = 0, max = 0;  // over the compared pixels outside the stated causes
  int pixels = 0;             // compared (on the object in both frames, not at the rim)
  int at_facet_edges = 0;     // differ, at a facet edge (see PixelCauses)
  int at_creases = 0;         // differ, where two surfaces meet (see PixelCauses)
  int grazing = 0;            // differ, where N.V < kGrazing
  int unexplained = 0;        // differ, for no stated cause
  int worst_x = -1, worst_y = -1;  // of the unexplained (or of max)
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

// Colour differences over the pixels that show something (differ from the background by
// more than 1/255 in some channel) in either frame: the object, volume or line, whichever
// backend draws it; the background, equal on both, would dilute the mean.
struct Overlap {
  double sum = 0;  // of |cpu - gl| over those pixels' channels
  int bad = 0;     // channel values of those pixels that differ by more than 0.05
  int pixels = 0;
};
Overlap overlap_stats(const Frame& cpu, const Frame& gpu, const core::Rgb& background) {
  Overlap o;
  for (std::size_t p = 0; p < cpu.rgb.size() / 3; ++p) {
    bool shows = false;
    for (int c = 0; c < 3; ++c)
      shows = shows || std::abs(cpu.rgb[3 * p + c] - background[c]) > 1.0 / 255 ||
              std::abs(gpu.rgb[3 * p + c] - background[c]) > 1.0 / 255;
    if (!shows) continue;
    ++o.pixels;
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(cpu.rgb[3 * p + c] - gpu.rgb[3 * p + c]);
      o.sum += d;
      o.bad += d > 0.05;
    }
  }
  return o;
}

class GlParity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { gl_ = make_renderer("gl").release(); }
  static void TearDownTestSuite() { delete gl_; }
  static Renderer* gl_;

  // The channels check() asks for.
  static constexpr std::size_t kSc = 0, kSh = 1, kMask = 2, kFade = 4, kNx = 5;

  static bool on_object(const Frame& f, int x, int y, std::size_t mask_channel) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (f.aov(x + dx, y + dy, mask_channel) != 1.0f) return false;
    return true;
  }
  static core::Vec3 normal(const Frame& f, int x, int y) {
    return {f.aov(x, y, kNx), f.aov(x, y, kNx + 1), f.aov(x, y, kNx + 2)};
  }

  // Why a pixel's values may differ between the backends, from the normal AOVs and camera.
  struct PixelCauses {
    // `facets`: flat-shaded facets, where a pixel centre on an edge between two facets may go
    // to either (Embree's and the rasteriser's tie-breaking differ) and so take the other
    // facet's normal, and where the anti-aliasing level (taken from the quad's neighbours)
    // straddles such a pixel: a pixel in whose 3x3 neighbourhood the two frames' normals
    // differ by more than kFacetAngle (they hit different facets there).
    bool facet_edge = false;
    // Where two surfaces cross or meet (a mesh pushed into an analytic sphere): which one a
    // pixel centre hits is a tie of two depths there, so it may take the other surface's
    // normal; a pixel whose 3x3 neighbourhood, in either frame, holds a normal more than
    // kCreaseAngle from its own. Only in scenes where two surfaces meet (the callers say so):
    // a wildly curved single surface (Marschner-Lobb) turns that far from pixel to pixel.
    bool crease = false;
    // N.V below kGrazing at the pixel or a neighbour (cpu normals, the camera's ray through
    // the pixel centre): there a pixel's worth of float error in the hit moves it far across
    // the pattern, and a sub-sample (spp > 1) sees the neighbours' normals.
    bool grazing = false;
  };
  static constexpr double kCreaseAngle = 0.2;  // rad
  static constexpr double kFacetAngle = 2e-3;  // rad: far above float noise (1e-6), below 1/4 of
                                               // the meshes' smallest facet angles (see callers)
  static constexpr double kGrazing = 0.1;

  // `facets`: flat facets, `creases`: a scene where two surfaces meet (see PixelCauses).
  static PixelCauses causes(const Frame& a, const Frame& b, const RenderSettings& s, int x, int y, bool facets,
                            bool creases) {
    PixelCauses c;
    const core::Vec3 n = normal(a, x, y);
    const geom::Ray ray = geom::primary_ray(s.camera, geom::camera_frame(s.camera), s.width, s.height, x + 0.5, y + 0.5);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const core::Vec3 na = normal(a, x + dx, y + dy), nb = normal(b, x + dx, y + dy);
        // A facet edge: here or at a neighbour (whose differences set the level) the two
        // backends hit different facets.
        if (facets) c.facet_edge = c.facet_edge || glm::dot(na, nb) < std::cos(kFacetAngle);
        if (creases)
          c.crease = c.crease || glm::dot(n, na) < std::cos(kCreaseAngle) || glm::dot(n, nb) < std::cos(kCreaseAngle);
        c.grazing = c.grazing || std::abs(glm::dot(na, ray.direction)) < kGrazing;
      }
    c.crease = c.crease && !c.facet_edge;
    return c;
  }

  // Compares channel `c` (AOV index, or -1..-3 for RGB) on the pixels that are on the object
  // in both frames, with their 8 neighbours (the silhouette left out); with
  // `faded_out_below`, only where the fade AOV reaches it.
  static Stats compare(const Frame& a, const Frame& b, const RenderSettings& s, int c, bool facets, bool creases,
                       float faded_out_below = -1) {
    Stats st;
    int n = 0;
    for (int y = 1; y + 1 < a.height; ++y)
      for (int x = 1; x + 1 < a.width; ++x) {
        if (!on_object(a, x, y, kMask) || !on_object(b, x, y, kMask) || a.aov(x, y, kFade) < faded_out_below) continue;
        ++st.pixels;
        const double d = c >= 0 ? std::abs(a.aov(x, y, c) - b.aov(x, y, c))
                                : std::abs(a.rgb[a.pixel(x, y) * 3 + (-c - 1)] - b.rgb[b.pixel(x, y) * 3 + (-c - 1)]);
        const PixelCauses why = causes(a, b, s, x, y, facets, creases);
        if (why.facet_edge || why.grazing || why.crease) {
          if (d > kAgree) ++(why.facet_edge ? st.at_facet_edges : why.crease ? st.at_creases : st.grazing);
          continue;
        }
        if (d > kAgree) ++st.unexplained;
        if (d > st.max) st.max = d, st.worst_x = x, st.worst_y = y;
        st.mean += d, ++n;
      }
    st.mean /= std::max(n, 1);
    // The causes leave out the few pixels they name: most pixels must be compared in full.
    EXPECT_GE(2 * n, st.pixels) << "the stated causes left out " << st.pixels - n << " of " << st.pixels;
    return st;
  }

  // `facets`: flat-shaded facets (see PixelCauses). `min_share`: the least share of the image
  // the object covers (away from its rim) in both frames, so that the statistics are the
  // object's. `grazing_share`: the most pixels (a share of the compared ones) that may
  // differ at grazing view.
  static void check(const std::string& name, const geom::Scene& scene, RenderSettings s, bool facets = false,
                    double min_share = 0.25, double grazing_share = 0.0, double crease_share = 0.0,
                    double hatch_level_share = 0.0, double mean_bound = 2e-4) {
    s.aovs = {Aov::SC, Aov::SH, Aov::Mask, Aov::Alpha, Aov::Fade, Aov::NX, Aov::NY, Aov::NZ};
    const Frame cpu = make_renderer("cpu")->render(scene, s);
    const Frame gpu = gl_->render(scene, s);
    // Asked for no AOVs the gl backend draws with another program (glsl/shader_variant.h):
    // its colour is the one users see, compared here on the same pixels.
    RenderSettings colour_only = s;
    colour_only.aovs.clear();
    Frame plain = gpu;
    plain.rgb = gl_->render(scene, colour_only).rgb;
    // s_h is compared where the hatching shows (fade >= 0.5): next to perfect reflection its
    // angle is ill-conditioned, and so is its anti-aliasing level.
    const bool creases = crease_share > 0;
    const Stats sc = compare(cpu, gpu, s, static_cast<int>(kSc), facets, creases),
                sh = compare(cpu, gpu, s, static_cast<int>(kSh), facets, creases, 0.5f);
    const Stats rgb[3] = {compare(cpu, gpu, s, -1, facets, creases), compare(cpu, gpu, s, -2, facets, creases),
                          compare(cpu, gpu, s, -3, facets, creases)};
    const Stats plain_rgb[3] = {compare(cpu, plain, s, -1, facets, creases), compare(cpu, plain, s, -2, facets, creases),
                                compare(cpu, plain, s, -3, facets, creases)};
    // Means over the pixels outside the stated causes: float against double; measured at
    // most 3.3e-5 (s_h, mesh-flat) on every channel of the scenes that pass, so 2e-4 by
    // default (`mean_bound`: see the callers that change it).
    const double mean = mean_bound;
    // Facet edges: measured 34 of 3931 compared pixels (0.9%) on mesh-flat's s_c; the share
    // is that of the pixels along the 24 x 48 facets' edges whose hit the backends break
    // differently, so at most 2%. Grazing view: no pixel measured (0).
    const double facet_edge_share = 0.02;
    const double share = static_cast<double>(sc.pixels) / (s.width * s.height);
    std::printf("%-28s share %.3f | s_c mean %.2e max %.3f edges %d creases %d grazing %d unexplained %d | s_h mean "
                "%.2e edges %d creases %d grazing %d unexplained %d | g mean %.2e edges %d creases %d grazing %d "
                "unexplained %d\n",
                name.c_str(), share, sc.mean, sc.max, sc.at_facet_edges, sc.at_creases, sc.grazing, sc.unexplained,
                sh.mean, sh.at_facet_edges, sh.at_creases, sh.grazing, sh.unexplained, rgb[1].mean,
                rgb[1].at_facet_edges, rgb[1].at_creases, rgb[1].grazing, rgb[1].unexplained);
    bool ok = true;
    for (const Stats* t : {&sc, &sh, &rgb[0], &rgb[1], &rgb[2], &plain_rgb[0], &plain_rgb[1], &plain_rgb[2]}) {
      // `hatch_level_share`: s_h pixels with anti-aliasing on whose level differs (see callers).
      const double allowed = t == &sh ? hatch_level_share * t->pixels : 0.0;
      ok = ok && t->unexplained <= allowed && t->grazing <= grazing_share * t->pixels && t->mean < mean;
      ok = ok && t->at_creases <= crease_share * t->pixels;
      ok = ok && t->at_facet_edges <= (facets ? facet_edge_share * t->pixels : 0.0);
    }
    EXPECT_GT(share, min_share) << name << ": the object covers too little of the image to judge";
    EXPECT_TRUE(ok) << name << ": s_c mean " << sc.mean << " max " << sc.max << " at " << sc.worst_x << ","
                    << sc.worst_y << " unexplained " << sc.unexplained << " grazing " << sc.grazing << "; s_h mean "
                    << sh.mean << " max " << sh.max << " at " << sh.worst_x << "," << sh.worst_y << " unexplained " << sh.unexplained << " grazing " << sh.grazing << "; rgb mean "
                    << rgb[1].mean << " max " << rgb[1].max << " at " << rgb[1].worst_x << "," << rgb[1].worst_y
                    << " unexplained " << rgb[1].unexplained << " grazing " << rgb[1].grazing << "; without AOVs rgb mean "
                    << plain_rgb[1].mean << " max " << plain_rgb[1].max << " unexplained " << plain_rgb[1].unexplained
                    << " of " << sc.pixels;
    // The object masks agree except on the rim.
    int mask_diff = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) mask_diff += cpu.aov(x, y, kMask) != gpu.aov(x, y, kMask);
    EXPECT_LT(mask_diff, s.width + s.height) << name;
    if (!ok) {
      const auto file = std::filesystem::path(CS_TEST_OUTPUT_DIR) / ("gl-parity-" + name + ".ppm");
      write_diff(file, cpu, gpu);
      write_diff(std::filesystem::path(CS_TEST_OUTPUT_DIR) / ("gl-parity-" + name + "-without-aovs.ppm"), cpu, plain);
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

// Each preset is its own program variant (pattern, base, highlights, silhouettes, ...), with
// anti-aliasing and without (another variant each).
TEST_F(GlParity, EveryPresetWithAndWithoutAntialiasing) {
  const geom::Scene scene = *geom::builtin_scene("torus");
  for (const std::string& preset : core::preset_names())
    for (const bool aa : {false, true}) {
      RenderSettings s = settings(scene, preset);
      s.aa = aa;
      // inspect's hat stripes (1 degree wide) are as steep (57/rad) at every pixel as a
      // Gaussian is on its flanks only, and unfiltered they stay that narrow: float's error in
      // the angles (~6e-6 rad on average) moves them by 3.5e-4 on average (measured: 3.8e-4
      // s_c, 4.1e-4 s_h), so 1e-3 there. Filtered, they widen: the default bound.
      const double mean_bound = preset == "inspect" && !aa ? 1e-3 : 2e-4;
      check("torus-" + preset + (aa ? "-aa" : "-no-aa"), scene, s, false, 0.25, 0.0, 0.0, 0.0, mean_bound);
    }
}

// The profile kinds are compiled in (each its own variant), summed directly or looked up.
TEST_F(GlParity, EveryProfileSummedAndLookedUp) {
  const geom::Scene scene = *geom::builtin_scene("torus");
  for (const core::ProfileKind kind :
       {core::ProfileKind::Hat, core::ProfileKind::Box, core::ProfileKind::Gauss, core::ProfileKind::Ramp})
    for (const core::Eval eval : {core::Eval::Direct, core::Eval::Lut}) {
      RenderSettings s = settings(scene, "hatched");
      s.shading.cycle.g.profile.kind = s.shading.hatch.g.profile.kind = kind;
      s.eval = eval;
      check("torus-hatched-" + std::string(core::to_string(kind)) + (eval == core::Eval::Lut ? "-lut" : "-direct"),
            scene, s);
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
  check("torus-ortho", scene, s, false, 0.2);  // view_height 3.5 frames it small: 22.6% measured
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
  // The hatching's level on a mesh: gl takes the rate of its argument from the 2x2 quad's
  // float differences of interpolated normals, where the argument turns slowly a few ulps
  // move the level; measured 1 s_h pixel of 3972 by 0.057 (its colour agrees to 0.005).
  check("mesh-smooth", scene, s, false, 0.25, 0.0, 0.0, 0.001);
  s.flat_normals = true;
  check("mesh-flat", scene, s, true);
}

TEST_F(GlParity, MeshesAndAnalyticSurfacesOccludeEachOther) {
  // A tessellated sphere pushed half into the analytic one: wherever either is in front,
  // both backends must show the same one (the depths of both passes are consistent).
  geom::Scene scene = *geom::builtin_scene("sphere");
  scene.meshes.push_back(geom::tessellate_sphere(core::Vec3{0.7, 0.2, 0.4}, 0.6, 64, 128));
  // Creases: the pixels along the curve where the spheres cross (measured 24 of 4718, 0.5%).
  check("mixed", scene, settings(scene, "fig8b"), false, 0.25, 0.0, 0.01);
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
  // Creases: where the spheres cross, as in MeshesAndAnalyticSurfacesOccludeEachOther.
  check("locked-perspective-noaa", scene, s, false, 0.25, 0.0, 0.01);
  s.aa = true;
  check("locked-perspective", scene, s, false, 0.25, 0.0, 0.01);
  s.pattern_camera->projection = geom::Projection::Orthographic;
  check("locked-orthographic", scene, s, false, 0.25, 0.0, 0.01);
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
  check("tinted-phong", scene, s, false, 0.18);  // two small spheres: 20.1% measured
  s.shading.base = core::Base::CoolWarm;
  check("tinted-coolwarm", scene, s, false, 0.18);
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
    // Small in their frames: 9.6% (sphere-sdf) and 17.0% (marschner-lobb) measured.
    for (const char* preset : {"default", "hatched"})
      check(std::string(name) + "-" + preset, scene, settings(scene, preset), false,
            std::string(name) == "sphere-sdf" ? 0.08 : 0.15);
  }
  // A torus' distance field on a rotated grid of anisotropic voxels: the gradient goes
  // through the inverse transpose of the index-to-world map on both.
  geom::Scene torus;
  torus.name = "rotated-torus-sdf";
  torus.surfaces.push_back(std::make_shared<geom::IsoSurface>(rotated_torus(0.6, {40, 30, 20}), 0.0));
  torus.camera = geom::framing_camera(torus.bounds(), {0.8, -1.4, 1.0}, core::radians(40));
  check("rotated-torus-sdf", torus, settings(torus, "default"), false, 0.05);  // 6.7% measured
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
    // Over the pixels that show something: measured mean at most 5.0e-4 (mip-codes) and at
    // most 0.25% of the channel values above 0.05 (mip-codes 65 of 26169, dvr-float-central
    // 33 of 13830): the silhouettes of the sphere and the line, where one backend's sample
    // falls on the other side. Bounds twice that.
    constexpr double kDvrMean = 1e-3, kDvrBad = 0.005;
    const Overlap o = overlap_stats(cpu, gpu, s.background);
    const double n = 3.0 * o.pixels;
    std::printf("%-30s on the objects %d of %d pixels, mean %.2e, %d values differ > 0.05\n", c.name, o.pixels,
                s.width * s.height, o.sum / n, o.bad);
    EXPECT_GT(o.pixels, s.width * s.height / 4) << c.name << ": the volume is in view";  // 37% and more measured
    EXPECT_LT(o.sum / n, kDvrMean) << c.name << ": mean difference";
    EXPECT_LT(o.bad, kDvrBad * n) << c.name << ": " << o.bad << " channel values differ by more than 0.05";
    if (o.sum / n >= kDvrMean || o.bad >= kDvrBad * n) {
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
  // (each axis's squares taken once: the 134M samples were half of this test's time under
  // the sanitizers, where test code is not optimised)
  std::vector<double> square(n);
  for (int k = 0; k < n; ++k) square[static_cast<std::size_t>(k)] = (k * h - 1.5) * (k * h - 1.5);
  std::vector<float> v(static_cast<std::size_t>(n) * n * n);
  float* out = v.data();
  const double* sq = square.data();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) *out++ = static_cast<float>(std::round(1000 * (std::sqrt(sq[x] + sq[y] + sq[z]) - 1.0)) - 1024);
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
  int lit = 0;
  for (std::size_t i = 0; i < cpu.rgb.size(); ++i) lit += cpu.rgb[i] > 0.3f;
  EXPECT_GT(lit, 1500);  // the lines are there
  // Over the pixels the lines touch on either backend: measured mean 7.3e-4 and 12 of 4320
  // channel values (0.28%) above 0.05, on the soft fringes where gl blends every
  // overlapping fragment and the cpu keeps the nearest. Bounds twice that.
  constexpr double kCurveMean = 1.5e-3, kCurveBad = 0.006;
  const Overlap o = overlap_stats(cpu, gpu, s.background);
  const double n = 3.0 * o.pixels;
  std::printf("curve colours: on the lines %d pixels, mean %.2e, %d values differ > 0.05\n", o.pixels, o.sum / n, o.bad);
  EXPECT_LT(o.sum / n, kCurveMean) << "mean difference";
  EXPECT_LT(o.bad, kCurveBad * n) << o.bad << " channel values differ by more than 0.05";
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
  check("heightfield-aa", scene, s, false, 0.18);  // the distant view: 21.1% measured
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
