// Curvature and draft of CAD parts from the B-rep (the faces' second derivatives at the
// Newton hit of each pixel's ray): equal to the closed forms of the same shapes, and the
// same at a deflection of 1% and of 0.01% of the part's diagonal.
#include <cs/cad/cad_model.h>
#include <cs/core/analysis.h>
#include <cs/render/renderer.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <glm/geometric.hpp>

#include <cs/geom/sphere.h>
#include <cs/geom/torus.h>

#include "cad/test_parts.h"
#include "support/temp_dir.h"
#include "support/require.h"

namespace cs::cad {
namespace {

using render::Aov;

geom::Scene cad_scene(const CadModel& m, double deflection_share_of_diagonal) {
  const geom::Bounds b = m.tessellate({}).meshes.at(0).bounds();
  TessellationOptions o;
  o.deflection = deflection_share_of_diagonal * glm::length(b.hi - b.lo);
  o.angular_deflection = core::radians(30);  // let the deflection decide
  Tessellation t = m.tessellate(o);
  geom::Scene s;
  s.meshes = std::move(t.meshes);
  s.exact_normals = t.exact_normals;
  return s;
}

render::RenderSettings view(const geom::Vec3& eye, std::vector<Aov> aovs) {
  render::RenderSettings s;
  s.width = 160;
  s.height = 120;
  s.camera.eye = eye;
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.aovs = std::move(aovs);
  return s;
}

struct Agreement {
  int compared = 0, off = 0, missing = 0;
};

// Channels 1.. of `a` against `b` where both see the surface (channel 0 is the mask),
// relative to `scale`.
Agreement compare(const render::Frame& a, const render::Frame& b, double scale, double tol) {
  Agreement r;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (a.aov(x, y, 0) == 0 || b.aov(x, y, 0) == 0) continue;
      ++r.compared;
      bool off = false, missing = false;
      for (std::size_t c = 1; c < a.aovs.size(); ++c) {
        const double va = a.aov(x, y, c), vb = b.aov(x, y, c);
        if (std::isnan(va) || std::isnan(vb)) missing = true;
        else if (std::abs(va - vb) > tol * scale) off = true;
      }
      r.off += off;
      r.missing += missing;
    }
  return r;
}

// The AOVs are single precision: 1e-6 relative is a few of their units in the last place.
constexpr double kRelative = 1e-6;

TEST(ExactCurvature, BrepTorusEqualsTheClosedFormAtAnyDeflection) {
  const CadModel m = CadModel::read(test::write_torus(test::temp_dir(), 3.0, 1.0));
  auto cpu = render::make_renderer("cpu");
  const render::RenderSettings s = view({0, -9, 6}, {Aov::Mask, Aov::K1, Aov::K2, Aov::Mean, Aov::Gauss});
  geom::Scene analytic;
  analytic.surfaces.push_back(std::make_shared<geom::Torus>(3.0, 1.0));
  const render::Frame truth = cpu->render(analytic, s);
  const render::Frame coarse = cpu->render(cad_scene(m, 1e-2), s);
  const render::Frame fine = cpu->render(cad_scene(m, 1e-4), s);
  for (const auto* f : {&coarse, &fine}) {
    const Agreement a = compare(*f, truth, 1.0, kRelative);  // |k1| = 1 is the largest curvature
    EXPECT_GT(a.compared, 6000);
    // Where the mesh and the torus are hit in different places (a ray grazing the
    // silhouette meets one and not the other, or the mesh's far side first), and where
    // Newton leaves the face near a grazing hit: a thin band along the silhouettes.
    EXPECT_LT(a.off + a.missing, a.compared / 100) << a.off << " off, " << a.missing << " missing of " << a.compared;
  }
  const Agreement between = compare(coarse, fine, 1.0, kRelative);
  EXPECT_LT(between.off + between.missing, between.compared / 100) << between.off << " off of " << between.compared;
}

TEST(ExactCurvature, BrepSphereIsUmbilicEverywhereButItsPoles) {
  const CadModel m = CadModel::read(test::write_sphere(test::temp_dir(), 2.0));
  auto cpu = render::make_renderer("cpu");
  // Looking down on the north pole, where the parametrisation degenerates.
  const render::Frame f = cpu->render(cad_scene(m, 1e-3), view({0.5, -0.5, 7}, {Aov::Mask, Aov::K1, Aov::K2}));
  int seen = 0, exact = 0, missing = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      if (f.aov(x, y, 0) == 0) continue;
      ++seen;
      const double k1 = f.aov(x, y, 1), k2 = f.aov(x, y, 2);
      if (std::isnan(k1) || std::isnan(k2)) ++missing;
      else if (std::abs(k1 - 0.5) < 0.5 * kRelative && std::abs(k2 - 0.5) < 0.5 * kRelative) ++exact;
      else ADD_FAILURE() << "k1 " << k1 << " k2 " << k2 << " at " << x << "," << y;
    }
  EXPECT_GT(seen, 5000);
  EXPECT_EQ(exact + missing, seen);
  EXPECT_LT(missing, 5) << "only at the pole";
}

