// The continuity table of a CAD part's edges, as records.
#include <pybind11/stl.h>

#include <cs/scene/cad_request.h>

#include "bindings.h"
#include "keywords.h"
#include "watch.h"

namespace cs::py {

void bind_cad(py::module_& m) {
  m.def(
      "_continuity",
      [](const std::string& path, const py::dict& kwargs) {
        scene::SceneRequest r;
        apply_keywords(r, kwargs, {}, "continuity", {scene::Group::Continuity});
        scene::ContinuityReport report;
        Worker worker;
        run_watched(worker, py::none(), [&](scene::Reporter& reporter) { report = scene::continuity_report(path, r.cad, reporter); });
        py::list rows;
        for (const scene::EdgeRow& e : report.edges) {
          py::dict d;
          d["edge"] = e.edge;
          d["faces"] = e.face_b ? py::make_tuple(e.face_a, e.face_b) : py::make_tuple(e.face_a);
          d["class"] = e.continuity;
          d["length"] = e.length;
          d["max_angle_deg"] = e.max_angle_deg;
          d["max_curvature_jump_percent"] = e.max_curvature_jump_percent;
          d["max_gap"] = e.max_gap;
          rows.append(d);
        }
        return rows;
      },
      py::arg("path"), py::arg("kwargs"));
}

}  // namespace cs::py
