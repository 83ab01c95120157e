// Files written by VTK itself, read by our grid readers; unstructured grids read and located
// through the ugrid module; the motorbike case's solver cells against its README.
#include <cs/io/field_file.h>
#include <cs/io/io_error.h>
#include <cs/flow/surface_flow.h>
#include <cs/ugrid/surface_file.h>
#include <cs/ugrid/unstructured_field.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellSizeFilter.h>
#include <vtkRectilinearGrid.h>
#include <vtkRectilinearGridWriter.h>
#include <vtkStructuredPointsWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "cell_volume.h"
#include "support/temp_dir.h"
#include "support/require.h"

namespace cs {
namespace {
namespace fs = std::filesystem;

flow::Vec3 linear(const flow::Vec3& p) { return {p.y + 2 * p.z, 1 - p.x, 0.5 * p.x + p.y}; }

vtkNew<vtkFloatArray> vectors_at(vtkDataSet& d) {
  vtkNew<vtkFloatArray> u;
  u->SetName("U");
  u->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < d.GetNumberOfPoints(); ++i) {
    double x[3];
    d.GetPoint(i, x);
    const flow::Vec3 v = linear({x[0], x[1], x[2]});
    u->InsertNextTuple3(v.x, v.y, v.z);
  }
  return u;
}

void expect_linear(const flow::VectorField& f, const std::vector<flow::Vec3>& at, double tolerance, const std::string& what) {
  for (const flow::Vec3& p : at) {
    const auto v = f.at(p, 0);
    ASSERT_TRUE(v) << what << " at " << p.x << "," << p.y << "," << p.z;
    EXPECT_LT(glm::length(*v - linear(p)), tolerance) << what;
  }
}

TEST(VtkInterop, ImageDataWrittenByVtkInEveryModeIsReadAlike) {
  const fs::path dir = test::temp_dir();
  vtkNew<vtkImageData> image;
  image->SetDimensions(9, 5, 4);
  image->SetOrigin(-1, 0.5, 2);
  image->SetSpacing(0.25, 0.5, 1);
  image->GetPointData()->SetVectors(vectors_at(*image));
  const std::vector<flow::Vec3> probes{{-0.9, 0.6, 2.1}, {0.7, 2.4, 4.9}, {0.0, 1.3, 3.3}};
  int files = 0;
  for (int mode : {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended})
    for (bool zlib : {false, true})
      for (bool header64 : {false, true})
        for (bool raw : {false, true}) {
          if (mode != vtkXMLWriter::Appended && raw) continue;
          vtkNew<vtkXMLImageDataWriter> w;
          w->SetInputData(image);
          w->SetDataMode(mode);
          w->SetEncodeAppendedData(!raw);
          w->SetHeaderType(header64 ? vtkXMLWriter::UInt64 : vtkXMLWriter::UInt32);
          w->SetBlockSize(64);  // several compressed blocks
          if (zlib) w->SetCompressorTypeToZLib();
          else w->SetCompressorTypeToNone();
          const fs::path f = dir / ("m" + std::to_string(mode) + (zlib ? "z" : "") + (header64 ? "64" : "") + (raw ? "raw" : "") + ".vti");
          w->SetFileName(f.c_str());
          ASSERT_EQ(w->Write(), 1);
          expect_linear(*io::read_vector_field(f), probes, 1e-5, f.filename().string());
          ++files;
        }
  EXPECT_EQ(files, 16);
  for (int binary : {0, 1}) {
    vtkNew<vtkStructuredPointsWriter> w;
    w->SetInputData(image);
    if (binary) w->SetFileTypeToBinary();
    const fs::path f = dir / ("legacy" + std::to_string(binary) + ".vtk");
    w->SetFileName(f.c_str());
    ASSERT_EQ(w->Write(), 1);
    expect_linear(*io::read_vector_field(f), probes, 1e-5, f.filename().string());
  }
}

TEST(VtkInterop, RectilinearGridWrittenByVtk) {
  const fs::path dir = test::temp_dir();
  vtkNew<vtkRectilinearGrid> g;
  g->SetDimensions(4, 3, 3);
  vtkNew<vtkDoubleArray> x, y, z;
  for (double v : {0.0, 0.1, 0.5, 2.0}) x->InsertNextValue(v);
  for (double v : {-1.0, 0.0, 3.0}) y->InsertNextValue(v);
  for (double v : {0.0, 0.2, 0.3}) z->InsertNextValue(v);
  g->SetXCoordinates(x);
  g->SetYCoordinates(y);
  g->SetZCoordinates(z);
  g->GetPointData()->SetVectors(vectors_at(*g));
  for (int binary : {0, 1}) {
    vtkNew<vtkRectilinearGridWriter> w;
    w->SetInputData(g);
    if (binary) w->SetFileTypeToBinary();
    const fs::path f = dir / ("rect" + std::to_string(binary) + ".vtk");
    w->SetFileName(f.c_str());
    ASSERT_EQ(w->Write(), 1);
    expect_linear(*io::read_vector_field(f), {{0.05, -0.5, 0.1}, {1.9, 2.9, 0.25}}, 1e-5, f.filename().string());
  }
}

// A unit cube split into every cell type foamToVTK writes: a hexahedron below, and above it
// a wedge, a pyramid and tetrahedra; plus, optionally, a flat (zero-volume) tetrahedron.
vtkNew<vtkUnstructuredGrid> mixed_cells(bool with_degenerate) {
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  for (double z : {0.0, 1.0, 2.0})
    for (double y : {0.0, 1.0})
      for (double x : {0.0, 1.0}) pts->InsertNextPoint(x, y, z);
  pts->InsertNextPoint(0.5, 0.5, 2.0);  // 12: a point on the top face
  g->SetPoints(pts);
  const auto id = [](int x, int y, int z) { return static_cast<vtkIdType>(x + 2 * y + 4 * z); };
  vtkIdType hex[8] = {id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0), id(0, 0, 1), id(1, 0, 1), id(1, 1, 1), id(0, 1, 1)};
  g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  // The upper cube, x < y half: a wedge (prism) along x.
  vtkIdType wedge[6] = {id(0, 0, 1), id(0, 1, 1), id(0, 1, 2), id(1, 0, 1), id(1, 1, 1), id(1, 1, 2)};
  g->InsertNextCell(VTK_WEDGE, 6, wedge);
  // The other half of the upper cube (the prism under the plane through y=0 and z=2 edges):
  // a pyramid on the x = 1... keep it simple: tetrahedra filling the prism y <= z - 1.
  vtkIdType t1[4] = {id(0, 0, 1), id(1, 0, 1), id(1, 1, 2), id(0, 0, 2)};
  vtkIdType t2[4] = {id(1, 0, 1), id(1, 0, 2), id(1, 1, 2), id(0, 0, 2)};
  vtkIdType t3[4] = {id(0, 0, 2), id(0, 1, 2), id(1, 1, 2), id(0, 0, 1)};
  g->InsertNextCell(VTK_TETRA, 4, t1);
  g->InsertNextCell(VTK_TETRA, 4, t2);
  g->InsertNextCell(VTK_TETRA, 4, t3);
  // A pyramid on top of the hexahedron's neighbour would leave the cube; one stands on the
  // top face instead, its apex above it.
  pts->InsertNextPoint(0.5, 0.5, 2.5);  // 13
  vtkIdType pyramid[5] = {id(0, 0, 2), id(1, 0, 2), id(1, 1, 2), id(0, 1, 2), 13};
  g->InsertNextCell(VTK_PYRAMID, 5, pyramid);
  if (with_degenerate) {
    vtkIdType flat[4] = {id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0)};  // four points in one plane
    g->InsertNextCell(VTK_TETRA, 4, flat);
  }
  g->GetPointData()->SetVectors(vectors_at(*g));
  return g;
}

