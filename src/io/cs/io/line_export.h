#pragma once
// Field lines out: CSV (one row a point) and VTK XML PolyData (.vtp, ASCII) for ParaView.
#include <filesystem>
#include <vector>

#include <cs/flow/integrate.h>

namespace cs::io {

// line,point,x,y,z,t,vx,vy,vz,speed,end_backward,end_forward: the header, then one row a
// point (the velocity columns empty for a line without velocities). Written atomically;
// throws IoError.
void write_lines_csv(const std::filesystem::path& file, const std::vector<flow::FieldLine>& lines);

// One polyline a field line, with the arrays ParaView's StreamTracer gives its lines where
// we have them. Point data: "time" (the integration time), "tangent" (unit, Float32), and,
// where every line carries its velocities (the tracers' lines do), "Velocity" (the field's
// vector, 3 components) and "speed" (its length). Cell data: "steps";
// "ReasonForTermination" (vtk_reason_for_termination of the forward end, or of the backward
// end of a line traced only backward: what StreamTracer reports for a line from its seed);
// "BackwardReasonForTermination" (the backward end's where the line was traced backward,
// else 0; StreamTracer would make that half a line of its own); "end_forward" and
// "end_backward" (strings: flow::to_string of each end, empty where not traced). Written
// atomically; throws IoError.
void write_lines_vtp(const std::filesystem::path& file, const std::vector<flow::FieldLine>& lines);

// vtkStreamTracer's ReasonForTermination code for an end. Where VTK has the reason, its code:
// domain-exit and masked 1 (OUT_OF_DOMAIN: VTK knows no masks, and a body is a hole in a
// solver's mesh, which VTK reports as leaving the domain), step-too-small 3
// (UNEXPECTED_VALUE: the integrator could not take a step), max-length 4 (OUT_OF_LENGTH),
// max-steps 5 (OUT_OF_STEPS), stagnation 6 (STAGNATION). time-end (pathlines, which
// StreamTracer does not trace) is 7, the first code after VTK's fixed ones, where its custom
// termination reasons begin.
[[nodiscard]] int vtk_reason_for_termination(flow::Termination t);

}  // namespace cs::io
