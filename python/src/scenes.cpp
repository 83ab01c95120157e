// Scenes as objects: loaded from files, built in, or made from numpy arrays, and combined.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <cs/geom/builtin_scenes.h>
#include <cs/geom/scalar_volume.h>
#include <cs/geom/smooth_normals.h>
#include <cs/scene/values.h>

#include "arrays.h"
#include "bindings.h"
#include "keywords.h"
#include "watch.h"

namespace cs::py {
namespace {

Scene framed(geom::Scene s, const scene::SceneRequest& request, const core::Vec3& up) {
  s.camera = geom::model_camera(s.bounds(), up);
  return Scene{std::make_shared<geom::Scene>(std::move(s)), request};
}

Scene load(const scene::SceneRequest& request, const py::object& progress) {
  auto out = std::make_shared<geom::Scene>();
  Worker worker;
  run_watched(worker, progress, [&](scene::Reporter& r) { *out = scene::load_scene(request, r); });
  return Scene{out, request};
}

Scene mesh(const py::handle& vertices, const py::handle& triangles, const py::handle& normals, double crease) {
  const Doubles v = rows(vertices, "vertices", 3);
  py::array_t<long long, py::array::c_style | py::array::forcecast> t;
  try {
    t = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(triangles);
  } catch (const py::error_already_set&) {
    throw py::value_error("triangles: expected an (M, 3) array of vertex indices");
  }
  if (!t || t.ndim() != 2 || t.shape(1) != 3) throw py::value_error("triangles: expected an (M, 3) array of vertex indices");
  if (t.shape(0) == 0) throw py::value_error("triangles: the mesh has no triangles");
  geom::TriangleMesh m;
  const auto vv = v.unchecked<2>();
  for (py::ssize_t i = 0; i < vv.shape(0); ++i) m.positions.emplace_back(vv(i, 0), vv(i, 1), vv(i, 2));
  const auto tt = t.unchecked<2>();
  for (py::ssize_t i = 0; i < tt.shape(0); ++i)
    for (int c = 0; c < 3; ++c) {
      const long long index = tt(i, c);
      if (index < 0 || index >= vv.shape(0))
        throw py::value_error("triangles: triangle " + std::to_string(i) + " names vertex " + std::to_string(index) +
                              ", there are " + std::to_string(vv.shape(0)));
      m.indices.push_back(static_cast<std::uint32_t>(index));
    }
  if (!normals.is_none()) {
    const Doubles n = rows(normals, "normals", 3);
    if (n.shape(0) != vv.shape(0)) throw py::value_error("normals: expected one per vertex (" + std::to_string(vv.shape(0)) + ")");
    const auto nn = n.unchecked<2>();
    for (py::ssize_t i = 0; i < nn.shape(0); ++i) m.normals.emplace_back(nn(i, 0), nn(i, 1), nn(i, 2));
  }
  if (auto e = geom::validate(m); !e.empty()) throw py::value_error("mesh: " + e);
  if (!scene::inclusive(0, 180).contains(crease))
    throw py::value_error("crease: must be between 0 and 180 degrees, inclusive, got " + scene::exact_number(crease));
  // As a mesh file is read (io::import_meshes): welded, smooth normals where none are given.
  geom::weld_vertices(m);
  if (m.normals.empty()) geom::smooth_normals(m, core::radians(crease));
  geom::Scene s;
  s.name = "mesh";
  s.meshes.push_back(std::move(m));
  return framed(std::move(s), {}, {0, 1, 0});
}

Scene volume(const py::handle& array, const py::handle& spacing, const py::handle& origin, const std::string& name,
             const py::dict& kwargs) {
  py::array_t<float, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  } catch (const py::error_already_set&) {
    throw py::value_error("volume: expected an (nx, ny, nz) array of numbers");
  }
  if (!a || a.ndim() != 3) throw py::value_error("volume: expected an (nx, ny, nz) array");
  const glm::ivec3 dims(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), static_cast<int>(a.shape(2)));
  if (dims.x < 2 || dims.y < 2 || dims.z < 2) throw py::value_error("volume: at least 2 samples an axis");
  const core::Vec3 s = vec3_of(spacing, "spacing"), o = vec3_of(origin, "origin");
  if (!(s.x > 0 && s.y > 0 && s.z > 0)) throw py::value_error("spacing: must be positive");
  // numpy's [x, y, z] with z fastest, to the volume's x-fastest order.
  std::vector<float> values(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  const auto v = a.unchecked<3>();
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const float f = v(x, y, z);
        if (!std::isfinite(f)) throw py::value_error("volume: a sample is not finite (NaN or infinite)");
        values[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x] = f;
      }
  glm::dmat4 to_world = glm::translate(glm::dmat4(1.0), o);
  to_world = glm::scale(to_world, s);
  auto vol = std::make_shared<geom::ScalarVolume>(dims, std::move(values), to_world, name);
  scene::SceneRequest request;
  apply_keywords(request, kwargs, {}, "volume",
                 {scene::Group::Volume, scene::Group::Camera, scene::Group::Render, scene::Group::Shading});
  geom::Scene out;
  out.name = name;
  Worker worker;  // its notes ("isosurface at 0.5, the middle of its range") as warnings
  run_watched(worker, py::none(), [&](scene::Reporter& r) { request.volume.add_to_scene(out, std::move(vol), r); });
  return framed(std::move(out), request, {0, 0, 1});
}

