#include <cs/core/presets.h>
#include <cs/core/reflection.h>
#include <cs/core/shading_model.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "support/reference_model.h"

namespace cs::core {
namespace {

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> d;
  return glm::normalize(Vec3{d(rng), d(rng), d(rng)});
}

// A random point seen by an orthographic camera looking down -z, normal facing the viewer.
SurfacePoint random_point(std::mt19937& rng) {
  Vec3 n = random_unit(rng);
  if (n.z < 0) n = -n;
  return {n, random_unit(rng), Vec3{0, 0, 1}, Vec3{0, 1, 0}};
}

TEST(ShadingModel, PhongModeIsThePhongFormula) {
  ShadingParams p = *preset("phong");
  const ShadingModel m(p, Eval::Direct);
  std::mt19937 rng(21);
  for (int k = 0; k < 500; ++k) {
    const SurfacePoint s = random_point(rng);
    const double nl = glm::dot(s.normal, s.to_light);
    const Vec3 r = 2 * nl * s.normal - s.to_light;
    const double rv = glm::dot(r, s.to_viewer);
    double expected = p.phong.ka;
    if (nl > 0) expected += p.phong.kd * nl + (rv > 0 ? p.phong.ks * std::pow(rv, p.phong.ns) : 0.0);
    EXPECT_NEAR(m.shade(s).colour.g, std::min(expected, 1.0), 1e-12);
  }
}

TEST(ShadingModel, CycleTermIsLambertModulatedGcOfArccosRdotV) {
  ShadingParams p = *preset("fig8c");
  const ShadingModel m(p, Eval::Direct);
  std::mt19937 rng(22);
  for (int k = 0; k < 500; ++k) {
    const SurfacePoint s = random_point(rng);
    const double nl = glm::dot(s.normal, s.to_light);
    const Vec3 r = 2 * nl * s.normal - s.to_light;
    const double alpha = std::acos(std::clamp(glm::dot(r, s.to_viewer), -1.0, 1.0));
    const double sc = test::ref_mapping(p.cycle.g, alpha);
    const double w = p.cycle.lambert_weight * std::max(0.0, nl) + 1 - p.cycle.lambert_weight;
    const double expected = p.phong.ka + p.phong.kd * std::max(0.0, nl) + p.cycle.strength * w * sc;
    const ShadingTerms t = m.shade(s);
    EXPECT_NEAR(t.s_c, sc, 1e-10);
    EXPECT_NEAR(t.alpha, alpha, 1e-10);
    EXPECT_NEAR(t.colour.r, std::clamp(expected, 0.0, 1.0), 1e-10);
  }
}

// The colour of docs/model.md at a surface point, from test::ref_colour with the arguments
// written out here: alpha = arccos(R.V) (or (1 - R.V) pi / 2), Eq. 5 by cross products.
Rgb documented_colour(const ShadingParams& p, const SurfacePoint& s) {
  using namespace cs::test;
  const V3 n{s.normal.x, s.normal.y, s.normal.z}, l{s.to_light.x, s.to_light.y, s.to_light.z},
      v{s.to_viewer.x, s.to_viewer.y, s.to_viewer.z}, u{s.up.x, s.up.y, s.up.z};
  const double nl = ref_dot(n, l);
  const V3 r = ref_sub(ref_scale(2 * nl, n), l);
  const double rv = std::clamp(ref_dot(r, v), -1.0, 1.0);
  const V3 vr = ref_cross(v, r);
  const double hatch_cos = ref_dot(ref_unit(vr), ref_unit(ref_cross(v, u)));
  const auto argument = [&](double c) {
    return p.cycle.arccos ? std::acos(std::clamp(c, -1.0, 1.0)) : (1 - c) * kPi / 2;
  };
  const double hatch = ref_dot(vr, vr) > 0 ? argument(hatch_cos) : NAN;
  const C3 c = ref_colour(p, nl, rv, ref_dot(n, v), argument(rv), hatch);
  return {c.r, c.g, c.b};
}

// Every preset with a cycle or hatched pattern or none, and variants of them that reach
// the other branches (add instead of modulate, cool/warm base, highlights, silhouettes).
std::vector<std::pair<std::string, ShadingParams>> colour_cases() {
  std::vector<std::pair<std::string, ShadingParams>> cases;
  for (const std::string& name : preset_names()) {
    ShadingParams p = *preset(name);
    if (p.pattern != Pattern::None && p.pattern != Pattern::Cycle && p.pattern != Pattern::Hatched) continue;
    cases.emplace_back(name, p);
    p.pattern = Pattern::Hatched;
    p.hatch.combine = p.hatch.combine == HatchCombine::Add ? HatchCombine::Modulate : HatchCombine::Add;
    p.base = p.base == Base::CoolWarm ? Base::Phong : Base::CoolWarm;
    p.highlights = !p.highlights;
    p.silhouette.enabled = true;
    p.silhouette.colour = Rgb{0.2, 0.3, 0.4};
    p.cycle.arccos = !p.cycle.arccos;
    cases.emplace_back(name + " varied", p);
  }
  return cases;
}

TEST(ShadingModel, EveryColourIsTheFormulaOfTheDocs) {
  const auto cases = colour_cases();
  ASSERT_GE(cases.size(), 16u);
  for (const auto& [name, p] : cases) {
    const ShadingModel m(p, Eval::Direct);
    std::mt19937 rng(31);
    for (int k = 0; k < 400; ++k) {
      SurfacePoint s = random_point(rng);
      s.up = glm::normalize(Vec3{0.3, 1, 0});  // an image up that is not a coordinate axis
      s.up = glm::normalize(s.up - glm::dot(s.up, s.to_viewer) * s.to_viewer);
      const Rgb got = m.shade(s).colour, want = documented_colour(p, s);
      // Both in double: only rounding differs (the colours are sums of a few dozen terms).
      EXPECT_NEAR(got.r, want.r, 1e-9) << name << " at point " << k;
      EXPECT_NEAR(got.g, want.g, 1e-9) << name << " at point " << k;
      EXPECT_NEAR(got.b, want.b, 1e-9) << name << " at point " << k;
    }
  }
}

// Without the AOV terms (all_terms false, frames without AOVs) only the arguments the
// pattern's colour reads are taken (colour_arguments): the colour is the same to the bit, in
// every pattern and at every level, through shade and shade_at alike; alpha is then not taken.
// With every term, alpha is arccos(R.V) in every pattern (the cycle argument reused where it is that).
TEST(ShadingModel, TheColourAloneIsTheColourOfAllTerms) {
  auto cases = colour_cases();
  for (const Mode mode : {Mode::Zebra, Mode::Isophotes, Mode::HighlightLines}) {
    ShadingParams p = *preset("default");
    apply_mode(p, mode);
    cases.emplace_back(std::string(to_string(p.pattern)), p);
  }
  for (auto [name, p] : cases)
    for (const bool arccos : {true, false}) {
      p.cycle.arccos = arccos;
      const ShadingModel m(p, Eval::Lut);
      std::mt19937 rng(11);
      for (int k = 0; k < 200; ++k) {
        const SurfacePoint s = random_point(rng);
        const Levels levels{0.5 * (k % 5), 0.25 * (k % 7)};
        const ShadingTerms all = m.shade(s, levels, true), colour = m.shade(s, levels, false),
                           at = m.shade_at(s, m.colour_arguments(s), levels, false);
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(colour.colour[c], all.colour[c]) << name << " " << k;
          EXPECT_EQ(at.colour[c], all.colour[c]) << name << " " << k;
        }
        EXPECT_EQ(colour.alpha, 0.0);
        // alpha from R.V itself, evaluated here independently of the model's reuse (acos's
        // slope near R.V = +-1 turns an ulp of R.V into 1.5e-8).
        const double r_dot_v = glm::dot(2.0 * glm::dot(s.normal, s.to_light) * s.normal - s.to_light, s.to_viewer);
        EXPECT_NEAR(all.alpha, std::acos(std::clamp(r_dot_v, -1.0, 1.0)), 1e-7) << name << " " << k;
      }
    }
}

