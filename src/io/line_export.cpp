#include "cs/io/line_export.h"

#include <algorithm>
#include <sstream>

#include <glm/geometric.hpp>

#include <cs/geom/polyline_tangents.h>

#include "cs/io/atomic_write.h"

namespace cs::io {

void write_lines_csv(const std::filesystem::path& file, const std::vector<flow::FieldLine>& lines) {
  std::ostringstream out;
  out.precision(17);
  out << "line,point,x,y,z,t,vx,vy,vz,speed,end_backward,end_forward\n";
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const flow::FieldLine& line = lines[l];
    const bool backward = line.direction != flow::Direction::Forward, forward = line.direction != flow::Direction::Backward;
    const std::string ends = "," + (backward ? to_string(line.backward_end) : std::string("")) + "," +
                             (forward ? to_string(line.forward_end) : std::string(""));
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      const core::Vec3& p = line.points[i];
      out << l << ',' << i << ',' << p.x << ',' << p.y << ',' << p.z << ',' << line.times[i];
      if (line.velocities.size() == line.points.size()) {
        const core::Vec3& v = line.velocities[i];
        out << ',' << v.x << ',' << v.y << ',' << v.z << ',' << glm::length(v);
      } else {
        out << ",,,,";
      }
      out << ends << '\n';
    }
  }
  write_text_atomically(file, out.str(), "CSV");
}

namespace {

// One ASCII DataArray; `values()` writes its values.
template <class Values>
void data_array(std::ostream& out, const char* type, const char* name, int components, Values values) {
  out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
  out << " format=\"ascii\">\n";
  values();
  out << "</DataArray>\n";
}

// A string as VTK's ASCII string arrays hold one: its characters' codes, then a 0.
void ascii_string(std::ostream& out, const std::string& s) {
  for (const unsigned char c : s) out << static_cast<int>(c) << ' ';
  out << "0\n";
}

}  // namespace

int vtk_reason_for_termination(flow::Termination t) {
  switch (t) {
    case flow::Termination::DomainExit:
    case flow::Termination::Masked: return 1;
    case flow::Termination::StepTooSmall: return 3;
    case flow::Termination::MaxLength: return 4;
    case flow::Termination::MaxSteps: return 5;
    case flow::Termination::Stagnation: return 6;
    case flow::Termination::TimeEnd: return 7;
  }
  return 3;
}

void write_lines_vtp(const std::filesystem::path& file, const std::vector<flow::FieldLine>& lines) {
  std::size_t points = 0;
  for (const auto& l : lines) points += l.points.size();
  const bool velocities = std::all_of(lines.begin(), lines.end(), [](const flow::FieldLine& l) {
    return l.velocities.size() == l.points.size();
  });
  std::ostringstream out;
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << lines.size()
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points>\n";
  data_array(out, "Float64", "Points", 3, [&] {
    for (const auto& l : lines)
      for (const auto& p : l.points) out << p.x << ' ' << p.y << ' ' << p.z << '\n';
  });
  out << "</Points>\n<PointData Scalars=\"time\"" << (velocities ? " Vectors=\"Velocity\"" : "") << ">\n";
  data_array(out, "Float64", "time", 1, [&] {
    for (const auto& l : lines)
      for (double t : l.times) out << t << '\n';
  });
  // The unit tangents both renderers draw curves with, as Float32 (what VTK's shaders take;
  // docs/paraview.md's lines make them the normals).
  out.precision(9);
  data_array(out, "Float32", "tangent", 3, [&] {
    for (const auto& l : lines)
      for (const auto& t : geom::polyline_tangents(l.points)) out << t.x << ' ' << t.y << ' ' << t.z << '\n';
  });
  out.precision(17);
  if (velocities) {
    data_array(out, "Float64", "Velocity", 3, [&] {
      for (const auto& l : lines)
        for (const auto& v : l.velocities) out << v.x << ' ' << v.y << ' ' << v.z << '\n';
    });
    data_array(out, "Float64", "speed", 1, [&] {
      for (const auto& l : lines)
        for (const auto& v : l.velocities) out << glm::length(v) << '\n';
    });
  }
  out << "</PointData>\n<CellData Scalars=\"steps\">\n";
  data_array(out, "Int32", "steps", 1, [&] {
    for (const auto& l : lines) out << l.steps << '\n';
  });
  const auto forward = [](const flow::FieldLine& l) { return l.direction != flow::Direction::Backward; };
  const auto backward = [](const flow::FieldLine& l) { return l.direction != flow::Direction::Forward; };
  data_array(out, "Int32", "ReasonForTermination", 1, [&] {
    for (const auto& l : lines) out << vtk_reason_for_termination(forward(l) ? l.forward_end : l.backward_end) << '\n';
  });
  data_array(out, "Int32", "BackwardReasonForTermination", 1, [&] {
    for (const auto& l : lines) out << (backward(l) ? vtk_reason_for_termination(l.backward_end) : 0) << '\n';
  });
  data_array(out, "String", "end_forward", 1, [&] {
    for (const auto& l : lines) ascii_string(out, forward(l) ? to_string(l.forward_end) : "");
  });
  data_array(out, "String", "end_backward", 1, [&] {
    for (const auto& l : lines) ascii_string(out, backward(l) ? to_string(l.backward_end) : "");
  });
  out << "</CellData>\n<Lines>\n";
  data_array(out, "Int64", "connectivity", 1, [&] {
    for (std::size_t i = 0; i < points; ++i) out << i << (i % 16 == 15 ? '\n' : ' ');
    out << '\n';
  });
  data_array(out, "Int64", "offsets", 1, [&] {
    std::size_t offset = 0;
    for (const auto& l : lines) out << (offset += l.points.size()) << '\n';
  });
  out << "</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  write_text_atomically(file, out.str(), "VTP");
}

}  // namespace cs::io
