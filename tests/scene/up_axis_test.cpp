// The up axis a scene is framed with when --up gives none: z with flow data (CFD cases are
// z up) and for CAD parts, y for meshes alone; --up always wins.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <cs/scene/scene_request.h>

#include "support/require.h"
#include "support/temp_dir.h"

namespace cs::scene {
namespace {
namespace fs = std::filesystem;

const core::Vec3 kY{0, 1, 0}, kZ{0, 0, 1};

std::string one_triangle_stl(const fs::path& dir) {
  const fs::path file = dir / "tri.stl";
  std::ofstream(file) << "solid tri\nfacet normal 0 0 1\nouter loop\nvertex 1 1 1\nvertex 2 1 1\nvertex 1 2 1\n"
                         "endloop\nendfacet\nendsolid tri\n";
  return file.string();
}

TEST(UpAxis, MeshesAloneAreYUpAndWithAFieldZUp) {
  const fs::path dir = test::temp_dir();
  SceneRequest r;
  r.model = one_triangle_stl(dir);
  EXPECT_EQ(load_scene(r).camera.up, kY) << "an STL alone says nothing: y, as other meshes";
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n";
  SceneRequest obj;
  obj.model = (dir / "tri.obj").string();
  EXPECT_EQ(load_scene(obj).camera.up, kY) << "OBJ: y by convention";
  // The same STL drawn with a field lies in the field's coordinates: z, as the field alone.
  r.field = "abc";
  r.flow.random = 3;
  EXPECT_EQ(load_scene(r).camera.up, kZ);
  r.up = "1,0,0";
  EXPECT_EQ(load_scene(r).camera.up, core::Vec3(1, 0, 0)) << "--up wins";
}

TEST(UpAxis, TheMotorbikeAndItsFieldAreZUpWithoutUp) {
  // OpenFOAM's motorBike case (../shared/data): without --up it used to lie on its side.
  const fs::path base = fs::path(CS_SOURCE_DIR) / "../shared/data/motorbike";
  if (!fs::exists(base / "surface.stl")) CS_SKIP_OR_FAIL_IN_CI(base << " is not here");
  SceneRequest r;
  r.model = (base / "surface.stl").string();
  r.field = (base / "U_near_128x51x51.vti").string();
  r.flow.rake = "-0.5,-0.3,0.5:-0.5,0.3,0.5:2";
  const geom::Scene scene = load_scene(r);
  EXPECT_EQ(scene.camera.up, kZ);
  EXPECT_EQ(scene.curves.size(), 2u);
  r.up = "0,1,0";
  EXPECT_EQ(load_scene(r).camera.up, kY) << "--up wins";
}

}  // namespace
}  // namespace cs::scene
