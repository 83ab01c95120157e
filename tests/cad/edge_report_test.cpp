// Where each edge is and what it is (cad::EdgeReport's faces, midpoint, ends, curve and
// surface types), on parts made in code whose every edge is known (tests/cad/test_parts.h).
#include <cs/cad/cad_model.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "cad/test_parts.h"
#include "support/temp_dir.h"

namespace cs::cad {
namespace {

// Positions come from Open CASCADE's evaluation of exact curves: equal to rounding.
constexpr double kExact = 1e-9;
// Lengths and the arc-length midpoint come from its numerical integration (GCPnts, to
// about 1e-7 of the length by default): a looser bound.
constexpr double kIntegrated = 1e-6;

void expect_near(const core::Vec3& a, const core::Vec3& b, double tol, const std::string& what) {
  EXPECT_LT(glm::length(a - b), tol) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", "
                                     << b.y << ", " << b.z << ")";
}

TEST(EdgeReport, EveryEdgeOfABoxIsALineBetweenTwoPlanes) {
  const double d[3] = {1, 2, 3};
  const CadModel m = CadModel::read(test::write_box(test::temp_dir(), d[0], d[1], d[2]));
  const std::vector<EdgeReport> edges = m.continuity();
  ASSERT_EQ(edges.size(), 12u);
  std::map<long, int> by_length;  // length in thousandths -> edges
  for (const EdgeReport& e : edges) {
    SCOPED_TRACE("edge " + std::to_string(e.edge));
    EXPECT_EQ(e.continuity, EdgeClass::G0);
    ASSERT_EQ(e.faces.size(), 2u);
    EXPECT_NE(e.faces[0], e.faces[1]);
    EXPECT_EQ(e.curve, "line");
    EXPECT_EQ(e.surfaces, (std::vector<std::string>{"plane", "plane"}));
    // Its ends are corners of the box, its midpoint halfway between them, its length their distance.
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(std::abs(e.start[k]) < kExact || std::abs(e.start[k] - d[k]) < kExact) << e.start[k];
      EXPECT_TRUE(std::abs(e.end[k]) < kExact || std::abs(e.end[k] - d[k]) < kExact) << e.end[k];
    }
    expect_near(e.midpoint, 0.5 * (e.start + e.end), kIntegrated, "midpoint");
    EXPECT_NEAR(e.length, glm::length(e.end - e.start), kIntegrated);
    ++by_length[std::lround(1000 * e.length)];
  }
  EXPECT_EQ(by_length, (std::map<long, int>{{1000, 4}, {2000, 4}, {3000, 4}}));  // four edges along each axis
}

TEST(EdgeReport, ACylinderHasASeamOnItselfAndTwoCircles) {
  const double r = 2, h = 3;
  const CadModel m = CadModel::read(test::write_cylinder(test::temp_dir(), r, h));
  const std::vector<EdgeReport> edges = m.continuity();
  ASSERT_EQ(edges.size(), 3u);
  int seams = 0;
  std::set<long> circle_heights;
  for (const EdgeReport& e : edges) {
    SCOPED_TRACE("edge " + std::to_string(e.edge));
    ASSERT_EQ(e.faces.size(), 2u);
    ASSERT_EQ(e.surfaces.size(), 2u);
    if (e.continuity == EdgeClass::Seam) {
      ++seams;
      // The side meets itself along a line of it: both sides are the same cylinder face.
      EXPECT_EQ(e.faces[0], e.faces[1]);
      EXPECT_EQ(e.surfaces, (std::vector<std::string>{"cylinder", "cylinder"}));
      EXPECT_EQ(e.curve, "line");
      EXPECT_NEAR(e.length, h, kIntegrated);
      EXPECT_NEAR(std::hypot(e.start.x, e.start.y), r, kExact);
      expect_near(e.end, e.start + core::Vec3{0, 0, e.start.z < h / 2 ? h : -h}, kExact, "the other end");
      expect_near(e.midpoint, {e.start.x, e.start.y, h / 2}, kIntegrated, "midpoint");
      continue;
    }
    // A rim: a full circle of radius r at z = 0 or h, where the side meets a cap at 90 degrees.
    EXPECT_EQ(e.continuity, EdgeClass::G0);
    EXPECT_NE(e.faces[0], e.faces[1]);
    EXPECT_EQ(std::multiset<std::string>(e.surfaces.begin(), e.surfaces.end()),
              (std::multiset<std::string>{"cylinder", "plane"}));
    EXPECT_EQ(e.curve, "circle");
    EXPECT_NEAR(e.length, 2 * core::kPi * r, kIntegrated);
    EXPECT_NEAR(std::hypot(e.start.x, e.start.y), r, kExact);
    expect_near(e.end, e.start, kExact, "a closed curve ends where it starts");
    // Halfway round: the point opposite its start.
    expect_near(e.midpoint, {-e.start.x, -e.start.y, e.start.z}, kIntegrated, "midpoint");
    circle_heights.insert(std::lround(e.start.z));
  }
  EXPECT_EQ(seams, 1);
  EXPECT_EQ(circle_heights, (std::set<long>{0, 3}));
}

TEST(EdgeReport, TheMidpointIsHalfwayAlongTheLengthNotTheParameter) {
  // The Bezier segment from x = 0 to 1 is at x = 0.3 at its parameter's middle; halfway along
  // its length it is at x = 0.5. The face alone has only boundaries.
  const CadModel m = CadModel::read(test::write_uneven_bezier_face(test::temp_dir()));
  const std::vector<EdgeReport> edges = m.continuity();
  ASSERT_EQ(edges.size(), 4u);
  int beziers = 0;
  for (const EdgeReport& e : edges) {
    SCOPED_TRACE("edge " + std::to_string(e.edge));
    EXPECT_EQ(e.continuity, EdgeClass::Boundary);
    EXPECT_EQ(e.faces, std::vector<int>{1});
    EXPECT_EQ(e.surfaces, std::vector<std::string>{"extrusion"});
    EXPECT_NEAR(e.length, 1.0, kIntegrated);
    if (e.curve != "bezier") {
      EXPECT_EQ(e.curve, "line");  // the sides, along z
      continue;
    }
    ++beziers;
    const double z = e.start.z;
    expect_near(e.start, {0, 0, z}, kExact, "start");
    expect_near(e.end, {1, 0, z}, kExact, "end");
    expect_near(e.midpoint, {0.5, 0, z}, kIntegrated, "midpoint");
  }
  EXPECT_EQ(beziers, 2);
}

}  // namespace
}  // namespace cs::cad