// shade_at with the point's own arguments is shade, every term and level alike.
TEST(ShadingModel, ShadeAtTheTakenArgumentsIsShade) {
  auto cases = colour_cases();
  for (const Mode mode : {Mode::Zebra, Mode::Isophotes, Mode::HighlightLines}) {  // not among the colour cases
    ShadingParams p = *preset("default");
    apply_mode(p, mode);
    cases.emplace_back(std::string(to_string(p.pattern)), p);
  }
  for (const auto& [name, p] : cases) {
    const ShadingModel m(p, Eval::Direct);
    std::mt19937 rng(7);
    for (int k = 0; k < 100; ++k) {
      const SurfacePoint s = random_point(rng);
      const Levels levels{0.5 * (k % 5), 0.25 * (k % 7)};
      const ShadingTerms a = m.shade(s, levels), b = m.shade_at(s, m.arguments(s), levels);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(a.colour[c], b.colour[c]) << name << " " << k;
      EXPECT_EQ(a.s_c, b.s_c);
      EXPECT_EQ(a.s_h, b.s_h);
      EXPECT_EQ(a.fade, b.fade);
      EXPECT_EQ(a.alpha, b.alpha);
    }
    // A model of its own colour (core::tinted) shades the frame model's arguments as its own:
    // the cpu backend takes them once for both.
    const ShadingModel tinted(core::tinted(p, Rgb{0.8, 0.3, 0.2}), Eval::Direct);
    for (int k = 0; k < 20; ++k) {
      const SurfacePoint s = random_point(rng);
      EXPECT_EQ(tinted.shade_at(s, m.arguments(s)).colour, tinted.shade(s).colour) << name;
    }
    // Other arguments give another colour somewhere (not where it is clamped or a
    // silhouette): they are used, not taken again.
    int differ = 0;
    for (int k = 0; k < 20; ++k) {
      const SurfacePoint s = random_point(rng);
      PatternArguments other = m.arguments(s);
      other.cycle += 0.05, other.hatch += 0.05;
      differ += m.shade_at(s, other).colour != m.shade(s).colour;
    }
    if (p.pattern != Pattern::None) {
      EXPECT_GT(differ, 0) << name;
    }
  }
}

