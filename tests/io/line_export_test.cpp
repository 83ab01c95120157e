// The VTP export read back by VTK's own reader: the arrays ParaView's StreamTracer gives its
// lines (Velocity, speed, ReasonForTermination) against the analytic field they came from.
#include <cs/flow/integrate.h>
#include <cs/io/line_export.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include "support/temp_dir.h"

namespace cs {
namespace {

// A rigid rotation about z, (-y, x, 0), in the box [-1, 1]^3: circles of radius below 1
// stay in it, wider ones leave it.
class BoxedRotation final : public flow::VectorField {
 public:
  std::optional<flow::Vec3> at(const flow::Vec3& p, double) const override {
    if (std::abs(p.x) > 1 || std::abs(p.y) > 1 || std::abs(p.z) > 1) return std::nullopt;
    return exact(p);
  }
  static flow::Vec3 exact(const flow::Vec3& p) { return {-p.y, p.x, 0}; }
  geom::Bounds domain() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
  std::string name() const override { return "boxed-rotation"; }
};

vtkSmartPointer<vtkPolyData> read_vtp(const std::filesystem::path& file) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(file.c_str());
  r->Update();
  return r->GetOutput();
}

int cell_int(vtkPolyData& d, const char* array, vtkIdType cell) {
  vtkDataArray* a = d.GetCellData()->GetArray(array);
  return a ? static_cast<int>(a->GetTuple1(cell)) : -1;
}

std::string cell_string(vtkPolyData& d, const char* array, vtkIdType cell) {
  auto* a = vtkStringArray::SafeDownCast(d.GetCellData()->GetAbstractArray(array));
  return a ? a->GetValue(cell) : "(no array)";
}

TEST(LineExport, VtpCarriesTheFieldsVelocityAndWhyEachLineEnded) {
  const BoxedRotation field;
  flow::IntegrationOptions o;
  o.max_length = 3;  // under a turn of the radius 0.5 circle (3.14)
  // Both ways: radius 0.5 runs into the length limit each way; radius 1.13 leaves the box
  // each way; a seed outside it ends at once (its one point has no field: Velocity 0).
  std::vector<flow::FieldLine> lines = flow::trace_all(field, {{0.5, 0, 0.2}, {0.8, 0.8, 0}, {2, 0, 0}}, o);
  o.direction = flow::Direction::Forward;  // forward only: no backward end
  lines.push_back(flow::trace(field, {0.5, 0, 0}, o));
  ASSERT_EQ(lines[0].forward_end, flow::Termination::MaxLength);
  ASSERT_EQ(lines[1].backward_end, flow::Termination::DomainExit);
  const auto file = test::temp_dir() / "lines.vtp";
  io::write_lines_vtp(file, lines);

  const auto d = read_vtp(file);
  ASSERT_EQ(d->GetNumberOfLines(), 4);
  vtkDataArray* velocity = d->GetPointData()->GetArray("Velocity");
  vtkDataArray* speed = d->GetPointData()->GetArray("speed");
  ASSERT_TRUE(velocity && speed);
  EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
  EXPECT_EQ(d->GetPointData()->GetVectors(), velocity);  // the active vectors, for glyphs
  ASSERT_TRUE(d->GetPointData()->GetArray("time") && d->GetCellData()->GetArray("steps"));
  ASSERT_EQ(d->GetNumberOfPoints(), velocity->GetNumberOfTuples());
  const vtkIdType outside = d->GetNumberOfPoints() - static_cast<vtkIdType>(lines[3].points.size()) - 1;
  for (vtkIdType i = 0; i < d->GetNumberOfPoints(); ++i) {
    double p[3], v[3];
    d->GetPoint(i, p);
    velocity->GetTuple(i, v);
    const flow::Vec3 got{v[0], v[1], v[2]};
    const flow::Vec3 want = i == outside ? flow::Vec3{0} : BoxedRotation::exact({p[0], p[1], p[2]});
    // The field at the written point: the tracer's own evaluations there, printed with 17
    // digits, so only the last bits may differ.
    EXPECT_LT(glm::length(got - want), 1e-12) << "point " << i;
    EXPECT_NEAR(speed->GetTuple1(i), glm::length(got), 1e-12) << "point " << i;
  }
  // vtkStreamTracer's codes: OUT_OF_LENGTH 4, OUT_OF_DOMAIN 1; 0 where no backward end.
  EXPECT_EQ(cell_int(*d, "ReasonForTermination", 0), 4);
  EXPECT_EQ(cell_int(*d, "BackwardReasonForTermination", 0), 4);
  EXPECT_EQ(cell_int(*d, "ReasonForTermination", 1), 1);
  EXPECT_EQ(cell_int(*d, "BackwardReasonForTermination", 1), 1);
  EXPECT_EQ(cell_int(*d, "ReasonForTermination", 2), 1);
  EXPECT_EQ(cell_int(*d, "ReasonForTermination", 3), 4);
  EXPECT_EQ(cell_int(*d, "BackwardReasonForTermination", 3), 0);
  EXPECT_EQ(cell_string(*d, "end_forward", 1), "domain-exit");
  EXPECT_EQ(cell_string(*d, "end_backward", 0), "max-length");
  EXPECT_EQ(cell_string(*d, "end_forward", 3), "max-length");
  EXPECT_EQ(cell_string(*d, "end_backward", 3), "");
}

TEST(LineExport, CsvRowsCarryTheFieldsVelocityAndSpeed) {
  const BoxedRotation field;
  flow::IntegrationOptions o;
  o.max_length = 2;
  o.direction = flow::Direction::Forward;
  flow::FieldLine hand;  // a line without velocities: its velocity columns empty
  hand.points = {{0, 0, 0}, {1, 0, 0}};
  hand.times = {0, 1};
  const auto file = test::temp_dir() / "lines.csv";
  io::write_lines_csv(file, {flow::trace(field, {0.5, 0, 0}, o), hand});
  std::ifstream in(file);
  std::string row;
  std::getline(in, row);
  EXPECT_EQ(row, "line,point,x,y,z,t,vx,vy,vz,speed,end_backward,end_forward");
  int rows = 0, empty = 0;
  while (std::getline(in, row)) {
    std::vector<std::string> f;
    std::stringstream ss(row);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (row.back() == ',') f.push_back("");
    ASSERT_EQ(f.size(), 12u) << row;
    ++rows;
    if (f[0] == "1") {
      empty += f[6].empty() && f[9].empty();
      continue;
    }
    const flow::Vec3 p{std::stod(f[2]), std::stod(f[3]), std::stod(f[4])};
    const flow::Vec3 v{std::stod(f[6]), std::stod(f[7]), std::stod(f[8])};
    EXPECT_LT(glm::length(v - BoxedRotation::exact(p)), 1e-12) << row;  // 17 digits: the last bits
    EXPECT_NEAR(std::stod(f[9]), glm::length(v), 1e-12) << row;
    EXPECT_EQ(f[11], "max-length");  // a circle of radius 0.5 is longer than 2
  }
  EXPECT_GT(rows, 10);
  EXPECT_EQ(empty, 2);
}

TEST(LineExport, EveryEndHasAStreamTracerCode) {
  using T = flow::Termination;
  EXPECT_EQ(io::vtk_reason_for_termination(T::DomainExit), 1);  // OUT_OF_DOMAIN
  EXPECT_EQ(io::vtk_reason_for_termination(T::Masked), 1);      // a hole in VTK's domain
  EXPECT_EQ(io::vtk_reason_for_termination(T::StepTooSmall), 3);  // UNEXPECTED_VALUE
  EXPECT_EQ(io::vtk_reason_for_termination(T::MaxLength), 4);   // OUT_OF_LENGTH
  EXPECT_EQ(io::vtk_reason_for_termination(T::MaxSteps), 5);    // OUT_OF_STEPS
  EXPECT_EQ(io::vtk_reason_for_termination(T::Stagnation), 6);  // STAGNATION
  EXPECT_EQ(io::vtk_reason_for_termination(T::TimeEnd), 7);     // after VTK's fixed reasons
}

TEST(LineExport, LinesWithoutVelocitiesAreWrittenWithoutThem) {
  // Lines made by hand (the ParaView tests' own) carry no velocities: no Velocity array
  // rather than a wrong one.
  flow::FieldLine line;
  line.points = {{0, 0, 0}, {1, 0, 0}};
  line.times = {0, 1};
  const auto file = test::temp_dir() / "hand.vtp";
  io::write_lines_vtp(file, {line});
  const auto d = read_vtp(file);
  EXPECT_EQ(d->GetNumberOfPoints(), 2);
  EXPECT_FALSE(d->GetPointData()->GetArray("Velocity"));
  EXPECT_TRUE(d->GetPointData()->GetArray("tangent"));
}

}  // namespace
}  // namespace cs
