#pragma once
// Field lines out: CSV (one row a point) and VTK XML PolyData (.vtp, ASCII) for ParaView.
#include <filesystem>
#include <vector>

#include <cs/flow/integrate.h>

namespace cs::io {

// line,point,x,y,z,t,end_backward,end_forward: the header, then one row a point. Written
// atomically; throws IoError.
void write_lines_csv(const std::filesystem::path& file, const std::vector<flow::FieldLine>& lines);
// One polyline a field line; point data "time", cell data "steps". Written atomically.
void write_lines_vtp(const std::filesystem::path& file, const std::vector<flow::FieldLine>& lines);

}  // namespace cs::io