TEST(ShadingModel, ArccosOffUsesTheCosineLinearly) {
  ShadingParams p = *preset("default");
  p.cycle.arccos = false;
  const ShadingModel m(p, Eval::Direct);
  std::mt19937 rng(23);
  for (int k = 0; k < 200; ++k) {
    const SurfacePoint s = random_point(rng);
    const double rv = glm::dot(mirror_reflection(s.normal, s.to_light), s.to_viewer);
    EXPECT_NEAR(m.shade(s).s_c, test::ref_mapping(p.cycle.g, (1 - rv) * kPi / 2), 1e-10);
  }
}

TEST(ShadingModel, TablesAgreeWithDirectEvaluation) {
  for (const std::string& name : preset_names()) {
    const ShadingParams p = *preset(name);
    const ShadingModel direct(p, Eval::Direct), lut(p, Eval::Lut);
    std::mt19937 rng(24);
    for (int k = 0; k < 300; ++k) {
      const SurfacePoint s = random_point(rng);
      const ShadingTerms a = direct.shade(s), b = lut.shade(s);
      // Box and ramp profiles jump: within one texel of a jump linear interpolation is off
      // by up to the jump, so such points are left out (where g differs a texel either side).
      const PatternArguments args = direct.arguments(s);
      const double texel_c = kPi / (recommended_samples(p.cycle.g) - 1);
      const double texel_h = kPi / (recommended_samples(p.hatch.g) - 1);
      const auto near_jump = [](const MappingFunction& g, double x, double h) {
        return std::abs(evaluate(g, x - h).sum - evaluate(g, x + h).sum) > 0.25;
      };
      if (near_jump(p.cycle.g, args.cycle, texel_c) || near_jump(p.hatch.g, args.hatch, texel_h)) continue;
      // 16 texels per prototype width keep linear interpolation within ~0.5% of a peak.
      EXPECT_NEAR(a.s_c, b.s_c, 5e-3) << name;
      EXPECT_NEAR(a.s_h, b.s_h, 5e-3) << name;
      EXPECT_NEAR(a.colour.g, b.colour.g, 5e-3) << name;
    }
  }
}

