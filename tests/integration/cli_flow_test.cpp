// `cycleshade streamlines`: lines of the built-in fields written as VTP and CSV, and bad
// options or seed files named in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "integration/cli_run.h"
#include "support/temp_dir.h"
#include "support/require.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& f) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(f);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(CliFlow, DefaultSeedsGiveAVtpThatParaViewReads) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"streamlines", "abc", "-o", (dir / "abc.vtp").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (dir / "abc.vtp").string() + "\n");
  const std::string vtp = slurp(dir / "abc.vtp");
  EXPECT_NE(vtp.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_NE(vtp.find("NumberOfLines=\"100\""), std::string::npos);
  // The last offset is the number of points.
  const auto points_at = vtp.find("NumberOfPoints=\"") + 16;
  const long points = std::stol(vtp.substr(points_at));
  const auto offsets = vtp.find("Name=\"offsets\"");
  const auto end = vtp.find("</DataArray>", offsets);
  const std::string block = vtp.substr(offsets, end - offsets);
  const auto last_newline = block.find_last_of('\n', block.size() - 2);
  EXPECT_EQ(std::stol(block.substr(last_newline + 1)), points);
  EXPECT_GT(points, 1000);
}

TEST(CliFlow, RakeAndSeedFileAsCsvWithTheReasonsLinesEnded) {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "seeds.csv") << "x,y,z\n# a comment\n0.5,0.5,0.2\n\n0.3,0.6,0.5\n";
  const CliResult r = run_cycleshade({"streamlines", "tornado", "--seeds", (dir / "seeds.csv").string(), "--rake",
                                      "0.2,0.2,0.1:0.8,0.8,0.1:4", "--direction", "forward", "--max-length", "0.5",
                                      "-o", (dir / "t.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(dir / "t.csv");
  ASSERT_GT(rows.size(), 10u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"line", "point", "x", "y", "z", "t", "vx", "vy", "vz", "speed",
                                               "end_backward", "end_forward"}));
  int lines = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 12u) << i;
    lines = std::max(lines, std::stoi(rows[i][0]) + 1);
    const double vx = std::stod(rows[i][6]), vy = std::stod(rows[i][7]), vz = std::stod(rows[i][8]);
    EXPECT_NEAR(std::stod(rows[i][9]), std::sqrt(vx * vx + vy * vy + vz * vz), 1e-12) << i;  // speed = |v|
    EXPECT_EQ(rows[i][10], "");  // forward only
    EXPECT_TRUE(rows[i][11] == "max-length" || rows[i][11] == "domain-exit" || rows[i][11] == "stagnation" ||
                rows[i][11] == "masked")
        << rows[i][11];
  }
  EXPECT_EQ(lines, 2 + 4);
  EXPECT_EQ(rows[1][2] + "," + rows[1][3] + "," + rows[1][4], "0.5,0.5,0.20000000000000001");
}

TEST(CliFlow, PathlinesOfTheDoubleGyreEndAtTheEndTime) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"streamlines", "double-gyre", "--pathlines", "--t1", "5", "--direction", "forward",
                                      "--rake", "0.3,0.3,0:1.7,0.3,0:3", "-o", (dir / "p.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(dir / "p.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][11], "time-end");  // end_forward
  EXPECT_NEAR(std::stod(rows.back()[5]), 5.0, 1e-9);
}

TEST(CliFlow, StreaklinesOfTheDoubleGyre) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"streamlines", "double-gyre", "--streaklines", "25", "--t1", "6", "--rake",
                                      "0.9,0.2,0:1.1,0.2,0:2", "-o", (dir / "s.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(dir / "s.csv");
  ASSERT_GT(rows.size(), 40u);
  // Release times run from the newest (6) down to the oldest (0) along each line.
  EXPECT_NEAR(std::stod(rows[1][5]), 6.0, 1e-12);
  EXPECT_EQ(rows[1][11], "time-end");  // end_forward
  const CliResult both = run_cycleshade({"streamlines", "double-gyre", "--streaklines", "5", "--pathlines", "-o",
                                         (dir / "x.csv").string()});
  EXPECT_NE(both.err.find("exclude"), std::string::npos);
}