TEST(VtkInterop, UnstructuredCellsOfEveryTypeInterpolateExactly) {
  const fs::path dir = test::temp_dir();
  const auto g = mixed_cells(false);
  vtkNew<vtkXMLUnstructuredGridWriter> xml;
  xml->SetInputData(g);
  xml->SetFileName((dir / "mixed.vtu").c_str());
  ASSERT_EQ(xml->Write(), 1);
  vtkNew<vtkUnstructuredGridWriter> legacy;
  legacy->SetInputData(g);
  legacy->SetFileTypeToBinary();
  legacy->SetFileName((dir / "mixed.vtk").c_str());
  ASSERT_EQ(legacy->Write(), 1);
  for (const char* name : {"mixed.vtu", "mixed.vtk"}) {
    EXPECT_TRUE(ugrid::is_unstructured_file(dir / name));
    const auto f = ugrid::UnstructuredField::read(dir / name);
    EXPECT_EQ(f->summary().cells, 6u);
    EXPECT_EQ(f->summary().degenerate, 0u);
    EXPECT_EQ(f->summary().cells_by_type.at("vtkTetra"), 3u);
    // Linear fields are exact in every cell type (tetra: linear; hexahedron, wedge,
    // pyramid: their shape functions reproduce linear functions).
    expect_linear(*f, {{0.3, 0.6, 0.2}, {0.2, 0.7, 1.5}, {0.9, 0.1, 1.05}, {0.5, 0.5, 2.2}, {0.1, 0.9, 1.9}}, 1e-5, name);
    EXPECT_FALSE(f->at({0.5, 0.5, -0.1}, 0));
    EXPECT_FALSE(f->at({0.05, 0.05, 2.4}, 0));  // in the bounds, in no cell
    const flow::GridField r = f->resample({5, 5, 11});
    expect_linear(r, {{0.3, 0.6, 0.2}, {0.2, 0.7, 1.5}}, 1e-5, std::string(name) + " resampled");
  }
  EXPECT_FALSE(ugrid::is_unstructured_file(dir / "nothere.vti"));
}