TEST(ShadingModel, HatchingFadesOutAtPerfectReflection) {
  ShadingParams hatched = *preset("hatched");
  ShadingParams cycle = hatched;
  cycle.pattern = Pattern::Cycle;
  const ShadingModel mh(hatched, Eval::Direct), mc(cycle, Eval::Direct);
  // Headlight on a normal along the view: perfect reflection, fade 0, hatching invisible.
  const SurfacePoint s{Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 1, 0}};
  EXPECT_EQ(mh.shade(s).fade, 0.0);
  EXPECT_EQ(mh.shade(s).colour, mc.shade(s).colour);
  // Away from it, the fade is the formula's, and the hatching modulates the colour as the
  // docs write it (and by more than rounding: the check could not pass without it).
  const SurfacePoint t{glm::normalize(Vec3{0.3, 0.5, 1}), Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 1, 0}};
  const double alpha = std::acos(glm::dot(mirror_reflection(t.normal, t.to_light), t.to_viewer));
  EXPECT_NEAR(mh.shade(t).fade, test::ref_fade(hatched.cycle.g, alpha), 1e-12);
  const Rgb want = documented_colour(hatched, t);
  EXPECT_NEAR(glm::distance(mh.shade(t).colour, want), 0.0, 1e-9);
  EXPECT_GT(glm::distance(mc.shade(t).colour, want), 1e-3);
}

TEST(ShadingModel, HatchTermIsGhOfEq5Angle) {
  const ShadingParams p = *preset("hatched");
  const ShadingModel m(p, Eval::Direct);
  std::mt19937 rng(25);
  for (int k = 0; k < 300; ++k) {
    const SurfacePoint s = random_point(rng);
    const Vec3 r = mirror_reflection(s.normal, s.to_light);
    using namespace cs::test;
    const V3 v{0, 0, 1}, u{0, 1, 0}, rr{r.x, r.y, r.z};
    const double d = ref_dot(ref_unit(ref_cross(v, rr)), ref_unit(ref_cross(v, u)));
    EXPECT_NEAR(m.shade(s).s_h, ref_mapping(p.hatch.g, std::acos(std::clamp(d, -1.0, 1.0))), 1e-9);
  }
}

TEST(ShadingModel, SilhouettesDrawWhereNormalIsPerpendicularToView) {
  ShadingParams p = *preset("default");
  p.silhouette.enabled = true;
  p.silhouette.colour = Rgb{0.0};
  const ShadingModel m(p, Eval::Direct);
  const SurfacePoint edge{glm::normalize(Vec3{1, 0, 0.1}), Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 1, 0}};
  const SurfacePoint centre{Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 1, 0}};
  EXPECT_EQ(m.shade(edge).colour, Rgb{0.0});  // N.V = 0.0995 < 0.2
  EXPECT_NEAR(glm::distance(m.shade(centre).colour, documented_colour(p, centre)), 0.0, 1e-9);
  // Just either side of the threshold.
  const auto at = [](double nv) {
    return SurfacePoint{Vec3{std::sqrt(1 - nv * nv), 0, nv}, Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 1, 0}};
  };
  EXPECT_EQ(m.shade(at(0.199)).colour, Rgb{0.0});
  EXPECT_NEAR(glm::distance(m.shade(at(0.201)).colour, documented_colour(p, at(0.201))), 0.0, 1e-9);
}