TEST(CliFlow, EvenlySpacedLines) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"streamlines", "tornado", "--even", "0.1", "-o", (dir / "e.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(dir / "e.csv");
  EXPECT_GT(std::stoi(rows.back()[0]), 10);  // more than ten lines
  const CliResult mixed = run_cycleshade({"streamlines", "tornado", "--even", "0.1", "--random", "5", "-o",
                                          (dir / "x.csv").string()});
  EXPECT_NE(mixed.exit_code, 0);
  EXPECT_NE(mixed.err.find("--even"), std::string::npos);
}

TEST(CliFlow, BadInputIsNamedInOneLine) {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "nan.csv") << "1,2,3\nnan,0,0\n";
  std::ofstream(dir / "short.csv") << "1,2\n3,4\n";
  std::ofstream(dir / "empty.csv").close();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"zebra"}, "unknown field 'zebra'"},
      {{"abc", "--rake", "1,2,3"}, "--rake"},
      {{"abc", "--rake", "1,2,3:4,5,6:x"}, "seed count"},
      {{"abc", "--seeds", (dir / "nan.csv").string()}, "line 2: non-finite"},
      {{"abc", "--seeds", (dir / "short.csv").string()}, "line 2: expected x,y,z"},
      {{"abc", "--seeds", (dir / "empty.csv").string()}, "holds no points"},
      {{"abc", "--seeds", (dir / "missing.csv").string()}, "no such file"},
      {{"abc", "--integrator", "euler"}, "--integrator"},
      {{"abc", "--max-steps", "0"}, "max steps"},
      {{"abc", "--step", "-1"}, "step"},
      {{"double-gyre", "--pathlines", "--t1", "0"}, "end time"},
      {{(dir / "nan.csv").string()}, "not a field format"},
      {{(dir / "missing.vtk").string()}, "no such file"},
  };
  for (auto [args, text] : cases) {
    args.insert(args.begin(), "streamlines");
    args.insert(args.end(), {"-o", (dir / "out.vtp").string()});
    const CliResult r = run_cycleshade(args);
    SCOPED_TRACE(args[1] + ": " + r.err);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    EXPECT_NE(r.err.find(text), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "out.vtp"));
  }
  // The seed file is never the output.
  const CliResult same = run_cycleshade({"streamlines", "abc", "--seeds", (dir / "nan.csv").string(), "-o",
                                         (dir / "nan.csv").string()});
  EXPECT_NE(same.exit_code, 0);
  EXPECT_EQ(slurp(dir / "nan.csv"), "1,2,3\nnan,0,0\n");
}


// A legacy ASCII grid of 2^3 points with the given vectors (one "x y z" string for all).
std::string legacy_grid(const std::string& vector) {
  std::string s = "# vtk DataFile Version 3.0\nf\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                  "POINT_DATA 8\nVECTORS U float\n";
  for (int i = 0; i < 8; ++i) s += vector + "\n";
  return s;
}

TEST(CliFlow, BadFieldsGetAClearMessageOrAnEmptyResultWithItsReason) {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "zero.vtk") << legacy_grid("0 0 0");
  std::ofstream(dir / "nan.vtk") << legacy_grid("1 nan 0");
  std::ofstream(dir / "far.csv") << "100,100,100\n";
  std::ofstream(dir / "one.vtk") << legacy_grid("1 0 0");
  std::ofstream(dir / "one.pvd") << R"(<VTKFile type="Collection"><Collection><DataSet timestep="0" file="one.vtk"/></Collection></VTKFile>)";
  std::ofstream(dir / "short.vti") << R"(<VTKFile type="ImageData"><ImageData WholeExtent="0 1 0 1 0 1"><Piece Extent="0 1 0 1 0 1">
<PointData><DataArray type="Float32" Name="U" NumberOfComponents="3" format="ascii">1 0 0 1 0 0</DataArray></PointData>
</Piece></ImageData></VTKFile>)";
  // One tetrahedron and a flat one (its four points in the plane z = 0).
  std::ofstream(dir / "flat.vtu") << R"(<VTKFile type="UnstructuredGrid" version="0.1"><UnstructuredGrid><Piece NumberOfPoints="5" NumberOfCells="2">
