// The continuity table of a CAD part's edges, as records.
#include <pybind11/stl.h>

#include <cs/scene/cad_request.h>

#include "bindings.h"
#include "keywords.h"
#include "watch.h"

namespace cs::py {
namespace {

py::tuple point(const core::Vec3& p) { return py::make_tuple(p.x, p.y, p.z); }

}  // namespace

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
          d["faces"] = py::tuple(py::cast(e.faces));  // (a, b); a seam (a, a); a boundary (a,)
          d["class"] = e.continuity;
          d["length"] = e.length;
          d["midpoint"] = point(e.midpoint);
          d["ends"] = py::make_tuple(point(e.start), point(e.end));
          d["curve"] = e.curve;
          d["surfaces"] = py::tuple(py::cast(e.surfaces));
          d["max_angle_deg"] = e.max_angle_deg;
          d["max_curvature_jump_percent"] = e.max_curvature_jump_percent;
          d["max_gap"] = e.max_gap;
          rows.append(d);
        }
        return rows;
      },
      py::arg("path"), py::arg("kwargs"));
  m.def(
      "_face_shapes",
      [](const std::string& path, const py::dict& kwargs) {
        scene::SceneRequest r;
        apply_keywords(r, kwargs, {}, "face_shapes", {scene::Group::Continuity, scene::Group::Analysis});
        r.cad.faces = true;
        scene::ContinuityReport report;
        Worker worker;
        run_watched(worker, py::none(), [&](scene::Reporter& reporter) {
          report = scene::continuity_report(path, r.cad, reporter, r.analysis);
        });
        py::list rows;
        for (const scene::FaceRow& f : report.faces_shape) {
          py::dict d;
          d["face"] = f.face;
          d["surface"] = f.surface;
          d["area"] = f.area;
          d["k1_max"] = f.k1_max;
          d["k2_min"] = f.k2_min;
          d["min_radius"] = f.min_radius;
          d["draft_min_deg"] = f.draft_min_deg;
          d["draft_max_deg"] = f.draft_max_deg;
          d["draft_share"] = py::dict(py::arg("positive") = f.positive, py::arg("negative") = f.negative,
                                      py::arg("in-between") = f.in_between, py::arg("vertical") = f.vertical);
          rows.append(d);
        }
        return rows;
      },
      py::arg("path"), py::arg("kwargs"));
}

}  // namespace cs::py