Scene curves(const py::list& lines) {
  geom::Scene s;
  s.name = "curves";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const py::object line = py::hasattr(lines[i], "points") ? lines[i].attr("points") : py::object(lines[i]);
    const Doubles points = rows(line, ("curves[" + std::to_string(i) + "]").c_str(), 3);
    const auto p = points.unchecked<2>();
    if (p.shape(0) < 2) continue;  // a line that ended at its seed draws nothing
    std::vector<geom::Vec3>& c = s.curves.emplace_back();
    for (py::ssize_t k = 0; k < p.shape(0); ++k) {
      const geom::Vec3 q(p(k, 0), p(k, 1), p(k, 2));
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        throw py::value_error("curves[" + std::to_string(i) + "]: point " + std::to_string(k) + " is not finite");
      c.push_back(q);
    }
  }
  if (s.curves.empty()) throw py::value_error("curves: no curve of two points or more");
  return framed(std::move(s), {}, {0, 0, 1});
}

// Everything of both, framed anew; `a`'s request (CAD, field options) goes on.
Scene combined(const Scene& a, const Scene& b) {
  geom::Scene s = *a.scene;
  const geom::Scene& t = *b.scene;
  if (t.exact_normals && s.exact_normals) throw py::value_error("two CAD parts with exact normals cannot be combined");
  if (t.exact_normals) {
    if (!s.meshes.empty()) throw py::value_error("a CAD part with exact normals combines with scenes after it only");
    s.exact_normals = t.exact_normals;
  }
  s.name = a.scene->name + "+" + t.name;
  s.surfaces.insert(s.surfaces.end(), t.surfaces.begin(), t.surfaces.end());
  s.meshes.insert(s.meshes.end(), t.meshes.begin(), t.meshes.end());
  s.lines.insert(s.lines.end(), t.lines.begin(), t.lines.end());
  if (!s.curve_colours.empty() || !t.curve_colours.empty()) {
    s.curve_colours.resize(s.curves.size());
    s.curve_colours.insert(s.curve_colours.end(), t.curve_colours.begin(), t.curve_colours.end());
    s.curve_colours.resize(s.curves.size() + t.curves.size());
  }
  s.curves.insert(s.curves.end(), t.curves.begin(), t.curves.end());
  s.volumes.insert(s.volumes.end(), t.volumes.begin(), t.volumes.end());
  return framed(std::move(s), a.request, a.scene->camera.up);
}

std::size_t triangles(const Scene& s) {
  std::size_t n = 0;
  for (const auto& mesh : s.scene->meshes) n += mesh.triangle_count();
  return n;
}

}  // namespace

void bind_scenes(py::module_& m) {
  py::class_<Scene>(m, "Scene", "What render() draws: surfaces, meshes, CAD edges, curves and volumes.")
      .def_property_readonly("name", [](const Scene& s) { return s.scene->name; })
      .def_property_readonly("triangles", &triangles)
      .def_property_readonly("surfaces", [](const Scene& s) { return s.scene->surfaces.size(); })
      .def_property_readonly("curves", [](const Scene& s) { return s.scene->curves.size(); })
      .def_property_readonly("bounds",
                             [](const Scene& s) {
                               const geom::Bounds b = s.scene->bounds();
                               return py::make_tuple(py::make_tuple(b.lo.x, b.lo.y, b.lo.z), py::make_tuple(b.hi.x, b.hi.y, b.hi.z));
                             })
      .def_property_readonly("camera",
                             [](const Scene& s) {
                               const geom::Camera& c = s.scene->camera;
                               py::dict d;
                               d["eye"] = py::make_tuple(c.eye.x, c.eye.y, c.eye.z);
                               d["target"] = py::make_tuple(c.target.x, c.target.y, c.target.z);
                               d["up"] = py::make_tuple(c.up.x, c.up.y, c.up.z);
                               d["fov"] = core::degrees(c.fov_y);
                               return d;
                             })
      .def("__add__", &combined)
      .def("__repr__", [](const Scene& s) {
        return "<cycleshade.Scene '" + s.scene->name + "': " + std::to_string(s.scene->surfaces.size()) + " surfaces, " +
               std::to_string(triangles(s)) + " triangles, " + std::to_string(s.scene->curves.size()) + " curves, " +
               std::to_string(s.scene->volumes.size()) + " volumes>";
      });
  m.def(
      "_load",
      [](const std::string& path, const py::dict& kwargs, const py::object& progress) {
        scene::SceneRequest r;
        apply_keywords(r, kwargs, {}, "load", scene::input_groups());
        r.model = path;
        return load(r, progress);
      },
      py::arg("path"), py::arg("kwargs"), py::arg("progress") = py::none());
  m.def(
      "_builtin",
      [](const std::string& name, const py::dict& kwargs) {
        scene::SceneRequest r;
        apply_keywords(r, kwargs, {}, "builtin", scene::input_groups());
        r.scene = name;
        return load(r, py::none());
      },
      py::arg("name"), py::arg("kwargs"));
  m.def("_mesh", &mesh, py::arg("vertices"), py::arg("triangles"), py::arg("normals") = py::none(),
        py::arg("crease") = 40.0);
  m.def("_volume", &volume, py::arg("array"), py::arg("spacing"), py::arg("origin"), py::arg("name"), py::arg("kwargs"));
  m.def("_curves", &curves, py::arg("lines"));
  m.def("builtin_names", [] {
    std::vector<std::string> names = geom::builtin_scene_names();
    for (const auto& v : geom::analytic_volume_names()) names.push_back(v);
    return names;
  });
}

}  // namespace cs::py