TEST(VtkInterop, DegenerateAndBrokenUnstructuredGridsAreNamed) {
  const fs::path dir = test::temp_dir();
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(mixed_cells(true));
  w->SetFileName((dir / "flat.vtu").c_str());
  ASSERT_EQ(w->Write(), 1);
  const auto f = ugrid::UnstructuredField::read(dir / "flat.vtu");
  EXPECT_EQ(f->summary().degenerate, 1u);
  expect_linear(*f, {{0.3, 0.6, 0.2}}, 1e-5, "beside the flat cell");
  const auto error_of = [](const fs::path& file, const std::string& array = "") {
    try {
      (void)ugrid::UnstructuredField::read(file, array);
    } catch (const io::IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(dir / "flat.vtu", "p").find("no point array 'p'"), std::string::npos);
  std::string bytes = io::read_file_bytes(dir / "flat.vtu");
  std::ofstream(dir / "cut.vtu", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_NE(error_of(dir / "cut.vtu").find("cut.vtu: VTK could not read it"), std::string::npos);
  std::ofstream(dir / "empty.vtu").close();
  EXPECT_NE(error_of(dir / "empty.vtu").find("is empty"), std::string::npos);
}

TEST(VtkInterop, OurCellVolumesAreThoseOfVtksCellSizeFilter) {
  // The mixed cells, the flat tetrahedron, and the cells taken by VTK's own triangulation:
  // a voxel of 1 x 2 x 3 and a quadratic tetrahedron (its edge nodes at the midpoints); a
  // triangle is no volume at all.
  const auto g = mixed_cells(true);
  vtkPoints* pts = g->GetPoints();
  const vtkIdType base = pts->GetNumberOfPoints();
  for (double z : {0.0, 3.0})
    for (double y : {0.0, 2.0})
      for (double x : {0.0, 1.0}) pts->InsertNextPoint(x + 5, y, z);
  vtkIdType voxel[8];
  for (vtkIdType i = 0; i < 8; ++i) voxel[i] = base + i;
  g->InsertNextCell(VTK_VOXEL, 8, voxel);
  const double corner[4][3] = {{0, 0, 5}, {2, 0, 5}, {0, 3, 5}, {0, 0, 9}};
  const int edges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};  // VTK's order
  vtkIdType quadratic[10];
  for (int i = 0; i < 4; ++i) quadratic[i] = pts->InsertNextPoint(corner[i]);
  for (int e = 0; e < 6; ++e) {
    const double* a = corner[edges[e][0]];
    const double* b = corner[edges[e][1]];
    quadratic[4 + e] = pts->InsertNextPoint((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
  }
  g->InsertNextCell(VTK_QUADRATIC_TETRA, 10, quadratic);
  const vtkIdType triangle[3] = {0, 1, 2};
  g->InsertNextCell(VTK_TRIANGLE, 3, triangle);
  g->GetPointData()->SetVectors(vectors_at(*g));
  vtkNew<vtkCellSizeFilter> size;
  size->SetInputData(g);
  size->Update();
  vtkDataArray* volume = vtkDataSet::SafeDownCast(size->GetOutput())->GetCellData()->GetArray("Volume");
  ASSERT_TRUE(volume);
  ASSERT_EQ(g->GetNumberOfCells(), 10);
  for (vtkIdType c = 0; c < 9; ++c)
    EXPECT_NEAR(ugrid::cell_volume(*g, c), std::abs(volume->GetTuple1(c)), 1e-12) << "cell " << c;
  EXPECT_NEAR(ugrid::cell_volume(*g, 0), 1.0, 1e-12);     // the unit hexahedron
  EXPECT_NEAR(ugrid::cell_volume(*g, 7), 6.0, 1e-12);     // the voxel
  EXPECT_NEAR(ugrid::cell_volume(*g, 8), 4.0, 1e-12);     // 2 x 3 x 4 / 6
  EXPECT_EQ(ugrid::cell_volume(*g, 6), 0.0);              // the flat tetrahedron
  EXPECT_EQ(ugrid::cell_volume(*g, 9), 0.0);              // the triangle
  EXPECT_EQ(ugrid::count_degenerate_cells(*g), 2u);
}

TEST(VtkInterop, ReadingSaysEachStepAndStopsWhenCancelled) {
  const fs::path file = test::temp_dir() / "mixed.vtu";
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(mixed_cells(false));
  w->SetFileName(file.c_str());
  ASSERT_EQ(w->Write(), 1);
  std::vector<std::string> steps;
  std::vector<double> fractions;
  ugrid::ReadReport report;
  report.status = [&](const std::string& line) { steps.push_back(line); };
  report.progress = [&](double f) { fractions.push_back(f); };
  (void)ugrid::UnstructuredField::read(file, "", report);
  EXPECT_EQ(steps, (std::vector<std::string>{"reading mixed.vtu ...", "checking 6 cells ...", "building the cell locator ..."}));
  ASSERT_GE(fractions.size(), 2u);  // VTK's own reports, then done
  EXPECT_GT(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  // A cancel is the caller's exception, out of read() as it was thrown: from a step, and from
  // within VTK's reader (kept there, thrown once VTK has returned, not as an IoError).
  struct Stop {};
  report.status = [](const std::string& line) {
    if (line.rfind("building", 0) == 0) throw Stop{};
  };
  EXPECT_THROW((void)ugrid::UnstructuredField::read(file, "", report), Stop);
  report.status = nullptr;
  double thrown_at = -1;
  report.progress = [&](double f) {
    thrown_at = f;
    throw Stop{};
  };
  EXPECT_THROW((void)ugrid::UnstructuredField::read(file, "", report), Stop);
  EXPECT_LT(thrown_at, 1.0);
}

TEST(VtkInterop, TheMotorbikeSolverCellsMatchTheReadmeAndTheGrid) {
  const fs::path base = fs::path(CS_SOURCE_DIR) / "../shared/data/motorbike";
  if (!fs::exists(base / "near_cells.vtu")) CS_SKIP_OR_FAIL_IN_CI(base << " is not here");
  const auto f = ugrid::UnstructuredField::read(base / "near_cells.vtu");
  const auto& by = f->summary().cells_by_type;
  EXPECT_EQ(f->summary().cells, 495694u);
  EXPECT_EQ(by.at("vtkHexahedron"), 199624u);
  EXPECT_EQ(by.at("vtkPyramid"), 216498u);
  EXPECT_EQ(by.at("vtkWedge"), 9140u);
  EXPECT_EQ(by.at("vtkTetra"), 70432u);
  EXPECT_EQ(f->summary().degenerate, 0u);  // as VTK's vtkCellSizeFilter counted them
  // Upstream the flow is uniform: the cells and the resampled grid agree there.
  const auto grid = io::read_vector_field(base / "U_near_128x51x51.vti");
  for (const flow::Vec3 p : {flow::Vec3{-0.5, 0.0, 1.0}, flow::Vec3{-0.4, 0.5, 0.5}, flow::Vec3{2.5, 0.0, 1.2}}) {
    const auto a = f->at(p, 0), b = grid->at(p, 0);
    ASSERT_TRUE(a && b);
    EXPECT_LT(glm::length(*a - *b), 0.5) << p.x;  // m/s, of about 20
  }
}

TEST(VtkInterop, SurfacesWithPointVectorsCarryFlowOnTheSurface) {
  // A 4 x 4 grid of quads in z = 0 with vectors (1, 0.5, 2) at every point, written by VTK
  // as .vtp and as legacy POLYDATA: read as triangles, and the projected field's lines run
  // straight at slope 0.5.
  const fs::path dir = test::temp_dir();
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> pts;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) pts->InsertNextPoint(0.25 * i, 0.25 * j, 0);
  poly->SetPoints(pts);
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const vtkIdType q[4] = {j * 5 + i, j * 5 + i + 1, (j + 1) * 5 + i + 1, (j + 1) * 5 + i};
      quads->InsertNextCell(4, q);
    }
  poly->SetPolys(quads);
  vtkNew<vtkFloatArray> w;
  w->SetName("wallShear");
  w->SetNumberOfComponents(3);
  for (int i = 0; i < 25; ++i) w->InsertNextTuple3(1, 0.5, 2);
  poly->GetPointData()->AddArray(w);
  vtkNew<vtkXMLPolyDataWriter> xml;
  xml->SetInputData(poly);
  xml->SetFileName((dir / "wall.vtp").c_str());
  ASSERT_EQ(xml->Write(), 1);
  vtkNew<vtkPolyDataWriter> legacy;
  legacy->SetInputData(poly);
  legacy->SetFileName((dir / "wall.vtk").c_str());
  ASSERT_EQ(legacy->Write(), 1);
  for (const char* name : {"wall.vtp", "wall.vtk"}) {
    EXPECT_TRUE(ugrid::is_polydata_file(dir / name));
    const ugrid::SurfaceWithVectors s = ugrid::read_surface_with_vectors(dir / name, "wallShear");
    EXPECT_EQ(s.mesh.triangle_count(), 32u) << name;
    ASSERT_EQ(s.vectors.size(), s.mesh.positions.size());
    const flow::SurfaceField f(std::make_shared<geom::TriangleMesh>(s.mesh), s.vectors);
    flow::SurfaceTraceOptions o;
    o.step = 0.01;
    const flow::FieldLine line = flow::trace_on_surface(f, {0.2, 0.3, 0}, o);
    EXPECT_GT(line.points.size(), 50u);
    for (const flow::Vec3& p : line.points) EXPECT_NEAR(p.y, 0.3 + 0.5 * (p.x - 0.2), 1e-6) << name;
    try {
      (void)ugrid::read_surface_with_vectors(dir / name, "tau");
      ADD_FAILURE() << "a missing array must be named";
    } catch (const io::IoError& e) {
      EXPECT_NE(std::string(e.what()).find("has no point array 'tau'"), std::string::npos);
    }
  }
  EXPECT_FALSE(ugrid::is_polydata_file(dir / "mixed.vtk"));
}

}  // namespace
}  // namespace cs