TEST(ShadingModel, FilteredLevelsFollowTheExplicitConstruction) {
  const ShadingParams p = *preset("default");
  const ShadingModel m(p, Eval::Direct);
  const SurfacePoint s{glm::normalize(Vec3{0.2, 0.1, 1}), Vec3{0, 0, 1}, Vec3{0, 0, 1}, Vec3{0, 1, 0}};
  const PatternArguments a = m.arguments(s);
  // The explicit construction of docs/model.md, written out in the reference model.
  EXPECT_NEAR(m.shade(s, {2.5, 0}).s_c, test::ref_filtered_mapping(p.cycle.g, a.cycle, 2.5), 1e-12);
  EXPECT_NEAR(m.shade(s, {2.0, 0}).s_c, test::ref_filtered_mapping(p.cycle.g, a.cycle, 2.0), 1e-12);
  EXPECT_NEAR(m.shade(s, {0, 0}).s_c, test::ref_mapping(p.cycle.g, a.cycle), 1e-12);
}

}  // namespace
}  // namespace cs::core

namespace cs::core {
namespace {

TEST(ShadingModes, EachModeSetsItsPatternAndPlainIlluminationItsBase) {
  // On a preset whose base is neither (fig8a: no base), each mode as --mode documents it.
  struct Case {
    std::string name;
    Pattern pattern;
    Base base;
    bool highlights;
  };
  const ShadingParams start = *preset("fig8a");
  const Case cases[] = {{"phong", Pattern::None, Base::Phong, true},
                        {"coolwarm", Pattern::None, Base::CoolWarm, true},
                        {"cycle", Pattern::Cycle, start.base, start.highlights},
                        {"hatched", Pattern::Hatched, start.base, start.highlights},
                        {"zebra", Pattern::Zebra, Base::None, preset("zebra")->highlights},
                        {"isophotes", Pattern::Isophotes, start.base, start.highlights},
                        {"highlight-lines", Pattern::HighlightLines, start.base, start.highlights}};
  for (const Case& c : cases) {
    ShadingParams p = start;
    const auto m = mode_from_string(c.name);
    ASSERT_TRUE(m) << c.name;
    apply_mode(p, *m);
    EXPECT_EQ(p.pattern, c.pattern) << c.name;
    EXPECT_EQ(p.base, c.base) << c.name;
    EXPECT_EQ(p.highlights, c.highlights) << c.name;
    if (c.name == "zebra") {  // zebra is the zebra preset's tubes, whatever the preset was
      EXPECT_TRUE(p.cycle == preset("zebra")->cycle);
      EXPECT_EQ(p.zebra.vertical, start.zebra.vertical) << "the tubes' direction stays";
    } else {
      EXPECT_EQ(p.cycle.g.spacing, start.cycle.g.spacing) << c.name << ": the rest stays";
    }
  }
  EXPECT_FALSE(mode_from_string("Phong"));
  EXPECT_FALSE(mode_from_string(""));
}

TEST(CurveShading, Eq7IntoGcWithTheIlluminatedLinesDiffuseTerm) {
  // Independent evaluation: the reflection vectors of a curve form a cone about T, and the
  // one nearest V gives (Eq. 7) R.V = sqrt(1 - (L.T)^2) sqrt(1 - (V.T)^2) - (L.T)(V.T).
  ShadingParams p = *preset("default");
  p.highlights = true;
  const ShadingModel m(p, Eval::Direct);
  const test::V3 t3 = test::ref_unit({0.3, 0.8, -0.5}), l3 = test::ref_unit({0.5, 0.7, 1.0}),
                 v3 = test::ref_unit({-0.2, 0.1, 1.0});
  const CurvePoint c{{t3.x, t3.y, t3.z}, {l3.x, l3.y, l3.z}, {v3.x, v3.y, v3.z}, {0, 1, 0}};
  const double lt = test::ref_dot(l3, t3), vt = test::ref_dot(v3, t3);
  const double rv = std::sqrt(1 - lt * lt) * std::sqrt(1 - vt * vt) - lt * vt;
  const ShadingTerms s = m.shade_curve(c);
  EXPECT_NEAR(s.alpha, std::acos(rv), 1e-12);
  EXPECT_NEAR(s.n_dot_l, std::sqrt(1 - lt * lt), 1e-12);
  EXPECT_NEAR(s.s_c, test::ref_mapping(p.cycle.g, std::acos(rv)), 1e-9);
  // The colour: Phong diffuse on the line's diffuse cosine, the specular on Eq. 7, the pattern.
  const double d = std::sqrt(1 - lt * lt);
  const double w = p.cycle.lambert_weight * d + (1 - p.cycle.lambert_weight);
  const double spec = p.phong.ks * std::pow(std::max(rv, 0.0), p.phong.ns);
  const MappingValue g = evaluate(p.cycle.g, std::acos(rv));
  for (int ch = 0; ch < 3; ++ch) {
    const double expected = (p.phong.ka + p.phong.kd * d) * p.phong.colour[ch] + spec + p.cycle.strength * w * g.rgb[ch];
    EXPECT_NEAR(s.colour[ch], std::min(1.0, expected), 1e-9) << ch;
  }
  // The tangent's sign does not matter.
  const CurvePoint flipped{-c.tangent, c.to_light, c.to_viewer, c.up};
  EXPECT_NEAR(m.shade_curve(flipped).alpha, s.alpha, 1e-12);
  EXPECT_NEAR(m.shade_curve(flipped).s_h, s.s_h, 1e-12);
}

TEST(CurveShading, MaximaAreEquidistantInAlphaAlongATurningTangent) {
  // A tangent turning in a plane through L = V: at the maxima of g_c, alpha is a multiple
  // of the spacing, so successive maxima are one spacing apart in alpha.
  const ShadingParams p = *preset("default");
  const ShadingModel m(p, Eval::Direct);
  std::vector<double> maxima;
  double prev2 = 0, prev = 0, prev_alpha = 0;
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double phi = 0.1 + 1.3 * i / n;  // angle between T and V
    const CurvePoint c{{std::sin(phi), 0, std::cos(phi)}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}};
    const ShadingTerms t = m.shade_curve(c);
    if (i >= 2 && prev > prev2 && prev > t.s_c && prev > 0.5) maxima.push_back(prev_alpha);
    prev2 = prev;
    prev = t.s_c;
    prev_alpha = t.alpha;
  }
  ASSERT_GE(maxima.size(), 4u);
  for (std::size_t k = 1; k < maxima.size(); ++k)
    EXPECT_NEAR(std::abs(maxima[k] - maxima[k - 1]), p.cycle.g.spacing, 2e-3) << k;
}

