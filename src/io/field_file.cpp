#include "cs/io/field_file.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include <pugixml.hpp>

#include <cs/flow/time_series.h>

#include "cs/io/file_extension.h"
#include "cs/io/io_error.h"

namespace cs::io {
namespace fs = std::filesystem;

flow::GridField grid_vector_field(const GridData& g, const fs::path& file) {
  const GridArray* v = g.vectors();
  if (!v) throw IoError(file, "has no vector array (3 components) in its point data");
  for (int a = 0; a < 3; ++a)
    if (g.dims[a] < 2) throw IoError(file, "a field grid needs at least 2 samples an axis");
  std::vector<flow::Vec3> vectors(g.points());
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    vectors[i] = {v->values[3 * i], v->values[3 * i + 1], v->values[3 * i + 2]};
    if (!std::isfinite(vectors[i].x) || !std::isfinite(vectors[i].y) || !std::isfinite(vectors[i].z))
      throw IoError(file, "vector '" + v->name + "' is not finite at point " + std::to_string(i));
  }
  std::vector<unsigned char> mask;
  if (const GridArray* m = g.mask()) {
    mask.resize(g.points());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = m->values[i] != 0 ? 1 : 0;
  }
  const std::string name = file.stem().string();
  if (!g.axes[0].empty()) return flow::GridField(g.axes, std::move(vectors), std::move(mask), name);
  return flow::GridField(g.origin, g.spacing, g.dims, std::move(vectors), std::move(mask), name);
}

namespace {

// A grid read as a field, and what it holds (its vectors and mask).
struct Step {
  std::shared_ptr<const flow::VectorField> field;
  double bytes = 0;
};

Step read_step(const fs::path& file, const ReadPolicy& policy) {
  const GridData g = read_grid(file, policy);
  // The field's vectors and mask beside the grid's floats.
  const double points = static_cast<double>(g.points()), field = points * (sizeof(flow::Vec3) + 1);
  double grid = 0;
  for (const GridArray& a : g.arrays) grid += static_cast<double>(a.values.size()) * sizeof(float);
  check_budget(file, "the field (" + std::to_string(g.points()) + " vectors)", grid + field, policy);
  return {std::make_shared<flow::GridField>(grid_vector_field(g, file)), field};
}

// The series' steps share the budget: each is read with what the ones before it left. A
// member that cannot be read is named within the series the user gave ("run.pvd: member
// 'U_3.vti': no such file").
class SeriesBudget {
 public:
  SeriesBudget(const fs::path& series, const ReadPolicy& policy)
      : series_(series), left_(policy), budget_(policy.memory_budget) {}
  std::shared_ptr<const flow::VectorField> read(const fs::path& file) {
    Step s;
    try {
      s = read_step(file, left_);
    } catch (const IoError& e) {
      std::string problem = e.what();
      if (const std::string prefix = file.string() + ": "; problem.rfind(prefix, 0) == 0) problem.erase(0, prefix.size());
      // Over what the steps before it left: the budget the user gave is named, and what is left of it.
      const std::string over = "over the memory budget of " + memory_size_text(left_.memory_budget);
      if (const std::size_t at = problem.find(over); at != std::string::npos && steps_ > 0)
        problem.replace(at, over.size(), "over the " + memory_size_text(left_.memory_budget) + " that the " +
                                             std::to_string(steps_) + " step(s) before it left of the memory budget of " +
                                             memory_size_text(budget_));
      const fs::path folder = series_.parent_path().empty() ? fs::path(".") : series_.parent_path();
      throw IoError(series_, "member '" + file.lexically_relative(folder).string() + "': " + problem);
    }
    left_.memory_budget -= std::min(left_.memory_budget, static_cast<std::size_t>(s.bytes));
    ++steps_;
    return std::move(s.field);
  }

