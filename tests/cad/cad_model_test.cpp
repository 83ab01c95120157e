// The CAD module on parts made in code (tests/cad/test_parts.h), where every face, edge
// and normal is known exactly.
#include <cs/cad/cad_model.h>
#include <cs/io/io_error.h>
#include <cs/io/read_policy.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "cad/test_parts.h"
#include "support/temp_dir.h"

namespace cs::cad {
namespace {

TEST(CadModel, ReadsAnAnalyticSphere) {
  const CadModel m = CadModel::read(test::write_sphere(test::temp_dir(), 2.0));
  EXPECT_EQ(m.solid_count(), 1);
  EXPECT_EQ(m.face_count(), 1);
  EXPECT_NEAR(m.bounds().hi.x, 2.0, 1e-6);
  EXPECT_NEAR(m.bounds().lo.z, -2.0, 1e-6);
}

TEST(CadModel, VertexNormalsAreTheExactSurfaceNormalsPointingOut) {
  const double r = 2.0;
  const CadModel m = CadModel::read(test::write_sphere(test::temp_dir(), r));
  TessellationOptions o;
  o.angular_deflection = core::radians(30);  // coarse: averaged facet normals would be far off
  const Tessellation t = m.tessellate(o);
  ASSERT_EQ(t.meshes.size(), 1u);
  const geom::TriangleMesh& mesh = t.meshes[0];
  EXPECT_EQ(validate(mesh), "");
  ASSERT_GT(mesh.triangle_count(), 20u);
  double worst = 0;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 exact = glm::normalize(mesh.positions[i]);
    worst = std::max(worst, static_cast<double>(glm::length(mesh.normals[i] - exact)));
  }
  EXPECT_LT(worst, 1e-5);  // float storage; the poles take their triangles' normals
  // Winding agrees with the normals: every facet normal points out.
  for (std::size_t k = 0; k < mesh.triangle_count(); ++k) {
    const glm::vec3 a = mesh.positions[mesh.indices[3 * k]], b = mesh.positions[mesh.indices[3 * k + 1]],
                    c = mesh.positions[mesh.indices[3 * k + 2]];
    const glm::vec3 facet = glm::cross(b - a, c - a);
    if (glm::length(facet) < 1e-9f) continue;  // slivers at the poles
    EXPECT_GT(glm::dot(facet, a + b + c), 0.0f) << "triangle " << k;
  }
}

TEST(CadModel, ExactNormalsMatchTheVerticesAndFollowTheSurfaceInside) {
  const CadModel m = CadModel::read(test::write_torus(test::temp_dir(), 3.0, 1.0));
  TessellationOptions o;
  o.deflection = 0.2;  // coarse
  o.angular_deflection = core::radians(60);
  const Tessellation t = m.tessellate(o);
  ASSERT_TRUE(t.exact_normals);
  const geom::TriangleMesh& mesh = t.meshes[0];
  ASSERT_LT(mesh.triangle_count(), 2000u);
  double worst = 0;
  for (unsigned k = 0; k < mesh.triangle_count(); ++k) {
    const std::uint32_t* i = &mesh.indices[3 * std::size_t{k}];
    // At the corners, the exact normal is the vertex normal.
    const double corners[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    for (int c = 0; c < 3; ++c) {
      const auto n = t.exact_normals->normal(0, k, corners[c][0], corners[c][1], nullptr);
      ASSERT_TRUE(n) << "triangle " << k;
      EXPECT_LT(glm::length(*n - geom::Vec3(mesh.normals[i[c]])), 1e-6);
    }
    // Inside, the normal of the torus where the centroid's (u, v) lands: the torus normal
    // at the point nearest the centroid, within the parametrisation's distortion.
    const auto n = t.exact_normals->normal(0, k, 1.0 / 3, 1.0 / 3, nullptr);
    ASSERT_TRUE(n);
    EXPECT_NEAR(glm::length(*n), 1.0, 1e-12);
    const geom::Vec3 c = (geom::Vec3(mesh.positions[i[0]]) + geom::Vec3(mesh.positions[i[1]]) +
                          geom::Vec3(mesh.positions[i[2]])) / 3.0;
    const geom::Vec3 truth = glm::normalize(c - 3.0 * glm::normalize(geom::Vec3(c.x, c.y, 0)));
    worst = std::max(worst, std::acos(std::min(1.0, glm::dot(*n, truth))));
  }
  EXPECT_LT(worst, core::radians(5));
  EXPECT_FALSE(t.exact_normals->normal(1, 0, 0.3, 0.3, nullptr));  // no such mesh
}

TEST(CadModel, DeflectionControlsTheTriangleCount) {
  const CadModel m = CadModel::read(test::write_torus(test::temp_dir(), 3.0, 1.0));
  TessellationOptions coarse, fine;
  coarse.deflection = 0.05;
  fine.deflection = 0.002;
  coarse.angular_deflection = fine.angular_deflection = core::radians(60);
  const std::size_t nc = m.tessellate(coarse).meshes[0].triangle_count();
  const std::size_t nf = m.tessellate(fine).meshes[0].triangle_count();
  EXPECT_GT(nf, 4 * nc) << nc << " vs " << nf;  // triangles grow like 1/deflection
  EXPECT_GT(m.tessellate({}).deflection, 0.0);  // the default follows the part's size
  EXPECT_NEAR(m.tessellate({}).deflection, 1e-3 * 2 * m.bounds().radius(), 1e-9);
}

TEST(CadModel, ClassifiesEveryEdgeOfTheProfileShell) {
  const CadModel m = CadModel::read(test::write_profile_shell(test::temp_dir()));
  EXPECT_EQ(m.face_count(), 7);
  const std::vector<EdgeReport> edges = m.continuity();
  std::map<EdgeClass, int> count;
  std::vector<EdgeReport> shared;
  for (const auto& e : edges) {
    ++count[e.continuity];
    if (e.faces.size() == 2) shared.push_back(e);
  }
  EXPECT_EQ(count[EdgeClass::Boundary], 16);
  EXPECT_EQ(count[EdgeClass::G0], 1);
  EXPECT_EQ(count[EdgeClass::G1], 3);
  EXPECT_EQ(count[EdgeClass::G2], 2);
  ASSERT_EQ(shared.size(), 6u);
  // The faces are made in profile order, so the shared edges come in that order too:
  // expected angle and relative curvature jump of each.
  struct Expected {
    EdgeClass c;
    double angle_deg, jump;
  };
  std::map<std::pair<int, int>, Expected> by_faces;
  const Expected expected[] = {{EdgeClass::G2, 0, 0},   {EdgeClass::G1, 0, 1.0}, {EdgeClass::G2, 0, 0},
                               {EdgeClass::G1, 0, 0.5}, {EdgeClass::G1, 0, 1.0}, {EdgeClass::G0, 45, 0}};
  std::sort(shared.begin(), shared.end(),
            [](const EdgeReport& a, const EdgeReport& b) { return std::min(a.faces[0], a.faces[1]) < std::min(b.faces[0], b.faces[1]); });
  for (std::size_t i = 0; i < shared.size(); ++i) {
    SCOPED_TRACE("shared edge " + std::to_string(i));
    EXPECT_EQ(shared[i].continuity, expected[i].c);
    EXPECT_NEAR(core::degrees(shared[i].max_angle), expected[i].angle_deg, 1e-6);
    if (expected[i].c != EdgeClass::G0) {
      EXPECT_NEAR(shared[i].max_curvature_jump, expected[i].jump, 1e-6);
    }
    EXPECT_NEAR(shared[i].length, 1.0, 1e-9);
    EXPECT_LT(shared[i].max_gap, 1e-9);
  }
}

TEST(CadModel, ToleranceDecidesBetweenG1AndG2) {
  const CadModel m = CadModel::read(test::write_profile_shell(test::temp_dir()));
  ContinuityOptions loose;
  loose.g2_curvature = 0.6;  // the 50% jump between the two arcs now counts as continuous
  int g2 = 0;
  for (const auto& e : m.continuity(loose)) g2 += e.continuity == EdgeClass::G2;
  EXPECT_EQ(g2, 3);
  ContinuityOptions wide;
  wide.g1_angle = core::radians(50);  // the 45-degree kink now counts as tangent
  int g0 = 0;
  for (const auto& e : m.continuity(wide)) g0 += e.continuity == EdgeClass::G0;
  EXPECT_EQ(g0, 0);
  ContinuityOptions bad;
  bad.samples = 0;
  EXPECT_THROW((void)m.continuity(bad), std::invalid_argument);
}

TEST(CadModel, ClosedSurfacesHaveSeamsAndSolidEdgesAreShared) {
  const CadModel m = CadModel::read(test::write_torus(test::temp_dir(), 3.0, 1.0));
  for (const auto& e : m.continuity()) EXPECT_EQ(e.continuity, EdgeClass::Seam) << e.edge;
  const auto lines = m.edge_lines(m.continuity(), 0.01);
  ASSERT_EQ(lines.size(), 2u);  // the torus's two seam circles
  for (const auto& l : lines) EXPECT_GT(l.points.size(), 10u);
}

TEST(CadModel, StepColoursReachTheMeshes) {
  const CadModel m = CadModel::read(test::write_coloured_box_step(test::temp_dir()));
  EXPECT_EQ(m.face_count(), 6);
  const Tessellation t = m.tessellate();
  // The one face of its own colour makes its own mesh; the other five share the solid's.
  ASSERT_EQ(t.meshes.size(), 2u);
  std::map<int, std::size_t> triangles_by_red;  // red in percent -> triangles
  for (const auto& mesh : t.meshes) {
    ASSERT_TRUE(mesh.colour);
    triangles_by_red[static_cast<int>(std::lround(100 * mesh.colour->x))] += mesh.triangle_count();
  }
  ASSERT_EQ(triangles_by_red.count(80), 1u);
  ASSERT_EQ(triangles_by_red.count(10), 1u);
  EXPECT_EQ(triangles_by_red[10], 2u);  // a rectangle: two triangles
  EXPECT_EQ(triangles_by_red[80], 10u);
}

TEST(CadModel, FilesWithoutFacesOrOfTheWrongKindFailInOneLine) {
  const auto dir = test::temp_dir();
  const auto expect_error = [](const std::filesystem::path& f, const std::string& part) {
    try {
      (void)CadModel::read(f);
      ADD_FAILURE() << f << " was read";
    } catch (const io::IoError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(f.string()), std::string::npos) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  expect_error(test::write_point_only_step(dir), "no faces");
  expect_error(dir / "missing.step", "no such file");
  std::ofstream(dir / "empty.iges").close();
  expect_error(dir / "empty.iges", "empty");
  std::ofstream(dir / "text.step") << "solid x\nendsolid x\n";
  expect_error(dir / "text.step", "not a STEP file");
  std::ofstream(dir / "text.brep") << "hello\n";
  expect_error(dir / "text.brep", "not a BREP file");
  // A sphere file cut in half.
  const auto whole = test::write_sphere(dir, 1.0);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "cut.brep", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_error(dir / "cut.brep", "BREP");
}

TEST(CadModel, AChildForkedAfterThisProcessMeshedInParallelStillReadsAndMeshes) {
  // The child that reads a part meshes it, forked from a process whose own meshing (a finer
  // deflection, in parallel) and renderers have started their thread pools: it meshes on its
  // one thread and waits for none it does not have. Parts of many faces, so that the
  // pools are used.
  const std::filesystem::path dir = test::temp_dir();
  const auto occ = [](const std::string& name) { return std::filesystem::path("/usr/share/opencascade/data/occ") / name; };
  const std::filesystem::path first = std::filesystem::exists(occ("bottle.brep")) ? occ("bottle.brep") : test::write_box(dir, 1, 2, 3);
  TessellationOptions fine;
  fine.deflection = 0.01;
  io::ReadPolicy policy;
  policy.seconds = 20;  // a child waiting on a pool fails in 20 s, not at 60 s
  std::atomic<int> sum{0};
  for (int round = 0; round < 3; ++round) {
    const CadModel m = CadModel::read(first, policy);
    EXPECT_GT(m.tessellate(fine).meshes.size(), 0u);  // meshed here, in parallel
    tbb::parallel_for(0, 1000, [&](int i) { sum += i; });  // the renderers' pool (TBB)
  }
  const CadModel again = CadModel::read(first, policy);
  EXPECT_GT(again.tessellate({}).meshes.size(), 0u);
}

TEST(CadModel, AShapeThatLoopsOpenCascadeIsRefusedByTheChildThatReadsIt) {
  // Found by brep_fuzz: a BREP that Open CASCADE reads, but whose edge's curve, projected onto
  // its face's plane, loops (Geom_TrimmedCurve::SetTrim under BRepMesh and BRep_Tool's
  // CurveOnSurface): it hung `cycleshade render` in this process's tessellation. The child
  // that reads it meshes it too, and is stopped at its limit (here 3 s instead of 60 s).
  io::ReadPolicy policy;
  policy.seconds = 3;
  const std::filesystem::path file = std::filesystem::path(CS_SOURCE_DIR) / "fuzz/findings/brep-mesh-hang-14e8932a.brep";
  try {
    (void)CadModel::read(file, policy);
    ADD_FAILURE() << "read";
  } catch (const io::IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ": the Open CASCADE reader did not finish in 3 s (a corrupt file?); it was stopped");
  }
}

}  // namespace
}  // namespace cs::cad
