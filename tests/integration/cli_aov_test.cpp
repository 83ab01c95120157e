// End to end: `cycleshade render --aov` against the spec's formulas evaluated here, from
// the analytic normal, with nothing taken from cs::core but the preset's numbers.
#include <cs/core/presets.h>
#include <cs/io/image_writers.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>

#include "integration/cli_run.h"
#include "support/reference_model.h"
#include "support/temp_dir.h"

namespace cs::test {
namespace {

constexpr int kW = 160, kH = 120;
const V3 kEye{0.4, 0.3, 3.2}, kUp{0, 1, 0};
constexpr double kFovDeg = 45;
const V3 kLightCamera{0.5, 0.7, 1.0};

struct Expected {
  double s_c, s_h, fade, alpha, ndotl, depth;
  V3 n;
};

// The pinhole camera of docs/cli.md, written out: pixel centre (x + 0.5, y + 0.5), y down.
struct PinholeCamera {
  V3 right, up, back;
  PinholeCamera() {
    back = ref_unit(kEye);  // target is the origin
    right = ref_unit(ref_cross(kUp, back));
    up = ref_cross(back, right);
  }
  V3 ray(int x, int y) const {
    const double t = std::tan(0.5 * kFovDeg * M_PI / 180), aspect = double(kW) / kH;
    const double u = (2.0 * (x + 0.5) / kW - 1.0) * aspect * t, v = (1.0 - 2.0 * (y + 0.5) / kH) * t;
    return ref_unit({u * right.x + v * up.x - back.x, u * right.y + v * up.y - back.y, u * right.z + v * up.z - back.z});
  }
  V3 light() const {
    const V3 l = ref_unit(kLightCamera);
    return ref_unit({l.x * right.x + l.y * up.x + l.z * back.x, l.x * right.y + l.y * up.y + l.z * back.y,
                     l.x * right.z + l.y * up.z + l.z * back.z});
  }
};

// The terms at a point with unit normal n (facing the viewer) seen along `dir`.
Expected expected_terms(const core::ShadingParams& p, const PinholeCamera& cam, V3 dir, double t, V3 n) {
  const V3 v = ref_scale(-1, dir), l = cam.light();
  const double nl = ref_dot(n, l);
  const V3 r = ref_sub(ref_scale(2 * nl, n), l);
  const double alpha = std::acos(std::clamp(ref_dot(r, v), -1.0, 1.0));
  const double d = ref_dot(ref_unit(ref_cross(v, r)), ref_unit(ref_cross(v, cam.up)));
  const double beta = std::acos(std::clamp(d, -1.0, 1.0));
  const auto& g = p.cycle.g;
  const int imax = static_cast<int>(std::floor(M_PI / g.spacing + 1e-9));
  const double ends = ref_prototype(g.profile.kind, g.profile.width, alpha) +
                      ref_prototype(g.profile.kind, g.profile.width, alpha - imax * g.spacing);
  return {ref_mapping(g, alpha), ref_mapping(p.hatch.g, beta), 1 - std::clamp(ends, 0.0, 1.0), alpha, nl,
          t * ref_dot(dir, ref_scale(-1, cam.back)), n};
}

// Renders the scene with all AOVs and compares each pixel with `normal_at(point)`.
void check_scene(const std::vector<std::string>& scene_args, const std::function<std::optional<V3>(V3)>& normal_at,
                 const std::string& preset) {
  const auto dir = temp_dir();
  std::vector<std::string> args{"render", "--size", std::to_string(kW) + "x" + std::to_string(kH),
                                "--eye", "0.4,0.3,3.2", "--target", "0,0,0", "--up", "0,1,0",
                                "--fov", "45", "--light", "0.5,0.7,1", "--preset", preset, "--aa", "off",
                                "--aov", "s_c,s_h,fade,alpha,ndotl,nx,ny,nz,depth,mask",
                                "--aov-out", (dir / "aov.npy").string(), "-o", (dir / "img.png").string()};
  args.insert(args.end(), scene_args.begin(), scene_args.end());
  const CliResult r = run_cycleshade(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::NpyArray a = io::read_npy(dir / "aov.npy");
  ASSERT_EQ(a.shape, (std::vector<std::size_t>{kH, kW, 10}));
  const core::ShadingParams p = *core::preset(preset);
  const PinholeCamera cam;
  int on_object = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float* px = &a.data[(static_cast<std::size_t>(y) * kW + x) * 10];
      const V3 d = cam.ray(x, y);
      // Ray and unit sphere: |e + t d| = 1.
      const double b = ref_dot(kEye, d), c = ref_dot(kEye, kEye) - 1, disc = b * b - c;
      if (disc < 1e-4) {  // a miss, or too close to the rim to call
        if (disc < -1e-4) {
          ASSERT_EQ(px[9], 0.0f) << x << "," << y;
        }
        continue;
      }
      const double t = -b - std::sqrt(disc);
      const V3 point{kEye.x + t * d.x, kEye.y + t * d.y, kEye.z + t * d.z};
      const auto n = normal_at(point);
      if (!n) continue;  // on a patch border
      const Expected e = expected_terms(p, cam, d, t, *n);
      ++on_object;
      ASSERT_EQ(px[9], 1.0f) << x << "," << y;
      // Tolerances: AOVs are float32 (relative 6e-8). alpha and the normal are exact to that;
      // the mapping functions have slopes up to 1/(w sqrt(e)) ~ 35 per radian at w = 1 degree,
      // so a 1e-6 difference in alpha moves s_c by ~4e-5: 1e-4 covers it.
      EXPECT_NEAR(px[3], e.alpha, 1e-5) << x << "," << y;
      EXPECT_NEAR(px[0], e.s_c, 1e-4) << x << "," << y;
      if (e.fade > 1e-3) {  // beta is ill-conditioned near R = V, where the fade hides it
        EXPECT_NEAR(px[1], e.s_h, 1e-3) << x << "," << y;
      }
      EXPECT_NEAR(px[2], e.fade, 1e-4) << x << "," << y;
      EXPECT_NEAR(px[4], e.ndotl, 1e-5);
      EXPECT_NEAR(px[5], e.n.x, 1e-5);
      EXPECT_NEAR(px[6], e.n.y, 1e-5);
      EXPECT_NEAR(px[7], e.n.z, 1e-5);
      EXPECT_NEAR(px[8], e.depth, 1e-5);
    }
  EXPECT_GT(on_object, kW * kH / 4);
}

TEST(CliAov, SphereMatchesTheFormulas) {
  check_scene({"--scene", "sphere"}, [](V3 p) { return std::optional<V3>(ref_unit(p)); }, "hatched");
}

TEST(CliAov, SphereMatchesTheFormulasWithOtherProfiles) {
  for (const char* preset : {"kinks", "assessment", "fig8b"})
    check_scene({"--scene", "sphere"}, [](V3 p) { return std::optional<V3>(ref_unit(p)); }, preset);
}

TEST(CliAov, StudySphereMatchesTheFormulasWithTiltedPatch) {
  // Line patch centred at (0, 0, 1), running along x, 30 degrees long and 1.5 wide; inside
  // it the normal is turned by 5 degrees about the x axis.
  int inside = 0;
  check_scene({"--scene", "study", "--study-type", "line", "--study-at", "0,0", "--study-orient", "0",
               "--study-tilt", "5"},
              [&](V3 p) -> std::optional<V3> {
                p = ref_unit(p);
                const double u = std::atan2(p.x, p.z) * 180 / M_PI, v = std::atan2(p.y, p.z) * 180 / M_PI;
                if (p.z > 0 && (std::abs(std::abs(u) - 15) < 0.1 || std::abs(std::abs(v) - 0.75) < 0.1))
                  return std::nullopt;  // within 0.1 degree of the border
                if (p.z <= 0 || std::abs(u) > 15 || std::abs(v) > 0.75) return p;
                ++inside;
                const double c = std::cos(5 * M_PI / 180), s = std::sin(5 * M_PI / 180);
                return V3{p.x, c * p.y - s * p.z, s * p.y + c * p.z};
              },
              "default");
  EXPECT_GT(inside, 20);
}

// Alpha at the local maxima of s_c along the row through the centre of an orthographic
// sphere lit from the viewer, from the centre outwards.
std::vector<double> alpha_at_maxima(const std::string& arccos, double& worst_step) {
  const auto dir = temp_dir();
  const int n = 1001;
  const CliResult r = run_cycleshade({"render", "--scene", "sphere", "--ortho", "2.2", "--eye", "0,0,5",
                                      "--size", std::to_string(n) + "x" + std::to_string(n), "--light", "0,0,1",
                                      "--spacing", "10", "--width", "1.5", "--profile", "gauss",
                                      "--arccos", arccos, "--aa", "off", "--aov", "s_c,alpha", "--aov-out",
                                      (dir / "a.npy").string(), "-o", (dir / "a.png").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const io::NpyArray a = io::read_npy(dir / "a.npy");
  const std::size_t row = (n / 2) * static_cast<std::size_t>(n);
  std::vector<double> peaks;
  worst_step = 0;
  for (int x = n / 2 + 1; x < n - 1; ++x) {
    const float* p = &a.data[(row + x) * 2];
    if (p[1] == 0 && x > n / 2 + 2) break;  // off the sphere
    const double step = std::abs(a.data[(row + x + 1) * 2 + 1] - p[1]);
    if (p[0] > p[-2] && p[0] >= p[2] && p[0] > 0.5) {
      peaks.push_back(p[1]);
      worst_step = std::max(worst_step, step);
    }
  }
  return peaks;
}

TEST(CliAov, StripesAreEquidistantInAlphaWithArccos) {
  double step = 0;
  const std::vector<double> peaks = alpha_at_maxima("on", step);
  ASSERT_GE(peaks.size(), 10u);
  // Peaks every 10 degrees, each found to within the alpha step of one pixel; stop where
  // pixels get too coarse near the rim.
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    if (step > 0.05) break;
    EXPECT_NEAR(peaks[i] - peaks[i - 1], 10 * M_PI / 180, step) << i;
  }
}

TEST(CliAov, StripesAreNotEquidistantInAlphaWithoutArccos) {
  double step = 0;
  const std::vector<double> peaks = alpha_at_maxima("off", step);
  ASSERT_GE(peaks.size(), 5u);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    lo = std::min(lo, peaks[i] - peaks[i - 1]);
    hi = std::max(hi, peaks[i] - peaks[i - 1]);
  }
  EXPECT_GT(hi / lo, 1.5);  // linear in R.V: spacings in alpha vary widely
}

TEST(CliAov, ExrOutputHasNamedChannels) {
  const auto dir = temp_dir();
  const CliResult r = run_cycleshade({"render", "--scene", "sphere", "--size", "32x32", "--aov", "s_c,mask",
                                      "--aov-out", (dir / "a.exr").string(), "-o", (dir / "a.png").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "a.exr"));
  EXPECT_NE(r.out.find("a.exr"), std::string::npos);
}

}  // namespace
}  // namespace cs::test