<PointData Vectors="U"><DataArray type="Float32" Name="U" NumberOfComponents="3" format="ascii">1 0 0 1 0 0 1 0 0 1 0 0 1 0 0</DataArray></PointData>
<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 0 0 1 1 1 0</DataArray></Points>
<Cells><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3 0 1 2 4</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4 8</DataArray><DataArray type="UInt8" Name="types" format="ascii">10 10</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>)";
  const auto run = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "streamlines");
    args.insert(args.end(), {"-o", (dir / "out.csv").string()});
    fs::remove(dir / "out.csv");
    return run_cycleshade(args);
  };
  // Errors: one line naming the file, nothing written.
  for (const auto& [file, text] : std::vector<std::pair<std::string, std::string>>{
           {"nan.vtk", "nan.vtk: vector 'U' is not finite at point 0"},
           {"one.pvd", "one.pvd: is a time series of 1 step(s)"},
           {"short.vti", "short.vti: array 'U' is shorter than its extent"}}) {
    const CliResult r = run({(dir / file).string()});
    SCOPED_TRACE(file + ": " + r.err);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    EXPECT_NE(r.err.find(text), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "out.csv"));
  }
  // Empty results: written, with a warning that says why.
  const CliResult zero = run({(dir / "zero.vtk").string()});
  EXPECT_EQ(zero.exit_code, 0) << zero.err;
  EXPECT_NE(zero.err.find("100 of 100 lines ended at their seed: stagnation 100 (the field is zero there)"), std::string::npos)
      << zero.err;
  const CliResult far = run({"abc", "--seeds", (dir / "far.csv").string()});
  EXPECT_EQ(far.exit_code, 0) << far.err;
  EXPECT_NE(far.err.find("1 of 1 lines ended at their seed: domain-exit 1"), std::string::npos) << far.err;
  const CliResult flat = run({(dir / "flat.vtu").string(), "--rake", "0.1,0.1,0.1:0.1,0.2,0.1:2"});
  if (flat.err.find("built without") != std::string::npos) CS_SKIP_OR_FAIL_IN_CI("no VTK in this build");
  EXPECT_EQ(flat.exit_code, 0) << flat.err;
  EXPECT_NE(flat.err.find("flat.vtu: 1 of 2 cells are degenerate"), std::string::npos) << flat.err;
}

}  // namespace
}  // namespace cs::test

namespace cs::test {
namespace {
namespace fs = std::filesystem;
TEST(CliFlowRender, FieldLinesColouredByASpeedWithHalos) {
  const fs::path dir = temp_dir();
  const fs::path png = dir / "abc.png";
  const CliResult r = run_cycleshade({"render", "--field", "abc", "--random", "30", "--colour-by", "speed", "--colour-map",
                                      "cool-warm", "--halo", "2", "--size", "160x120", "-o", png.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(png));
  EXPECT_NE(r.err.find("cool-warm speed from"), std::string::npos) << r.err;
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad{
      {{"--colour-by", "pressure"}, "--colour-by: expected none, speed or time"},
      {{"--colour-by", "speed", "--colour-map", "jet"}, "--colour-map: expected viridis, cool-warm, grey"},
      {{"--colour-by", "time", "--colour-range", "5,1"}, "--colour-range: expected lo,hi with lo < hi"},
      {{"--halo", "99"}, "halo width must be between 0 and 50"},
      {{"--halo-gap", "-1"}, "halo gap must be 0 or positive"},
  };
  for (const auto& [args, text] : bad)
    expect_one_line_error({"render", "--field", "abc", "--random", "5", "--size", "40x30"}, args,
                          {"-o", (dir / "bad.png").string()}, text, (dir / "bad.png").string());
}
}  // namespace
}  // namespace cs::test

namespace cs::test {
namespace {
namespace fs = std::filesystem;

// The cube [-1, 1]^3 as an ASCII STL, outward facets.
void write_cube_stl(const fs::path& file) {
  std::ofstream out(file);
  out << "solid cube\n";
  const auto facet = [&](std::array<std::array<int, 3>, 3> v) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (const auto& p : v) out << "   vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
    out << "  endloop\n endfacet\n";
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      // The face at coordinate `axis` = sign, as two triangles.
      std::array<std::array<int, 3>, 4> q;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      const int corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int k = 0; k < 4; ++k) {
        q[static_cast<std::size_t>(k)][static_cast<std::size_t>(axis)] = sign;
        q[static_cast<std::size_t>(k)][static_cast<std::size_t>(u)] = corners[k][0] * sign;
        q[static_cast<std::size_t>(k)][static_cast<std::size_t>(w)] = corners[k][1];
      }
      facet({q[0], q[1], q[2]});
      facet({q[0], q[2], q[3]});
    }
  out << "endsolid cube\n";
}

TEST(CliFlowSurface, LinesOnAMeshStayOnItsSurface) {
  const fs::path dir = temp_dir();
  write_cube_stl(dir / "cube.stl");
  const CliResult r = run_cycleshade({"streamlines", "tornado", "--surface", (dir / "cube.stl").string(), "--random", "20",
                                      "-o", (dir / "s.csv").string()});
  // The tornado's domain is [0, 1]^3: on the cube only the corner x, y, z >= 0 has a field.
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(dir / "s.csv");
  ASSERT_GT(rows.size(), 40u);
  int points = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double x = std::stod(rows[i][2]), y = std::stod(rows[i][3]), z = std::stod(rows[i][4]);
    const double m = std::max(std::abs(x), std::max(std::abs(y), std::abs(z)));
    EXPECT_NEAR(m, 1.0, 1e-4) << x << " " << y << " " << z;  // on a face of the cube
    ++points;
  }
  EXPECT_GT(points, 100);
  // The picture: lines on the cube over its shaded faces.
  const CliResult png = run_cycleshade({"render", (dir / "cube.stl").string(), "--field", "tornado", "--on-surface", "--even",
                                        "0.1", "--size", "120x90", "-o", (dir / "c.png").string()});
  EXPECT_EQ(png.exit_code, 0) << png.err;
  EXPECT_TRUE(fs::exists(dir / "c.png"));
  const CliResult no_model = run_cycleshade({"render", "--field", "abc", "--on-surface", "-o", (dir / "n.png").string()});
  EXPECT_NE(no_model.exit_code, 0);
  EXPECT_NE(no_model.err.find("--on-surface traces lines on a MODEL's surface"), std::string::npos) << no_model.err;
}

}  // namespace
}  // namespace cs::test

