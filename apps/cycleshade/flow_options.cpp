#include "flow_options.h"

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
#if CS_HAVE_UGRID
#include <cs/ugrid/unstructured_field.h>
#endif

#include "cli_values.h"
#include "progress.h"

namespace cs::app {
void FlowOptions::add_to(CLI::App& cmd, bool with_seed) {
  cmd.add_option("--seeds", seeds_file, "Seed points, a CSV file of x,y,z lines");
  cmd.add_option("--rake", rake, "Seeds on a line: x,y,z:x,y,z:N");
  cmd.add_option("--plane", plane, "Seeds on a plane grid: origin x,y,z : edge u x,y,z : edge v x,y,z : NUxNV");
  cmd.add_option("--random", random, "N random seeds in the field's domain (default 100 when no other seeds)");
  if (with_seed) cmd.add_option("--seed", seed, "Random generator seed")->capture_default_str();
  cmd.add_option("--integrator", integrator, "rk4 (fixed step) | rk45 (Dormand-Prince, error control)")
      ->capture_default_str();
  cmd.add_option("--step", step, "RK4 step / RK45 first step, time units (default: 1/200 of the domain at the seed's speed)");
  cmd.add_option("--tolerance", tolerance, "RK45: position error per step (default 1e-6 of the domain's diagonal)");
  cmd.add_option("--max-length", max_length, "Longest line per direction (default 4 diagonals)");
  cmd.add_option("--max-steps", max_steps, "Most steps per direction")->capture_default_str();
  cmd.add_option("--direction", direction, "forward | backward | both")->capture_default_str();
  cmd.add_flag("--pathlines", pathlines, "Pathlines of an unsteady field from --t0 to --t1 (else streamlines at --t0)");
  cmd.add_option("--even", even,
                 "Evenly spaced streamlines this far apart (Jobard-Lefer in 3D), seeded by the program");
  cmd.add_option("--streaklines", streaklines,
                 "Streaklines: N particles released at each seed from --t0 to --t1, where they are at --t1");
  cmd.add_option("--t0", t0, "Start time (default 0, or a time series' first time)");
  cmd.add_option("--t1", t1, "Pathlines: end time (default 10, or a time series' last time)");
  cmd.add_option("--array", array, "The field's vector array in a .vtu (default: its active vectors)");
  cmd.add_option("--resample", resample,
                 "Unstructured grids: trace on a regular NXxNYxNZ resampling (faster) instead of the cells");
  cmd.add_option("--time-step", time_step, "Numbered field files (U_###.vti): time between step numbers")
      ->capture_default_str();
}

namespace {
std::shared_ptr<const flow::VectorField> unstructured(const std::string& name, const FlowOptions& o) {
#if CS_HAVE_UGRID
  const auto f = ugrid::UnstructuredField::read(name, o.array);
  const ugrid::GridSummary& s = f->summary();
  if (s.degenerate > 0)
    std::fprintf(stderr, "cycleshade: warning: %s: %zu of %zu cells are degenerate (zero volume) and hold no field\n",
                 name.c_str(), s.degenerate, s.cells);
  if (o.resample.empty()) return f;
  const auto [nx, ny, nz] = parse_dims("--resample", o.resample);
  return std::make_shared<flow::GridField>(f->resample({nx, ny, nz}));
#else
  (void)o;
  throw std::invalid_argument(name + ": unstructured grids need VTK, and this cycleshade was built without it "
                              "(scripts/install-deps installs it)");
#endif
}

flow::Direction parse_direction(const std::string& direction) {
  if (direction == "forward") return flow::Direction::Forward;
  if (direction == "backward") return flow::Direction::Backward;
  if (direction == "both") return flow::Direction::Both;
  throw std::invalid_argument("--direction: expected forward, backward or both, got '" + direction + "'");
}
}  // namespace

std::shared_ptr<const flow::VectorField> FlowOptions::field(const std::string& name) const {
  if (auto f = flow::builtin_field(name)) return f;
  const bool is_unstructured =
#if CS_HAVE_UGRID
      ugrid::is_unstructured_file(name);
#else
      io::lower_extension(name) == ".vtu";
#endif
  if (is_unstructured) return unstructured(name, *this);
  if (!resample.empty()) throw std::invalid_argument("--resample is for unstructured grids (.vtu), not " + name);
  if (io::is_field_file(name)) return io::read_vector_field(name, {time_step});
  if (std::filesystem::exists(name))
    throw std::invalid_argument(name + ": not a field format cycleshade reads (.vti, .vtk, .vtu, .nrrd, .nhdr, .pvd, "
                                "or a numbered pattern like U_###.vti)");
  throw std::invalid_argument("unknown field '" + name + "' (built in: " + join(flow::builtin_field_names()) +
                              "; or a .vti, .vtk, .vtu, .nrrd, .nhdr or .pvd file)");
}

std::vector<flow::Vec3> FlowOptions::seeds(const flow::VectorField& field) const {
  std::vector<flow::Vec3> out = given_seeds();
  // No seeds given: random ones in the domain, for a picture of any field without options.
  const int n = random >= 0 ? random : (out.empty() ? 100 : 0);
  if (n > 10'000'000) throw std::invalid_argument("--random: at most 10^7 seeds");
  const auto r = flow::random_in_box(field.domain(), n, static_cast<std::uint64_t>(seed));
  out.insert(out.end(), r.begin(), r.end());
  if (out.empty()) throw std::invalid_argument("no seeds (--seeds, --rake, --plane or --random)");
  return out;
}

std::vector<flow::Vec3> FlowOptions::given_seeds() const {
  std::vector<flow::Vec3> out;
  if (!seeds_file.empty()) out = io::read_points_csv(seeds_file);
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
    if (n < 1 || n > 10'000'000) throw std::invalid_argument("--rake: between 1 and 10^7 seeds");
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

flow::IntegrationOptions FlowOptions::integration(const flow::VectorField& field) const {
  flow::IntegrationOptions i;
  if (integrator == "rk4") i.integrator = flow::Integrator::Rk4;
  else if (integrator == "rk45") i.integrator = flow::Integrator::Rk45;
  else throw std::invalid_argument("--integrator: expected rk4 or rk45, got '" + integrator + "'");
  i.direction = parse_direction(direction);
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
    std::fprintf(stderr, "cycleshade: note: %s is steady: its pathlines are its streamlines\n", field.name().c_str());
  if (auto e = flow::validate(i); !e.empty()) throw std::invalid_argument(e);
  return i;
}

std::vector<flow::FieldLine> FlowOptions::trace(const flow::VectorField& field) const {
  if (even != 0) {
    if (!seeds_file.empty() || !rake.empty() || !plane.empty() || random >= 0 || streaklines > 0 || pathlines)
      throw std::invalid_argument("--even seeds the lines itself: not with --seeds, --rake, --plane, --random, --streaklines or --pathlines");
    const double diagonal = 2 * field.domain().radius();
    if (!(even > diagonal * 1e-4 && even < diagonal))
      throw std::invalid_argument("--even: between 1e-4 of the domain's diagonal and the diagonal");
    flow::EvenSpacing e;
    e.separation = even;
    e.seed = static_cast<std::uint64_t>(seed);
    return flow::evenly_spaced_lines(field, integration(field), e);
  }
  const std::vector<flow::Vec3> s = seeds(field);
  if (streaklines > 0) {
    if (pathlines) throw std::invalid_argument("--streaklines and --pathlines exclude each other");
    if (streaklines < 2 || streaklines > 1'000'000) throw std::invalid_argument("--streaklines: 2 to 10^6 releases");
    FlowOptions p = *this;
    p.pathlines = true;  // validated as pathlines: an end time after the start
    flow::IntegrationOptions i = p.integration(field);
    if (report_progress && s.size() >= 1000) i.progress = progress_printer(true, "tracing");
    return flow::streaklines(field, s, i, streaklines);
  }
  flow::IntegrationOptions i = integration(field);
  if (report_progress && s.size() >= 1000) i.progress = progress_printer(true, "tracing");
  std::vector<flow::FieldLine> lines = flow::trace_all(field, s, i);
  report_empty_lines(field.name(), lines);
  return lines;
}

std::vector<flow::FieldLine> FlowOptions::trace_on_surface(const flow::VectorField& field,
                                                           const std::vector<geom::TriangleMesh>& meshes) const {
  auto merged = std::make_shared<geom::TriangleMesh>();
  for (const geom::TriangleMesh& m : meshes) {
    const auto base = static_cast<std::uint32_t>(merged->positions.size());
    merged->positions.insert(merged->positions.end(), m.positions.begin(), m.positions.end());
    for (std::uint32_t i : m.indices) merged->indices.push_back(base + i);
  }
  geom::weld_vertices(*merged);  // parts that touch share their edges
  const double time = std::isnan(t0) ? (field.time_range() ? field.time_range()->first : 0.0) : t0;
  return trace_on(flow::SurfaceField::sampled(merged, field, time), field.name());
}

std::vector<flow::FieldLine> FlowOptions::trace_on(const flow::SurfaceField& surface, const std::string& name) const {
  if (pathlines || streaklines > 0) throw std::invalid_argument("lines on a surface are streamlines: not with --pathlines or --streaklines");
  if (integrator != "rk45") throw std::invalid_argument("lines on a surface take fixed steps (--step): --integrator does not apply");
  flow::SurfaceTraceOptions o;
  o.step = step;
  o.max_length = max_length;
  o.max_steps = max_steps;
  if (!(step >= 0) || !(max_length >= 0) || max_steps < 1)
    throw std::invalid_argument("--step and --max-length must be 0 (default) or positive, --max-steps at least 1");
  o.direction = parse_direction(direction);
  std::vector<flow::FieldLine> lines;
  if (even != 0) {
    if (!seeds_file.empty() || !rake.empty() || !plane.empty() || random >= 0)
      throw std::invalid_argument("--even seeds the lines itself: not with --seeds, --rake, --plane or --random");
    if (!(even > surface.diagonal() * 1e-4 && even < surface.diagonal()))
      throw std::invalid_argument("--even: between 1e-4 of the surface's diagonal and the diagonal");
    flow::EvenSpacing e;
    e.separation = even;
    e.seed = static_cast<std::uint64_t>(seed);
    lines = flow::evenly_spaced_on_surface(surface, o, e);
    if (lines.empty())
      std::fprintf(stderr, "cycleshade: warning: %s: no line could start: the field is zero on the surface wherever seeds were tried\n",
                   name.c_str());
  } else {
    std::vector<flow::Vec3> s = given_seeds();  // put onto the surface by the tracer
    const int n = random >= 0 ? random : (s.empty() ? 200 : 0);
    if (n > 10'000'000) throw std::invalid_argument("--random: at most 10^7 seeds");
    const auto r = flow::random_on_surface(surface.mesh(), n, static_cast<std::uint64_t>(seed));
    s.insert(s.end(), r.begin(), r.end());
    if (report_progress && s.size() >= 1000) o.progress = progress_printer(true, "tracing");
    lines = flow::trace_all_on_surface(surface, s, o);
  }
  report_empty_lines(name, lines);
  return lines;
}

void report_empty_lines(const std::string& name, const std::vector<flow::FieldLine>& lines) {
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
  std::fprintf(stderr, "cycleshade: warning: %s: %d of %zu lines ended at their seed: %s%s\n", name.c_str(), empty,
               lines.size(), reasons.c_str(), hint.c_str());
}

}  // namespace cs::app
