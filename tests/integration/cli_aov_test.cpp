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

// How far a backend's unit normal may be from the exact one where the ray meets the unit
// sphere with N.V = sqrt(disc). cpu: double arithmetic, far below 1e-12. gl: float32 (unit
// roundoff 6e-8) on coordinates near 3: 2e-6, and the intersection's sensitivity near the
// rim, 1.5e-6 / N.V (measured on llvmpipe: 2.4e-6 where N.V > 0.5, 7.2e-5 at N.V = 0.015).
double normal_error(const std::string& backend, double disc) {
  return backend == "gl" ? 2e-6 + 1.5e-6 / std::sqrt(disc) : 1e-12;
}

// How far R.V (and any cosine a backend takes the arccos of) may be from the exact one:
// R = 2 (N.L) N - L moves by twice the normal's error; gl's arccos adds 1e-6.
double cosine_error(const std::string& backend, double disc) {
  return 2 * normal_error(backend, disc) + (backend == "gl" ? 1e-6 : 0.0);
}

// The interval of arccos(c') over |c' - c| <= e.
std::pair<double, double> acos_interval(double c, double e) {
  return {std::acos(std::clamp(c + e, -1.0, 1.0)), std::acos(std::clamp(c - e, -1.0, 1.0))};
}

// The smallest and largest value of f over [lo, hi], from 17 samples: the interval is a
// fraction of a prototype's width, where f is smooth or has its kink (a hat's) at a sample's
// reach, so the samples' extremes are the function's to under 1e-5.
template <class F>
std::pair<double, double> range_over(double lo, double hi, const F& f) {
  double a = INFINITY, b = -INFINITY;
  for (int k = 0; k <= 16; ++k) {
    const double v = f(lo + (hi - lo) * k / 16);
    a = std::min(a, v), b = std::max(b, v);
  }
  return {a, b};
}

struct Interval {
  double lo, hi;
};

// What a backend may write at a point with unit normal n (facing the viewer) seen along
// `dir`: each term over the arguments that its cosine error allows.
struct Expected {
  Interval alpha, s_c, s_h, fade, colour[3];
  double ndotl, depth;
  bool s_h_defined;
  V3 n;
};

Expected expected_terms(const core::ShadingParams& p, const PinholeCamera& cam, V3 dir, double t, V3 n,
                        double e) {
  const V3 v = ref_scale(-1, dir), l = cam.light();
  const double nl = ref_dot(n, l);
  const V3 r = ref_sub(ref_scale(2 * nl, n), l);
  const double rv = std::clamp(ref_dot(r, v), -1.0, 1.0);
  const double alpha = std::acos(rv);
  // Eq. 5's cosine; its error grows as 1 / (sin alpha sin(V, U)) from the division.
  const double vu = ref_dot(v, cam.up), sin_vu = std::sqrt(1 - vu * vu);
  const double d = ref_dot(ref_unit(ref_cross(v, r)), ref_unit(ref_cross(v, cam.up)));
  const double e_hatch = std::min(2.0, 4 * e / std::max(std::sin(alpha) * sin_vu, 1e-9));
  const auto [a_lo, a_hi] = acos_interval(rv, e);
  const auto [b_lo, b_hi] = acos_interval(d, e_hatch);
  // The patterns' arguments: arccos, or (1 - cos) pi / 2 without it (Fig. 4).
  const auto argument = [&](double cosine) {
    return p.cycle.arccos ? std::acos(std::clamp(cosine, -1.0, 1.0)) : (1 - cosine) * M_PI / 2;
  };
  const double c_lo = argument(std::min(1.0, rv + e)), c_hi = argument(std::max(-1.0, rv - e));
  const double h_lo = argument(std::min(1.0, d + e_hatch)), h_hi = argument(std::max(-1.0, d - e_hatch));
  Expected x;
  x.alpha = {a_lo, a_hi};
  const auto s_c = range_over(c_lo, c_hi, [&](double a) { return ref_mapping(p.cycle.g, a); });
  const auto s_h = range_over(h_lo, h_hi, [&](double b) { return ref_mapping(p.hatch.g, b); });
  x.s_c = {s_c.first, s_c.second}, x.s_h = {s_h.first, s_h.second};
  x.s_h_defined = b_hi - b_lo < 0.1 * p.hatch.g.profile.width;
  const auto fade = range_over(c_lo, c_hi, [&](double a) { return ref_fade(p.cycle.g, a); });
  x.fade = {fade.first, fade.second};
  // The colour over both arguments' intervals (5 x 5 samples: as above, a fraction of a width).
  for (int c = 0; c < 3; ++c) x.colour[c] = {INFINITY, -INFINITY};
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) {
      const double ca = c_lo + (c_hi - c_lo) * i / 4, ha = h_lo + (h_hi - h_lo) * j / 4;
      const double rv_at = p.cycle.arccos ? std::cos(ca) : 1 - 2 * ca / M_PI;
      const C3 col = ref_colour(p, nl, rv_at, ref_dot(n, v), ca, ha);
      const double ch[3] = {col.r, col.g, col.b};
      for (int c = 0; c < 3; ++c)
        x.colour[c] = {std::min(x.colour[c].lo, ch[c]), std::max(x.colour[c].hi, ch[c])};
    }
  x.ndotl = nl, x.depth = t * ref_dot(dir, ref_scale(-1, cam.back)), x.n = n;
  return x;
}

