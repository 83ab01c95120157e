// Vector fields (built in, from files, or a numpy grid) and their lines: streamlines,
// pathlines and streaklines with the command line's seeding and integration keywords.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include <cs/flow/analytic_fields.h>

#include "arrays.h"
#include "bindings.h"
#include "keywords.h"
#include "watch.h"

namespace cs::py {
namespace {

struct Field {
  std::shared_ptr<const flow::VectorField> field;
};

struct Line {
  py::array_t<double> points, times;
  std::size_t seed_index = 0;
  std::string forward_end, backward_end;  // why each end stopped ("" where not integrated)
  double length = 0;
  int steps = 0;
};

Field grid_field(const py::handle& array, const py::handle& spacing, const py::handle& origin, const std::string& name) {
  const Doubles a = doubles_of(array, "grid_field: expected an (nx, ny, nz, 3) array of numbers");
  if (a.ndim() != 4 || a.shape(3) != 3) throw py::value_error("grid_field: expected an (nx, ny, nz, 3) array");
  const glm::ivec3 dims(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), static_cast<int>(a.shape(2)));
  if (dims.x < 2 || dims.y < 2 || dims.z < 2) throw py::value_error("grid_field: at least 2 samples an axis");
  const flow::Vec3 s = vec3_of(spacing, "spacing"), o = vec3_of(origin, "origin");
  if (!(s.x > 0 && s.y > 0 && s.z > 0)) throw py::value_error("spacing: must be positive");
  const auto v = a.unchecked<4>();
  std::vector<flow::Vec3> values(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const flow::Vec3 u(v(x, y, z, 0), v(x, y, z, 1), v(x, y, z, 2));
        if (!std::isfinite(u.x) || !std::isfinite(u.y) || !std::isfinite(u.z))
          throw py::value_error("grid_field: the vector at [" + std::to_string(x) + ", " + std::to_string(y) + ", " +
                                std::to_string(z) + "] is not finite");
        values[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x] = u;
      }
  return {std::make_shared<flow::GridField>(o, s, dims, std::move(values), std::vector<unsigned char>{}, name)};
}

Field named_field(const std::string& name, const py::dict& kwargs) {
  scene::SceneRequest r;
  apply_keywords(r, kwargs, {}, "field", {scene::Group::Flow, scene::Group::Files});
  Field f;
  Worker worker;
  run_watched(worker, py::none(), [&](scene::Reporter& reporter) { f.field = r.flow.field(name, reporter, scene::read_policy(r)); });
  return f;
}

std::vector<Line> trace(const Field& field, const py::handle& seeds, const py::dict& kwargs, const py::object& progress) {
  scene::SceneRequest r;
  apply_keywords(r, kwargs, {}, "streamlines", {scene::Group::Flow, scene::Group::Study});
  if (r.seed >= 0) r.flow.seed = r.seed;  // seed= is the table's --seed (render's too)
  if (!seeds.is_none()) {
    const Doubles s = rows(seeds, "seeds", 3);
    const auto ss = s.unchecked<2>();
    for (py::ssize_t i = 0; i < ss.shape(0); ++i) r.flow.seed_points.emplace_back(ss(i, 0), ss(i, 1), ss(i, 2));
    if (r.flow.seed_points.empty()) throw py::value_error("seeds: no seed points");
  }
  std::vector<flow::FieldLine> lines;
  Worker worker;
  run_watched(worker, progress, [&](scene::Reporter& reporter) { lines = r.flow.trace(*field.field, reporter); });
  std::vector<Line> out;
  for (const flow::FieldLine& l : lines) {
    Line o;
    o.points = py::array_t<double>({static_cast<py::ssize_t>(l.points.size()), py::ssize_t{3}});
    auto p = o.points.mutable_unchecked<2>();
    for (std::size_t i = 0; i < l.points.size(); ++i)
      for (int c = 0; c < 3; ++c) p(static_cast<py::ssize_t>(i), c) = l.points[i][c];
    o.times = py::array_t<double>(static_cast<py::ssize_t>(l.times.size()), l.times.data());
    o.seed_index = l.seed_index;
    if (l.direction != flow::Direction::Backward) o.forward_end = flow::to_string(l.forward_end);
    if (l.direction != flow::Direction::Forward) o.backward_end = flow::to_string(l.backward_end);
    o.length = l.length();
    o.steps = l.steps;
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace

void bind_flow(py::module_& m) {
  py::class_<Field>(m, "Field", "A vector field: built in, read from a file, or sampled on a grid.")
      .def_property_readonly("name", [](const Field& f) { return f.field->name(); })
      .def_property_readonly("steady", [](const Field& f) { return f.field->steady(); })
      .def_property_readonly("domain",
                             [](const Field& f) {
                               const geom::Bounds b = f.field->domain();
                               return py::make_tuple(py::make_tuple(b.lo.x, b.lo.y, b.lo.z), py::make_tuple(b.hi.x, b.hi.y, b.hi.z));
                             })
      .def("__call__",
           [](const Field& f, const std::vector<double>& p, double t) -> py::object {
             if (p.size() != 3) throw py::value_error("expected a point x, y, z");
             const auto u = f.field->at({p[0], p[1], p[2]}, t);
             if (!u) return py::none();
             return py::make_tuple(u->x, u->y, u->z);
           },
           py::arg("point"), py::arg("time") = 0.0, "The vector at a point (None outside the domain)")
      .def("__repr__", [](const Field& f) { return "<cycleshade.Field '" + f.field->name() + "'>"; });
  py::class_<Line>(m, "Line", "One traced line, from its backward end through its seed to its forward end.")
      .def_readonly("points", &Line::points, "(n, 3) float64")
      .def_readonly("times", &Line::times, "(n,) float64: the integration time at each point")
      .def_readonly("seed_index", &Line::seed_index)
      .def_readonly("forward_end", &Line::forward_end, "Why the forward integration stopped ('' if not done)")
      .def_readonly("backward_end", &Line::backward_end, "Why the backward integration stopped ('' if not done)")
      .def_readonly("length", &Line::length)
      .def_readonly("steps", &Line::steps)
      .def("__len__", [](const Line& l) { return l.points.shape(0); })
      .def("__repr__", [](const Line& l) {
        return "<cycleshade.Line " + std::to_string(l.points.shape(0)) + " points, ends " +
               (l.backward_end.empty() ? "-" : l.backward_end) + " / " + (l.forward_end.empty() ? "-" : l.forward_end) + ">";
      });
  m.def("_grid_field", &grid_field, py::arg("array"), py::arg("spacing"), py::arg("origin"), py::arg("name"));
  m.def("_field", &named_field, py::arg("name"), py::arg("kwargs"));
  m.def("_trace", &trace, py::arg("field"), py::arg("seeds"), py::arg("kwargs"), py::arg("progress") = py::none());
  m.def("builtin_field_names", &flow::builtin_field_names);
}

}  // namespace cs::py