TEST(ExactCurvature, DraftAndCurvatureOfConesAndACylinder) {
  auto cpu = render::make_renderer("cpu");
  // A cone narrowing upwards: its side faces up by atan((2 - 1) / 2); widening: down by as much.
  const double side = core::degrees(std::atan(0.5));
  struct Case {
    std::filesystem::path file;
    double expected;  // the side's draft, degrees
    core::DraftClass cls;
  };
  const auto dir = test::temp_dir();
  std::filesystem::create_directories(dir / "up");
  std::filesystem::create_directories(dir / "down");
  const Case cases[] = {{test::write_cone(dir / "up", 2, 1, 2), side, core::DraftClass::Positive},
                        {test::write_cone(dir / "down", 1, 2, 2), -side, core::DraftClass::Negative},
                        {test::write_cylinder(dir, 1.5, 2), 0.0, core::DraftClass::Vertical}};
  for (const Case& c : cases) {
    const CadModel m = CadModel::read(c.file);
    render::RenderSettings s = view({0, -8, 1}, {Aov::Mask, Aov::Draft, Aov::NZ, Aov::K1, Aov::K2});
    s.camera.target = {0, 0, 1};
    s.analysis.kind = core::AnalysisKind::Draft;
    s.analysis.pull = core::Vec3{0, 0, 2};  // any length
    const render::Frame f = cpu->render(cad_scene(m, 1e-2), s);
    int side_pixels = 0;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        if (f.aov(x, y, 0) == 0 || std::abs(f.aov(x, y, 2)) > 0.99f) continue;  // the caps
        ++side_pixels;
        EXPECT_NEAR(f.aov(x, y, 1), c.expected, 1e-4) << c.file;
        // The side bends around the axis only: k2 = 0, and on the cylinder k1 = 1/r.
        EXPECT_NEAR(f.aov(x, y, 4), 0.0, 1e-6) << c.file;
        if (c.cls == core::DraftClass::Vertical) {
          EXPECT_NEAR(f.aov(x, y, 3), 1 / 1.5, 1e-6) << c.file;
        }
        // The map's colour is the class colour times a grey light.
        const std::size_t p = f.pixel(x, y);
        const core::Rgb expected = core::draft_colour(c.cls);
        const core::Rgb got{f.rgb[3 * p], f.rgb[3 * p + 1], f.rgb[3 * p + 2]};
        EXPECT_NEAR(glm::length(got / glm::length(got) - expected / glm::length(expected)), 0.0, 1e-5) << c.file;
      }
    EXPECT_GT(side_pixels, 2000) << c.file;
  }
}

TEST(ExactCurvature, ABsplinePartIsTheSameAtAnyDeflection) {
  // occt-misc's crank arm has B-spline fillets beside planes, cylinders and cones. Rendered
  // at 1% and at 0.01% of its diagonal, every pixel that both renders see on the same
  // face shows the same curvature: the B-rep's at that ray's hit, whatever the mesh.
  const std::filesystem::path file = "/usr/share/opencascade/data/occ/CrankArm.brep";
  if (!std::filesystem::exists(file)) {
    CS_SKIP_OR_FAIL_IN_CI(file << " missing (apt-get install occt-misc)");
  }
  const CadModel m = CadModel::read(file);
  auto cpu = render::make_renderer("cpu");
  render::RenderSettings s = view({0, 0, 0}, {Aov::Mask, Aov::K1, Aov::K2});
  s.width = 320, s.height = 240;
  const geom::Scene coarse = cad_scene(m, 1e-2), fine = cad_scene(m, 1e-4);
  s.camera = geom::model_camera(fine.bounds(), {0, 0, 1});
  const render::Frame a = cpu->render(coarse, s), b = cpu->render(fine, s);
  const double diagonal = 2 * fine.bounds().radius();
  // Edges between faces (where curvature jumps, a pixel may go to either face) and the
  // silhouettes (a coarse mesh's outline differs) are left out: the pixels next to a
  // jump of over 1% in either render, or to a pixel off the part.
  const auto near_a_jump = [&](const render::Frame& f, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (f.aov(x + dx, y + dy, 0) == 0) return true;
        for (std::size_t c : {1u, 2u}) {
          const double here = f.aov(x, y, c), there = f.aov(x + dx, y + dy, c);
          if (std::isnan(here) != std::isnan(there)) return true;
          const double scale = std::max({std::abs(here), std::abs(there), 1 / diagonal});
          if (std::abs(here - there) > 0.01 * scale) return true;
        }
      }
    return false;
  };
  int compared = 0, left_out = 0, seen = 0, off = 0;
  double worst = 0;
  for (int y = 1; y + 1 < s.height; ++y)
    for (int x = 1; x + 1 < s.width; ++x) {
      if (a.aov(x, y, 0) == 0 && b.aov(x, y, 0) == 0) continue;
      ++seen;
      if (near_a_jump(a, x, y) || near_a_jump(b, x, y)) {
        ++left_out;
        continue;
      }
      ++compared;
      for (std::size_t c : {1u, 2u}) {
        const double va = a.aov(x, y, c), vb = b.aov(x, y, c);
        const double scale = std::max({std::abs(va), std::abs(vb), 1 / diagonal});
        if (!(std::abs(va - vb) <= kRelative * scale)) ++off;
        worst = std::max(worst, std::abs(va - vb) / scale);
      }
    }
  EXPECT_GT(compared, 8000);
  EXPECT_LT(left_out, seen * 2 / 5) << "edges and silhouettes are a minority";
  // A ray that passes within a deflection of an edge between faces of nearly the same
  // curvature (under the 1% that marks a jump) may meet either face in the two meshes:
  // a few pixels along such edges (measured: 1 of 2914 at 200x150, 0.08% off), never
  // more than that 1%.
  EXPECT_LE(off, compared / 500) << off << " channels of " << compared << " pixels differ";
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace cs::cad