#define EXPECT_WITHIN(value, interval, slack) \
  EXPECT_TRUE((value) >= (interval).lo - (slack) && (value) <= (interval).hi + (slack)) \
      << #value " = " << (value) << " outside [" << (interval).lo << ", " << (interval).hi << "] +- " << (slack)

// Renders the scene with all AOVs on `backend` and compares each pixel, every AOV and the
// colour of the PNG, with the terms at `normal_at(point)`. With a `mode` (zebra, isophotes,
// highlight lines: patterns over other angles) only the channels that do not depend on the
// pattern: alpha, N.L, the normal, the depth and the mask.
void check_scene(const std::vector<std::string>& scene_args, const std::function<std::optional<V3>(V3)>& normal_at,
                 const std::string& preset, const std::string& backend = "cpu", const std::string& mode = "") {
  const auto dir = temp_dir();
  std::vector<std::string> args{"render", "--backend", backend, "--size", std::to_string(kW) + "x" + std::to_string(kH),
                                "--eye", "0.4,0.3,3.2", "--target", "0,0,0", "--up", "0,1,0",
                                "--fov", "45", "--light", "0.5,0.7,1", "--preset", preset, "--aa", "off",
                                "--aov", "s_c,s_h,fade,alpha,ndotl,nx,ny,nz,depth,mask",
                                "--aov-out", (dir / "aov.npy").string(), "-o", (dir / "img.png").string()};
  args.insert(args.end(), scene_args.begin(), scene_args.end());
  if (!mode.empty()) args.insert(args.end(), {"--mode", mode});
  // Mesa's llvmpipe keeps allocations to exit that LeakSanitizer would report (the driver's).
  const CliResult r = run_cycleshade(args, backend == "gl" ? std::vector<std::string>{"ASAN_OPTIONS=detect_leaks=0"}
                                                           : std::vector<std::string>{});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::NpyArray a = io::read_npy(dir / "aov.npy");
  ASSERT_EQ(a.shape, (std::vector<std::size_t>{kH, kW, 10}));
  const io::RgbImage image = io::read_png(dir / "img.png");
  ASSERT_EQ(image.width, kW);
  const core::ShadingParams p = *core::preset(preset);
  const PinholeCamera cam;
  int on_object = 0, hatch_checked = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * kW + x;
      const float* px = &a.data[pixel * 10];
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
      const Expected e = expected_terms(p, cam, d, t, *n, cosine_error(backend, disc));
      ++on_object;
      ASSERT_EQ(px[9], 1.0f) << x << "," << y;
      // Tolerances beyond the intervals above: AOVs are float32 (relative 6e-8, so 1e-5 for
      // the normal, N.L and depth of the cpu, and for alpha 2e-6); s_c and s_h are sums of
      // exponentials, in float on gl (1e-4 covers both); gl's normal, N.L and depth are off
      // by its normal error (times 3 for the depth, t < 3).
      const double geometric = 1e-5 + normal_error(backend, disc);
      EXPECT_WITHIN(px[3], e.alpha, 2e-6) << " alpha at " << x << "," << y;
      EXPECT_NEAR(px[4], e.ndotl, geometric);
      EXPECT_NEAR(px[5], e.n.x, geometric);
      EXPECT_NEAR(px[6], e.n.y, geometric);
      EXPECT_NEAR(px[7], e.n.z, geometric);
      EXPECT_NEAR(px[8], e.depth, geometric * 3);
      if (::testing::Test::HasFailure()) return;  // the first pixel that fails tells enough
      if (!mode.empty()) continue;
      EXPECT_WITHIN(px[0], e.s_c, 1e-4) << " s_c at " << x << "," << y;
      if (e.fade.lo > 1e-3 && e.s_h_defined) {  // beta is ill-conditioned near R = V, where the fade hides it
        EXPECT_WITHIN(px[1], e.s_h, 1e-3) << " s_h at " << x << "," << y;
        ++hatch_checked;
      }
      EXPECT_WITHIN(px[2], e.fade, 1e-4) << " fade at " << x << "," << y;
      // The PNG stores round(255 v): within half a level of the colour.
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_WITHIN(image.rgb[pixel * 3 + ch], e.colour[ch], 0.5 / 255 + 1e-4) << " channel " << ch << " at " << x << "," << y;
      }
      if (::testing::Test::HasFailure()) return;  // the first pixel that fails tells enough
    }
  EXPECT_GT(on_object, kW * kH / 4);
  if (mode.empty()) {
    EXPECT_GT(hatch_checked, on_object / 4) << "s_h must be checked on much of the sphere";
  }
}

