#pragma once
// Seeding and integration of field lines (`streamlines`, `render --field`, cs.streamlines):
// the field by name, the seeds, and the lines. Warnings, notes and progress go to a Reporter.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <cs/flow/even_seeding.h>
#include <cs/flow/integrate.h>
#include <cs/flow/surface_flow.h>
#include <cs/flow/vector_field.h>
#include <cs/geom/triangle_mesh.h>
#include <cs/io/read_policy.h>

#include "cs/scene/reporter.h"

namespace cs::scene {

struct FlowRequest {
  std::string seeds_file, rake, plane, integrator = "rk45", direction = "both";
  int random = -1, max_steps = 10000;
  long long seed = 1;
  double step = 0, tolerance = 0, max_length = 0;
  double t0 = NAN, t1 = NAN;  // NaN: the default (0 and 10, or a time series' range)
  double time_step = 1;
  std::string array, resample;  // unstructured grids: vector array, NXxNYxNZ resampling
  bool pathlines = false;
  int streaklines = 0;  // > 0: streaklines of this many releases per seed
  double even = 0;      // > 0: evenly spaced streamlines this far apart (instead of seeds)
  std::vector<flow::Vec3> seed_points;  // seeds given in code (the Python module), before --seeds' file

  // --seeds, --rake, --plane and --random together; 100 random seeds when none is given.
  [[nodiscard]] std::vector<flow::Vec3> seeds(const flow::VectorField& field) const;
  // --seeds, --rake and --plane alone.
  [[nodiscard]] std::vector<flow::Vec3> given_seeds() const;
  [[nodiscard]] flow::IntegrationOptions integration(const flow::VectorField& field, Reporter& reporter) const;
  // The field of that name: built in, or a file (grids, time series, unstructured grids);
  // throws std::invalid_argument or io::IoError naming the problem.
  [[nodiscard]] std::shared_ptr<const flow::VectorField> field(const std::string& name, Reporter& reporter,
                                                               const io::ReadPolicy& policy = {}) const;
  // The lines these options ask for: streamlines, pathlines or streaklines.
  [[nodiscard]] std::vector<flow::FieldLine> trace(const flow::VectorField& field, Reporter& reporter) const;
  // Lines on the surface of `meshes` (merged into one), of `field` projected onto it:
  // --seeds and --rake put onto the surface, --random N on it by area (200 when no other
  // seeds), --even D evenly spaced on it; --step, --max-length, --max-steps, --direction.
  [[nodiscard]] std::vector<flow::FieldLine> trace_on_surface(const flow::VectorField& field,
                                                              const std::vector<geom::TriangleMesh>& meshes,
                                                              Reporter& reporter) const;
  // --even's spacing, checked against the other seeding and `diagonal` (of the "domain" or
  // "surface", for the message).
  [[nodiscard]] flow::EvenSpacing even_spacing(double diagonal, const char* of) const;
  // The same on a surface field of its own (per-vertex vectors); `name` for messages.
  [[nodiscard]] std::vector<flow::FieldLine> trace_on(const flow::SurfaceField& surface, const std::string& name,
                                                     Reporter& reporter) const;
};

// A warning when lines ended at their seeds (a zero field, seeds outside the
// domain), with the reasons: an empty result says why.
void report_empty_lines(const std::string& name, const std::vector<flow::FieldLine>& lines, Reporter& reporter);

}  // namespace cs::scene