namespace cs::test {
namespace {
namespace fs = std::filesystem;

TEST(CliFlowSurface, AVtkSurfaceWithItsOwnPointVectors) {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "wall.vtk") << "# vtk DataFile Version 3.0\nwall\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
                                     "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\nPOINT_DATA 4\n"
                                     "VECTORS tau float\n1 0.5 0 1 0.5 0 1 0.5 0 1 0.5 0\n";
  const std::string wall = (dir / "wall.vtk").string();
  const CliResult r = run_cycleshade({"render", wall, "--on-surface", "--surface-vectors", "tau", "--colour-by", "speed",
                                      "--size", "80x60", "-o", (dir / "w.png").string()});
  if (r.err.find("built without") != std::string::npos) CS_SKIP_OR_FAIL_IN_CI("no VTK in this build");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "w.png"));
  // The speed along the lines is the projected vectors' (|(1, 0.5, 0)| = 1.118 everywhere).
  EXPECT_NE(r.err.find("speed from 1.11803"), std::string::npos) << r.err;
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad{
      {{wall, "--surface-vectors", "tau"}, "--surface-vectors go with --on-surface"},
      {{wall, "--on-surface", "--surface-vectors", "tau", "--field", "abc"}, "not with --field"},
      {{wall, "--on-surface", "--surface-vectors", "p"}, "wall.vtk: has no point array 'p'"},
  };
  for (const auto& [args, text] : bad)
    expect_one_line_error({"render"}, args, {"--size", "40x30", "-o", (dir / "bad.png").string()}, text,
                          (dir / "bad.png").string());
}

}  // namespace
}  // namespace cs::test

namespace cs::test {
namespace {
namespace fs = std::filesystem;
TEST(CliFlowSeeds, APlaneGridOfSeeds) {
  const fs::path dir = temp_dir();
  const CliResult r = run_cycleshade({"streamlines", "abc", "--plane", "1,1,1:2,0,0:0,3,0:3x4", "--max-length", "0.5",
                                      "-o", (dir / "p.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = csv_rows(dir / "p.csv");
  EXPECT_EQ(std::stoi(rows.back()[0]), 11);  // 3 x 4 lines, numbered from 0
  const CliResult bad = run_cycleshade({"streamlines", "abc", "--plane", "1,1,1:2,0,0:3x4", "-o", (dir / "q.csv").string()});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--plane: expected x,y,z:x,y,z:x,y,z:NUxNV"), std::string::npos) << bad.err;
}
}  // namespace
}  // namespace cs::test