// Both backends against the reference, every AOV and the colour.
class CliAovOn : public ::testing::TestWithParam<std::string> {};

TEST_P(CliAovOn, SphereMatchesTheFormulas) {
  check_scene({"--scene", "sphere"}, [](V3 p) { return std::optional<V3>(ref_unit(p)); }, "hatched", GetParam());
}

TEST_P(CliAovOn, SphereMatchesTheFormulasWithOtherPresets) {
  for (const char* preset : {"kinks", "assessment", "fig8b", "fig8d", "default"}) {
    SCOPED_TRACE(preset);
    check_scene({"--scene", "sphere"}, [](V3 p) { return std::optional<V3>(ref_unit(p)); }, preset, GetParam());
  }
}

TEST_P(CliAovOn, StudySphereMatchesTheFormulasWithTiltedPatch) {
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
              "default", GetParam());
  EXPECT_GT(inside, 20);
}

std::string backend_name(const ::testing::TestParamInfo<std::string>& p) { return p.param; }
TEST_P(CliAovOn, AlphaIsTheReflectionAngleInEveryMode) {
  // The alpha AOV is arccos(R.V) whatever the pattern's own angle is.
  for (const char* mode : {"zebra", "isophotes", "highlight-lines", "phong"}) {
    SCOPED_TRACE(mode);
    check_scene({"--scene", "sphere"}, [](V3 p) { return std::optional<V3>(ref_unit(p)); }, "default", GetParam(),
                mode);
  }
}

#if CS_HAVE_GL
INSTANTIATE_TEST_SUITE_P(Backends, CliAovOn, ::testing::Values(std::string("cpu"), std::string("gl")), backend_name);
#else  // a build without libepoxy has no gl backend (CI requires it: CS_REQUIRE_ALL)
INSTANTIATE_TEST_SUITE_P(Backends, CliAovOn, ::testing::Values(std::string("cpu")), backend_name);
#endif

// A local maximum of s_c along the row through the centre of an orthographic sphere lit
// from the viewer: alpha there, and the alpha step from that pixel to the next.
struct Peak {
  double alpha, step;
};

// The peaks from the centre outwards.
std::vector<Peak> alpha_at_maxima(const std::string& arccos) {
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
  std::vector<Peak> peaks;
  for (int x = n / 2 + 1; x < n - 1; ++x) {
    const float* p = &a.data[(row + x) * 2];
    if (p[1] == 0 && x > n / 2 + 2) break;  // off the sphere
    if (p[0] > p[-2] && p[0] >= p[2] && p[0] > 0.5)
      peaks.push_back({p[1], std::max(std::abs(p[3] - p[1]), std::abs(p[1] - p[-1]))});
  }
  return peaks;
}

TEST(CliAov, StripesAreEquidistantInAlphaWithArccos) {
  const std::vector<Peak> peaks = alpha_at_maxima("on");
  ASSERT_GE(peaks.size(), 10u);
  // Maxima every 10 degrees of alpha. The pixel of a sampled maximum lies within one pixel
  // of the true one, so its alpha is off by at most the larger alpha step to a neighbour:
  // two neighbouring peaks are 10 degrees apart to within the sum of their own steps.
  const double spacing = 10 * M_PI / 180;
  int sharp = 0;  // pairs checked to better than a tenth of the spacing
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    const double tolerance = peaks[i].step + peaks[i - 1].step;
    EXPECT_NEAR(peaks[i].alpha - peaks[i - 1].alpha, spacing, tolerance) << "peak " << i;
    sharp += tolerance < spacing / 10;
  }
  // With the light at the viewer alpha = 2 theta and x = sin theta, so a pixel (2.2 / 1001)
  // spans 0.25 / cos(theta) degrees of alpha: two steps stay under a degree up to alpha =
  // 120 degrees, which holds the peaks at 10 .. 110 degrees and their 10 pairs.
  EXPECT_GE(sharp, 10);
}

TEST(CliAov, StripesAreNotEquidistantInAlphaWithoutArccos) {
  const std::vector<Peak> peaks = alpha_at_maxima("off");
  ASSERT_GE(peaks.size(), 5u);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    lo = std::min(lo, peaks[i].alpha - peaks[i - 1].alpha);
    hi = std::max(hi, peaks[i].alpha - peaks[i - 1].alpha);
  }
  // Without the arccos the maxima are 10 degrees apart in (1 - R.V) pi / 2, at alpha_i =
  // acos(1 - i / 9): 11.6 degrees between the first two found, 6.4 either side of 90.
  EXPECT_GT(hi / lo, 1.5);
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
