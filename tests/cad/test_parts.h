#pragma once
// CAD parts made in code with Open CASCADE and written to files, so that the tests know
// exactly what every face and edge is. Test-only: the program reads these files like any.
#include <filesystem>

namespace cs::test {

// An open shell: the profile below extruded 1 along z. Its faces meet as
//   plane | plane (collinear): G2     plane | arc r=1: G1     arc r=1 | arc r=1: G2
//   arc r=1 | arc r=2 (tangent): G1 (curvature 1 vs 0.5)      arc r=2 | plane: G1
//   plane | plane at 45 degrees: G0
// and every other edge is open (boundary). Written as BREP.
std::filesystem::path write_profile_shell(const std::filesystem::path& dir);

// A solid sphere (radius r at the origin) as BREP.
std::filesystem::path write_sphere(const std::filesystem::path& dir, double r);
// A solid torus (radii R, r around z at the origin) as BREP.
std::filesystem::path write_torus(const std::filesystem::path& dir, double R, double r);
// A solid truncated cone about z from z = 0 (radius r_bottom) to z = height (r_top), as BREP.
std::filesystem::path write_cone(const std::filesystem::path& dir, double r_bottom, double r_top, double height);
// A solid cylinder about z from z = 0 to z = height, as BREP.
std::filesystem::path write_cylinder(const std::filesystem::path& dir, double r, double height);
// A solid box from the origin to (dx, dy, dz), as BREP.
std::filesystem::path write_box(const std::filesystem::path& dir, double dx, double dy, double dz);
// One face: the Bezier curve with poles (0,0,0), (0.1,0,0), (1,0,0) (the segment from x = 0
// to 1, run unevenly: at its parameter's middle it is at x = 0.3) extruded 1 along z, as BREP.
std::filesystem::path write_uneven_bezier_face(const std::filesystem::path& dir);
// A box 1 x 2 x 3 as STEP, the whole solid coloured (0.8, 0.2, 0.1) and one face (0.1, 0.3, 0.9).
std::filesystem::path write_coloured_box_step(const std::filesystem::path& dir);
// A STEP file that holds only a cartesian point: no solids, no faces.
std::filesystem::path write_point_only_step(const std::filesystem::path& dir);

}  // namespace cs::test