 private:
  fs::path series_;
  ReadPolicy left_;
  std::size_t budget_;
  int steps_ = 0;
};

std::shared_ptr<const flow::VectorField> series(std::vector<flow::TimeSeriesField::Step> steps, const fs::path& file) {
  if (steps.size() < 2)
    throw IoError(file, "is a time series of " + std::to_string(steps.size()) +
                            " step(s); an unsteady field needs at least 2 (read a single step as a steady field)");
  std::sort(steps.begin(), steps.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  for (std::size_t i = 1; i < steps.size(); ++i)
    if (!(steps[i].time > steps[i - 1].time)) throw IoError(file, "has two steps at time " + std::to_string(steps[i].time));
  try {
    return std::make_shared<flow::TimeSeriesField>(std::move(steps), file.stem().string());
  } catch (const std::invalid_argument& e) {
    throw IoError(file, e.what());
  }
}

std::shared_ptr<const flow::VectorField> read_pvd(const fs::path& file, const ReadPolicy& policy) {
  const std::string bytes = read_file_bytes(file, policy);
  pugi::xml_document doc;
  if (const auto r = doc.load_buffer(bytes.data(), bytes.size()); !r)
    throw IoError(file, std::string("is not valid XML: ") + r.description());
  const pugi::xml_node collection = doc.child("VTKFile").child("Collection");
  if (!collection || std::string(doc.child("VTKFile").attribute("type").as_string()) != "Collection")
    throw IoError(file, "is not a ParaView collection (no <VTKFile type=\"Collection\">)");
  std::vector<flow::TimeSeriesField::Step> steps;
  SeriesBudget budget(file, policy);
  for (const pugi::xml_node d : collection.children("DataSet")) {
    if (d.attribute("part").as_int(0) != 0) continue;  // parts of one time: the first is read
    const char* name = d.attribute("file").as_string(nullptr);
    const pugi::xml_attribute t = d.attribute("timestep");
    if (!name || !t) throw IoError(file, "has a DataSet without a file or timestep");
    const double time = t.as_double(NAN);
    if (!std::isfinite(time)) throw IoError(file, std::string("has a DataSet with timestep '") + t.as_string() + "'");
    steps.push_back({time, budget.read(resolve_reference(file, name, "member", policy))});
  }
  return series(std::move(steps), file);
}

bool is_pattern(const fs::path& file) { return file.filename().string().find('#') != std::string::npos; }

std::shared_ptr<const flow::VectorField> read_pattern(const fs::path& pattern, const TimeSeriesOptions& o,
                                                      const ReadPolicy& policy) {
  if (!(o.time_step > 0) || !std::isfinite(o.time_step)) throw IoError(pattern, "the time step must be positive");
  const std::string name = pattern.filename().string();
  const auto first = name.find('#'), last = name.rfind('#');
  if (name.substr(first, last - first + 1).find_first_not_of('#') != std::string::npos)
    throw IoError(pattern, "a pattern has one run of '#' for the step number");
  const std::regex re(std::regex_replace(name.substr(0, first), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                      "([0-9]{" + std::to_string(last - first + 1) + ",})" +
                      std::regex_replace(name.substr(last + 1), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)"));
  const fs::path dir = pattern.parent_path().empty() ? fs::path(".") : pattern.parent_path();
  std::map<long long, fs::path> numbered;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string f = entry.path().filename().string();
    if (std::regex_match(f, m, re)) numbered[std::stoll(m[1].str())] = entry.path();
  }
  if (ec) throw IoError(pattern, "its folder cannot be listed: " + ec.message());
  if (numbered.empty()) throw IoError(pattern, "no file matches the pattern");
  std::vector<flow::TimeSeriesField::Step> steps;
  SeriesBudget budget(pattern, policy);
  for (const auto& [n, f] : numbered) {
    // Matched names lie in the pattern's folder; a link among them may lead out of it.
    const fs::path step = resolve_reference(pattern, f.filename().string(), "member", policy);
    steps.push_back({static_cast<double>(n) * o.time_step, budget.read(step)});
  }
  return series(std::move(steps), pattern);
}

}  // namespace

bool is_field_file(const fs::path& file) {
  return is_grid_file(file) || lower_extension(file) == ".pvd" || is_pattern(file);
}

std::shared_ptr<const flow::VectorField> read_vector_field(const fs::path& file, const TimeSeriesOptions& options,
                                                         const ReadPolicy& policy) {
  if (is_pattern(file)) return read_pattern(file, options, policy);
  if (lower_extension(file) == ".pvd") return read_pvd(file, policy);
  return read_step(file, policy).field;
}

}  // namespace cs::io
