#include "cs/scene/flow_request.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include <cs/flow/analytic_fields.h>
#include <cs/flow/even_seeding.h>
#include <cs/flow/seeding.h>
#include <cs/flow/surface_flow.h>
#include <cs/io/points_csv.h>
#include <cs/io/field_file.h>
#include <cs/io/file_extension.h>
#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>
#if CS_HAVE_UGRID
#include <cs/ugrid/unstructured_field.h>
#endif

#include "cs/scene/formats.h"

#include "cs/scene/values.h"

namespace cs::scene {
namespace {
std::shared_ptr<const flow::VectorField> unstructured(const std::string& name, const FlowRequest& o, Reporter& reporter,
                                                      const io::ReadPolicy& policy) {
#if CS_HAVE_UGRID
  // A solver's grid takes seconds: each step is said as it begins, and the read's own progress
  // is shown; a cancel between steps ends the read.
  ugrid::ReadReport report;
  report.status = [&reporter](const std::string& line) {
    if (reporter.cancelled()) throw Cancelled();
    reporter.message(Level::Status, line);
  };
  report.progress = progress_of(reporter, "reading");
  const auto f = ugrid::UnstructuredField::read(name, o.array, report, policy);
  const ugrid::GridSummary& s = f->summary();
  if (s.degenerate > 0)
    reporter.message(Level::Warning, name + ": " + std::to_string(s.degenerate) + " of " + std::to_string(s.cells) +
                                         " cells are degenerate (zero volume) and hold no field");
  if (o.resample.empty()) return f;
  const auto [nx, ny, nz] = parse_dims("--resample", o.resample);
  return std::make_shared<flow::GridField>(f->resample({nx, ny, nz}));
#else
  (void)o, (void)reporter;
  throw std::invalid_argument(name + ": unstructured grids need VTK, and this cycleshade was built without it "
                              "(scripts/install-deps installs it)");
#endif
}

// Tracing reports its progress for 1000 seeds or more (fewer finish too soon to need it),
// and is cancelled through the same callback whatever the count.
std::function<void(double)> tracing_progress(Reporter& reporter, std::size_t seeds) {
  if (seeds >= 1000) return progress_of(reporter, "tracing");
  return [&reporter](double) {
    if (reporter.cancelled()) throw Cancelled();
  };
}

// The registry's reader of a field file; a legacy .vtk file's by its dataset.
Reader field_reader(const std::string& file) {
  const Format& f = identify(file);
  if (f.extensions.front() == ".vtk" && io::legacy_vtk_dataset(file) == "UNSTRUCTURED_GRID") return Reader::Unstructured;
  return f.reader;
}

flow::Direction parse_direction(const std::string& direction) {
  if (direction == "forward") return flow::Direction::Forward;
  if (direction == "backward") return flow::Direction::Backward;
  if (direction == "both") return flow::Direction::Both;
  throw std::invalid_argument("--direction: expected forward, backward or both, got '" + direction + "'");
}
// --random: a count, or -1 (unset) for the default.
void check_random(int random) {
  if (random != -1) check_count("--random", random, 0, 10'000'000, "seeds", "", ", or -1 for the default");
}

// --streaklines: releases per seed, or 0 for none.
void check_streaklines(int streaklines) {
  if (streaklines != 0) check_count("--streaklines", streaklines, 2, 1'000'000, "releases a seed", "", ", or 0 for none");
}

void check_steps(const FlowRequest& f) {
  check_number("--step", f.step, at_least(0, "time units"), "", " (0: the default)");
  check_number("--max-length", f.max_length, at_least(0, "world units"), "", " (0: the default)");
}

}  // namespace

std::shared_ptr<const flow::VectorField> FlowRequest::field(const std::string& name, Reporter& reporter,
                                                         const io::ReadPolicy& policy) const {
  if (auto f = flow::builtin_field(name)) return f;
  const std::filesystem::path path(name);
  const bool pattern = path.filename().string().find('#') != std::string::npos;
  if (!pattern && !std::filesystem::exists(path)) {
    if (path.has_extension() || path.has_parent_path()) throw io::IoError(path, "no such file");
    throw std::invalid_argument("unknown field '" + name + "' (built in: " + join(flow::builtin_field_names()) +
                                "; or a .vti, .vtk, .vtu, .nrrd, .nhdr or .pvd file)");
  }
  const Format* named = format_of_extension(io::lower_extension(path));
  const bool field_format = named && (named->reader == Reader::Grid || named->reader == Reader::Unstructured ||
                                      named->reader == Reader::Collection);
  if (!pattern && !field_format)
    throw std::invalid_argument(name + ": not a field format cycleshade reads (.vti, .vtk, .vtu, .nrrd, .nhdr, .pvd, "
                                "or a numbered pattern like U_###.vti)");
  const Reader reader = pattern ? Reader::Grid : field_reader(name);
  if (reader == Reader::Unstructured) return unstructured(name, *this, reporter, policy);
  if (!resample.empty()) throw std::invalid_argument("--resample is for unstructured grids (.vtu), not " + name);
  if (pattern) check_number("--time-step", time_step, above(0, "time units"), "", " (between step numbers)");
  return io::read_vector_field(name, {time_step}, policy);
}

std::vector<flow::Vec3> FlowRequest::seeds(const flow::VectorField& field) const {
  std::vector<flow::Vec3> out = given_seeds();
  // No seeds given: random ones in the domain, for a picture of any field without options.
  check_random(random);
  const int n = random >= 0 ? random : (out.empty() ? 100 : 0);
  const auto r = flow::random_in_box(field.domain(), n, static_cast<std::uint64_t>(seed));
  out.insert(out.end(), r.begin(), r.end());
  if (out.empty()) throw std::invalid_argument("no seeds (--seeds, --rake, --plane or --random)");
  return out;
}

std::vector<flow::Vec3> FlowRequest::given_seeds() const {
  std::vector<flow::Vec3> out = seed_points;
  if (!seeds_file.empty()) {
    const std::vector<flow::Vec3> file = io::read_points_csv(seeds_file);
    out.insert(out.end(), file.begin(), file.end());
  }
  if (!rake.empty()) {  // x,y,z:x,y,z:n
    const auto a = rake.find(':'), b = rake.rfind(':');
    if (a == std::string::npos || a == b) throw std::invalid_argument("--rake: expected x,y,z:x,y,z:N, got '" + rake + "'");
    const flow::Vec3 from = parse_vec3("--rake", rake.substr(0, a)), to = parse_vec3("--rake", rake.substr(a + 1, b - a - 1));
    int n = 0;
    try {
      n = std::stoi(rake.substr(b + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--rake: the seed count after the last ':' is not a number");
    }
    check_count("--rake", n, 1, 10'000'000, "", "the seed count after the last ':'");
    const auto r = flow::rake(from, to, n);
    out.insert(out.end(), r.begin(), r.end());
  }
  if (!plane.empty()) {  // o:u:v:NUxNV
    std::vector<std::string> parts;
    std::stringstream ss(plane);
    for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
    if (parts.size() != 4) throw std::invalid_argument("--plane: expected x,y,z:x,y,z:x,y,z:NUxNV, got '" + plane + "'");
    const auto [nu, nv] = parse_size("--plane", parts[3]);
    if (static_cast<long long>(nu) * nv > 10'000'000) throw std::invalid_argument("--plane: at most 10^7 seeds");
    const auto g = flow::plane_grid(parse_vec3("--plane", parts[0]), parse_vec3("--plane", parts[1]),
                                    parse_vec3("--plane", parts[2]), nu, nv);
    out.insert(out.end(), g.begin(), g.end());
  }
  return out;
}

flow::IntegrationOptions FlowRequest::integration(const flow::VectorField& field, Reporter& reporter) const {
  flow::IntegrationOptions i;
  if (integrator == "rk4") i.integrator = flow::Integrator::Rk4;
  else if (integrator == "rk45") i.integrator = flow::Integrator::Rk45;
  else throw std::invalid_argument("--integrator: expected rk4 or rk45, got '" + integrator + "'");
  i.direction = parse_direction(direction);
  check_steps(*this);
  check_number("--tolerance", tolerance, at_least(0, "world units"), "", " (0: the default)");
  check_count("--max-steps", max_steps, 1, 100'000'000, "", "max steps");
  if (!std::isnan(t0)) check_number("--t0", t0, any_finite("time units"));  // NaN: the default
  if (!std::isnan(t1)) check_number("--t1", t1, any_finite("time units"));
  i.step = step;
  i.tolerance = tolerance;
  i.max_length = max_length;
  i.max_steps = max_steps;
  i.pathline = pathlines;
  // A time series covers its own times: they are the defaults, and pathlines stay inside.
  const auto range = field.time_range();
  i.t0 = std::isnan(t0) ? (range ? range->first : 0.0) : t0;
  i.t_end = std::isnan(t1) ? (range ? range->second : 10.0) : t1;
  if (range && (i.t0 < range->first || i.t0 > range->second || ((pathlines || streaklines > 0) &&
                                                              (i.t_end < range->first || i.t_end > range->second))))
    throw std::invalid_argument(field.name() + " covers the times " + format_number(range->first) + " to " +
                                format_number(range->second) + ": --t0 and --t1 must lie inside");
  if (pathlines && field.steady())
    reporter.message(Level::Note, field.name() + " is steady: its pathlines are its streamlines");
  if (auto e = flow::validate(i); !e.empty()) throw std::invalid_argument(e);
  return i;
}

flow::EvenSpacing FlowRequest::even_spacing(double diagonal, const char* of) const {
  if (!seed_points.empty() || !seeds_file.empty() || !rake.empty() || !plane.empty() || random >= 0)
    throw std::invalid_argument("--even seeds the lines itself: not with --seeds, --rake, --plane or --random");
  check_number("--even", even, exclusive(diagonal * 1e-4, diagonal, "world units"), "",
               std::string(" (1e-4 of the ") + of + "'s diagonal and the diagonal), or 0 for none");
  flow::EvenSpacing e;
  e.separation = even;
  e.seed = static_cast<std::uint64_t>(seed);
  return e;
}

std::vector<flow::FieldLine> FlowRequest::trace(const flow::VectorField& field, Reporter& reporter) const {
  check_streaklines(streaklines);
  if (even != 0) {
    if (streaklines > 0 || pathlines) throw std::invalid_argument("--even draws streamlines: not with --streaklines or --pathlines");
    return flow::evenly_spaced_lines(field, integration(field, reporter), even_spacing(2 * field.domain().radius(), "domain"));
  }
  const std::vector<flow::Vec3> s = seeds(field);
  if (streaklines > 0) {
    if (pathlines) throw std::invalid_argument("--streaklines and --pathlines exclude each other");
    FlowRequest p = *this;
    p.pathlines = true;  // validated as pathlines: an end time after the start
    flow::IntegrationOptions i = p.integration(field, reporter);
    i.progress = tracing_progress(reporter, s.size());
    return flow::streaklines(field, s, i, streaklines);
  }
  flow::IntegrationOptions i = integration(field, reporter);
  i.progress = tracing_progress(reporter, s.size());
  std::vector<flow::FieldLine> lines = flow::trace_all(field, s, i);
  report_empty_lines(field.name(), lines, reporter);
  return lines;
}

std::vector<flow::FieldLine> FlowRequest::trace_on_surface(const flow::VectorField& field,
                                                           const std::vector<geom::TriangleMesh>& meshes,
                                                           Reporter& reporter) const {
  if (meshes.empty()) throw std::invalid_argument("lines on a surface need a model with triangles (a mesh or CAD file)");
  auto merged = std::make_shared<geom::TriangleMesh>();
  for (const geom::TriangleMesh& m : meshes) {
    const auto base = static_cast<std::uint32_t>(merged->positions.size());
    merged->positions.insert(merged->positions.end(), m.positions.begin(), m.positions.end());
    for (std::uint32_t i : m.indices) merged->indices.push_back(base + i);
  }
  geom::weld_vertices(*merged);  // parts that touch share their edges
  const double time = std::isnan(t0) ? (field.time_range() ? field.time_range()->first : 0.0) : t0;
  return trace_on(flow::SurfaceField::sampled(merged, field, time), field.name(), reporter);
}

std::vector<flow::FieldLine> FlowRequest::trace_on(const flow::SurfaceField& surface, const std::string& name,
                                                   Reporter& reporter) const {
  check_streaklines(streaklines);
  if (pathlines || streaklines > 0) throw std::invalid_argument("lines on a surface are streamlines: not with --pathlines or --streaklines");
  if (integrator != "rk45") throw std::invalid_argument("lines on a surface take fixed steps (--step): --integrator does not apply");
  flow::SurfaceTraceOptions o;
  o.step = step;
  o.max_length = max_length;
  o.max_steps = max_steps;
  check_steps(*this);
  check_number("--max-steps", max_steps, at_least(1), "max steps");
  o.direction = parse_direction(direction);
  std::vector<flow::FieldLine> lines;
  if (even != 0) {
    lines = flow::evenly_spaced_on_surface(surface, o, even_spacing(surface.diagonal(), "surface"));
    if (lines.empty())
      reporter.message(Level::Warning,
                       name + ": no line could start: the field is zero on the surface wherever seeds were tried");
  } else {
    std::vector<flow::Vec3> s = given_seeds();  // put onto the surface by the tracer
    check_random(random);
    const int n = random >= 0 ? random : (s.empty() ? 200 : 0);
    const auto r = flow::random_on_surface(surface.mesh(), n, static_cast<std::uint64_t>(seed));
    s.insert(s.end(), r.begin(), r.end());
    o.progress = tracing_progress(reporter, s.size());
    lines = flow::trace_all_on_surface(surface, s, o);
  }
  report_empty_lines(name, lines, reporter);
  return lines;
}

void report_empty_lines(const std::string& name, const std::vector<flow::FieldLine>& lines, Reporter& reporter) {
  std::map<std::string, int> why;
  int empty = 0;
  for (const flow::FieldLine& l : lines) {
    if (l.points.size() > 1) continue;
    ++empty;
    ++why[flow::to_string(l.direction == flow::Direction::Backward ? l.backward_end : l.forward_end)];
  }
  if (empty == 0) return;
  std::string reasons;
  for (const auto& [w, n] : why) reasons += (reasons.empty() ? "" : ", ") + w + " " + std::to_string(n);
  const std::string hint = why.count("stagnation") ? " (the field is zero there)"
                           : why.count("domain-exit") || why.count("masked") ? " (seeds outside the domain or in masked cells)"
                                                                             : "";
  reporter.message(Level::Warning, name + ": " + std::to_string(empty) + " of " + std::to_string(lines.size()) +
                                       " lines ended at their seed: " + reasons + hint);
}

}  // namespace cs::scene
