#pragma once
// The parts of the module `_cycleshade`, each binding one concept; cycleshade/__init__.py
// is the user's face of it.
#include <pybind11/pybind11.h>

#include <memory>

#include <cs/geom/scene.h>
#include <cs/scene/scene_request.h>

namespace cs::py {
namespace py = pybind11;

// A scene made in Python or loaded: its geometry, and the request it was made from (its
// CAD, crease and field options; render() takes the rest from its own keywords).
struct Scene {
  std::shared_ptr<geom::Scene> scene;
  scene::SceneRequest request;
};

void bind_frame(py::module_& m);
void bind_scenes(py::module_& m);
void bind_rendering(py::module_& m);
void bind_shading(py::module_& m);
void bind_flow(py::module_& m);
void bind_cad(py::module_& m);

}  // namespace cs::py