TEST(CurveShading, TintMultipliesTheBaseColourAsTintedParamsDo) {
  // shade_curve's tint against a model built from tinted() parameters, for both bases.
  for (const char* name : {"default", "fig8d", "hatched"}) {
    const ShadingParams p = *preset(name);
    const ShadingModel plain(p, Eval::Direct);
    for (const Rgb tint : {Rgb{1, 0, 0}, Rgb{0.2, 0.7, 0.4}, Rgb{1, 1, 1}}) {
      const ShadingModel tinted_model(tinted(p, tint), Eval::Direct);
      const CurvePoint c{glm::normalize(Vec3{0.3, -0.5, 0.8}), glm::normalize(Vec3{0.2, 0.9, 0.4}), Vec3{0, 0, 1}, Vec3{0, 1, 0}};
      const Rgb a = plain.shade_curve(c, {}, true, tint).colour, b = tinted_model.shade_curve(c).colour;
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(a[ch], b[ch], 1e-12) << name;
    }
  }
  // A tint changes the colour where there is a base (a red tint takes green and blue down).
  const ShadingModel m(*preset("default"), Eval::Direct);
  const CurvePoint c{Vec3{1, 0, 0}, glm::normalize(Vec3{0, 1, 1}), Vec3{0, 0, 1}, Vec3{0, 1, 0}};
  EXPECT_LT(m.shade_curve(c, {}, true, Rgb{1, 0, 0}).colour.g, m.shade_curve(c).colour.g - 0.05);
}

}  // namespace
}  // namespace cs::core
