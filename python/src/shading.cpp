// Shading parameters as preset JSON (cycleshade.Shading keeps them as a dict), and the
// model alone, vectorised: shade(normals, views, lights, shading) for people who shade
// their own data.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include <glm/geometric.hpp>

#include <cs/core/presets.h>
#include <cs/core/shading_model.h>
#include <cs/io/preset_json.h>
#include <cs/scene/values.h>

#include "arrays.h"
#include "bindings.h"

namespace cs::py {
namespace {

core::ShadingParams parse(const std::string& json) {
  try {
    return io::preset_from_json(json);
  } catch (const std::runtime_error& e) {
    throw py::value_error(e.what());
  }
}

std::string preset_json(const std::string& name) {
  if (auto p = core::preset(name)) return io::preset_to_json(*p);
  throw py::value_error("unknown preset '" + name + "' (" + scene::join(core::preset_names()) + ")");
}

Doubles vectors(const py::handle& a, const char* name, py::ssize_t n) {
  const Doubles d = doubles_of(a, std::string(name) + ": expected an (N, 3) array of numbers");
  if (d.ndim() == 1 && d.shape(0) == 3) {  // one vector for every point
    Doubles all({n, py::ssize_t{3}});
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t c = 0; c < 3; ++c) all.mutable_at(i, c) = d.at(c);
    return all;
  }
  if (d.ndim() != 2 || d.shape(1) != 3 || (n >= 0 && d.shape(0) != n))
    throw py::value_error(std::string(name) + ": expected an (N, 3) array" + (n >= 0 ? " with N = " + std::to_string(n) : std::string()) +
                          ", or one 3-vector for all");
  return d;
}

template <class Rows>
core::Vec3 unit(const Rows& a, py::ssize_t i, const char* name) {
  const core::Vec3 v(a(i, 0), a(i, 1), a(i, 2));
  const double l = glm::length(v);
  if (!(l > 0) || !std::isfinite(l)) throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] is zero or not finite");
  return v / l;
}

py::tuple shade(const py::handle& normals, const py::handle& views, const py::handle& lights, const std::string& shading,
                const py::handle& ups, const std::string& eval) {
  // N points: from the first argument given as (N, 3) rows; one point where all are one vector.
  py::ssize_t count = 1;
  for (const py::handle& h : {normals, views, lights, ups}) {
    if (h.is_none()) continue;
    const Doubles d = doubles_of(h, "expected (N, 3) arrays or 3-vectors");
    if (d.ndim() == 2) {
      count = d.shape(0);
      break;
    }
  }
  const Doubles n = vectors(normals, "normals", count);
  const Doubles v = vectors(views, "views", count), l = vectors(lights, "lights", count);
  const Doubles u = vectors(ups.is_none() ? py::cast(std::vector<double>{0, 1, 0}) : ups, "ups", count);
  if (eval != "direct" && eval != "lut") throw py::value_error("eval: expected direct or lut, got '" + eval + "'");
  const core::ShadingModel model(parse(shading), eval == "lut" ? core::Eval::Lut : core::Eval::Direct);
  Doubles colours({count, py::ssize_t{3}});
  Doubles terms({count, py::ssize_t{6}});
  const auto nn = n.unchecked<2>(), vv = v.unchecked<2>(), ll = l.unchecked<2>(), uu = u.unchecked<2>();
  auto out = colours.mutable_unchecked<2>();
  auto tt = terms.mutable_unchecked<2>();
  {
    py::gil_scoped_release release;  // only the arrays' memory is touched here
    for (py::ssize_t i = 0; i < count; ++i) {
      core::SurfacePoint p;
      p.to_viewer = unit(vv, i, "views");
      p.normal = unit(nn, i, "normals");
      if (glm::dot(p.normal, p.to_viewer) < 0) p.normal = -p.normal;  // turned to face the viewer, as the renderers do
      p.to_light = unit(ll, i, "lights");
      p.up = unit(uu, i, "ups");
      const core::ShadingTerms t = model.shade(p);
      for (int c = 0; c < 3; ++c) out(i, c) = t.colour[c];
      const double values[] = {t.s_c, t.s_h, t.fade, t.alpha, t.n_dot_l, model.arguments(p).r_dot_v};
      for (py::ssize_t k = 0; k < 6; ++k) tt(i, k) = values[k];
    }
  }
  py::dict aovs;
  const char* names[] = {"s_c", "s_h", "fade", "alpha", "ndotl", "rdotv"};
  for (py::ssize_t k = 0; k < 6; ++k) aovs[names[k]] = py::array(terms[py::make_tuple(py::slice(0, count, 1), k)]).attr("copy")();
  return py::make_tuple(colours, aovs);
}

}  // namespace

void bind_shading(py::module_& m) {
  m.def("_preset_json", &preset_json, py::arg("name"));
  m.def("preset_names", &core::preset_names);
  m.def(
      "_normalised_json", [](const std::string& json) { return io::preset_to_json(parse(json)); }, py::arg("json"),
      "The JSON as the library reads it, every key written: ValueError naming a bad key or value");
  m.def("_shade", &shade, py::arg("normals"), py::arg("views"), py::arg("lights"), py::arg("shading"),
        py::arg("ups") = py::none(), py::arg("eval") = "direct");
}

}  // namespace cs::py
