#include "streamlines_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <cs/flow/analytic_fields.h>
#include <cs/flow/integrate.h>
#include <cs/flow/seeding.h>
#include <cs/io/atomic_write.h>
#include <cs/io/line_export.h>
#include <cs/io/points_csv.h>

#include "cli_values.h"

namespace cs::app {
namespace fs = std::filesystem;
namespace {

struct StreamlineOptions {
  std::string field, output, seeds_file, rake, integrator = "rk45", direction = "both";
  int random = -1, max_steps = 10000;
  long long seed = 1;
  double step = 0, tolerance = 0, max_length = 0, t0 = 0, t1 = 10;
  bool pathlines = false, verbose = false;
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<flow::Vec3> make_seeds(const StreamlineOptions& o, const flow::VectorField& field) {
  std::vector<flow::Vec3> seeds;
  if (!o.seeds_file.empty()) seeds = io::read_points_csv(o.seeds_file);
  if (!o.rake.empty()) {  // x,y,z:x,y,z:n
    const auto a = o.rake.find(':'), b = o.rake.rfind(':');
    if (a == std::string::npos || a == b) throw std::invalid_argument("--rake: expected x,y,z:x,y,z:N, got '" + o.rake + "'");
    const flow::Vec3 from = parse_vec3("--rake", o.rake.substr(0, a)), to = parse_vec3("--rake", o.rake.substr(a + 1, b - a - 1));
    int n = 0;
    try {
      n = std::stoi(o.rake.substr(b + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--rake: the seed count after the last ':' is not a number");
    }
    if (n < 1 || n > 10'000'000) throw std::invalid_argument("--rake: between 1 and 10^7 seeds");
    const auto r = flow::rake(from, to, n);
    seeds.insert(seeds.end(), r.begin(), r.end());
  }
  // No seeds given: random ones in the domain, for a picture of any field without options.
  const int random = o.random >= 0 ? o.random : (seeds.empty() ? 100 : 0);
  if (random > 10'000'000) throw std::invalid_argument("--random: at most 10^7 seeds");
  const auto r = flow::random_in_box(field.domain(), random, static_cast<std::uint64_t>(o.seed));
  seeds.insert(seeds.end(), r.begin(), r.end());
  if (seeds.empty()) throw std::invalid_argument("no seeds (--seeds, --rake or --random)");
  return seeds;
}

flow::IntegrationOptions integration_options(const StreamlineOptions& o, const flow::VectorField& field) {
  flow::IntegrationOptions i;
  if (o.integrator == "rk4") i.integrator = flow::Integrator::Rk4;
  else if (o.integrator == "rk45") i.integrator = flow::Integrator::Rk45;
  else throw std::invalid_argument("--integrator: expected rk4 or rk45, got '" + o.integrator + "'");
  if (o.direction == "forward") i.direction = flow::Direction::Forward;
  else if (o.direction == "backward") i.direction = flow::Direction::Backward;
  else if (o.direction == "both") i.direction = flow::Direction::Both;
  else throw std::invalid_argument("--direction: expected forward, backward or both, got '" + o.direction + "'");
  i.step = o.step;
  i.tolerance = o.tolerance;
  i.max_length = o.max_length;
  i.max_steps = o.max_steps;
  i.pathline = o.pathlines;
  i.t0 = o.t0;
  i.t_end = o.t1;
  if (o.pathlines && field.steady())
    std::fprintf(stderr, "cycleshade: note: %s is steady: its pathlines are its streamlines\n", field.name().c_str());
  if (auto e = flow::validate(i); !e.empty()) throw std::invalid_argument(e);
  return i;
}

void run_streamlines(const StreamlineOptions& o) {
  const auto field = flow::builtin_field(o.field);
  if (!field) {
    if (fs::exists(o.field))
      throw std::invalid_argument(o.field + ": vector field files are not read yet; built-in fields: " +
                                  join(flow::builtin_field_names()));
    throw std::invalid_argument("unknown field '" + o.field + "' (built in: " + join(flow::builtin_field_names()) + ")");
  }
  const fs::path output = o.output.empty() ? fs::path(o.field + ".vtp") : fs::path(o.output);
  const std::string ext = output.extension().string();
  if (ext != ".vtp" && ext != ".csv") throw std::invalid_argument("-o: " + output.string() + ": expected .vtp or .csv");
  if (!o.seeds_file.empty()) io::ensure_not_same_file(output, o.seeds_file);
  const std::vector<flow::Vec3> seeds = make_seeds(o, *field);
  const flow::IntegrationOptions options = integration_options(o, *field);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<flow::FieldLine> lines = flow::trace_all(*field, seeds, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (ext == ".csv") io::write_lines_csv(output, lines);
  else io::write_lines_vtp(output, lines);
  std::cout << output.string() << "\n";
  if (o.verbose || ::isatty(STDERR_FILENO)) {
    std::map<std::string, int> ends;
    long long steps = 0;
    for (const auto& l : lines) {
      steps += l.steps;
      if (options.direction != flow::Direction::Backward) ++ends[flow::to_string(l.forward_end)];
      if (options.direction != flow::Direction::Forward) ++ends[flow::to_string(l.backward_end)];
    }
    std::fprintf(stderr, "%zu lines, %lld steps in %.3f s; ends:", lines.size(), steps, seconds);
    for (const auto& [why, n] : ends) std::fprintf(stderr, " %s %d", why.c_str(), n);
    std::fprintf(stderr, "\n");
  }
}

}  // namespace

void add_streamlines_command(CLI::App& parent) {
  auto o = std::make_shared<StreamlineOptions>();
  CLI::App* cmd = parent.add_subcommand("streamlines", "Integrate streamlines or pathlines of a vector field");
  cmd->add_option("FIELD", o->field, "A built-in field: " + join(flow::builtin_field_names()))->required();
  cmd->add_option("-o,--output", o->output, "Lines out: .vtp (VTK PolyData, for ParaView) or .csv (default FIELD.vtp)");
  cmd->add_option("--seeds", o->seeds_file, "Seed points, a CSV file of x,y,z lines");
  cmd->add_option("--rake", o->rake, "Seeds on a line: x,y,z:x,y,z:N");
  cmd->add_option("--random", o->random, "N random seeds in the field's domain (default 100 when no other seeds)");
  cmd->add_option("--seed", o->seed, "Random generator seed")->capture_default_str();
  cmd->add_option("--integrator", o->integrator, "rk4 (fixed step) | rk45 (Dormand-Prince, error control)")
      ->capture_default_str();
  cmd->add_option("--step", o->step, "RK4 step / RK45 first step, time units (default: 1/200 of the domain at the seed's speed)");
  cmd->add_option("--tolerance", o->tolerance, "RK45: position error per step (default 1e-6 of the domain's diagonal)");
  cmd->add_option("--max-length", o->max_length, "Longest line per direction (default 4 diagonals)");
  cmd->add_option("--max-steps", o->max_steps, "Most steps per direction")->capture_default_str();
  cmd->add_option("--direction", o->direction, "forward | backward | both")->capture_default_str();
  cmd->add_flag("--pathlines", o->pathlines, "Pathlines of an unsteady field from --t0 to --t1 (else streamlines at --t0)");
  cmd->add_option("--t0", o->t0, "Start time")->capture_default_str();
  cmd->add_option("--t1", o->t1, "Pathlines: end time")->capture_default_str();
  cmd->add_flag("-v,--verbose", o->verbose, "Report lines, steps, time and why lines ended");
  cmd->callback([o] { run_streamlines(*o); });
}

}  // namespace cs::app
