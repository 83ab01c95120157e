// Renderer: a backend that keeps its context (and the scene it last drew, uploaded) between
// render() calls; render() takes the command line's options as keywords.
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>

#include <cs/io/preset_json.h>
#include <cs/render/line_overlay.h>
#include <cs/render/transparent_background.h>
#include <cs/render/renderer.h>
#include <cs/scene/annotations.h>
#include <cs/scene/values.h>

#include "bindings.h"
#include "keywords.h"
#include "watch.h"

namespace cs::py {
namespace {

class Renderer {
 public:
  explicit Renderer(const std::string& backend) {
    const std::vector<std::string> names = render::backend_names();
    if (std::find(names.begin(), names.end(), backend) == names.end())
      throw py::value_error("unknown backend '" + backend + "' (" + scene::join(names) + ")");
    worker_ = std::make_unique<Worker>();
    // Made on the worker: a GL context belongs to the thread that made it current.
    try {
      run_watched(*worker_, py::none(), [&](scene::Reporter&) {
        renderer_ = render::make_renderer(backend, &note_);
        backend_ = renderer_->backend();
        device_ = renderer_->device();  // asked on the context's own thread
      });
    } catch (...) {  // Ctrl-C while the context was made: it goes on its own thread
      worker_->submit([this] { renderer_.reset(); }).wait();
      throw;
    }
  }
  ~Renderer() {
    // The renderer (and its context) goes on the thread it was made on.
    auto done = worker_->submit([this] {
      if (renderer_) renderer_->keep_uploaded(nullptr);
      renderer_.reset();
    });
    done.wait();
  }
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  [[nodiscard]] const std::string& backend() const { return backend_; }
  [[nodiscard]] const std::string& device() const { return device_; }
  [[nodiscard]] const std::string& note() const { return note_; }
  [[nodiscard]] std::size_t uploads() const { return renderer_->scene_uploads(); }

  render::Frame render(const py::object& model, const py::dict& kwargs) {
    const bool given_scene = !model.is_none() && py::isinstance<Scene>(model);
    // A Scene's own options (exact_normals=, flat= as load() was given them) go on; the
    // keywords add to them. What made its geometry is done with.
    scene::SceneRequest request = given_scene ? model.cast<const Scene&>().request : scene::SceneRequest{};
    if (given_scene) {
      request.model.clear(), request.scene.clear(), request.field.clear(), request.volume_file.clear();
      request.surface_vectors.clear();
    }
    if (given_scene)
      apply_keywords(request, kwargs, {"aovs", "shading", "progress"}, "render", view_groups(),
                     "it shapes the Scene: give it to load() (or render a file path)");
    else
      apply_keywords(request, kwargs, {"aovs", "shading", "progress"}, "render", scene::input_groups());
    if (kwargs.contains("aovs")) {
      if (py::isinstance<py::str>(kwargs["aovs"])) throw py::value_error("aovs=: expected a list of names, such as ['s_c']");
      std::vector<std::string> names;
      try {
        names = kwargs["aovs"].cast<std::vector<std::string>>();
      } catch (const py::cast_error&) {
        throw py::value_error("aovs=: expected a list of names, such as ['s_c']");
      }
      for (const std::string& name : names) request.aov_list += (request.aov_list.empty() ? "" : ",") + name;
    }
    std::optional<core::ShadingParams> shading;
    if (kwargs.contains("shading") && !kwargs["shading"].is_none()) {
      if (kwargs.contains("preset")) throw py::value_error("give preset= or shading=, not both");
      shading = preset_from_object(kwargs["shading"]);
    }
    const py::object progress = kwargs.contains("progress") ? py::object(kwargs["progress"]) : py::none();

    std::shared_ptr<const geom::Scene> scene;
    if (given_scene) {
      scene = model.cast<const Scene&>().scene;
    } else if (!model.is_none()) {
      request.model = py::str(py::hasattr(model, "__fspath__") ? model.attr("__fspath__")() : model).cast<std::string>();
    }
    render::Frame frame;
    run_watched(*worker_, progress, [&](scene::Reporter& reporter) {
      std::shared_ptr<const geom::Scene> drawn = scene;
      if (!drawn) drawn = std::make_shared<const geom::Scene>(scene::load_scene(request, reporter));
      render::RenderSettings settings = scene::render_settings(request, *drawn);
      if (const std::string problem = scene::annotation_problem(request, *drawn, settings); !problem.empty())
        throw std::invalid_argument("legend=" + problem.substr(std::min(problem.find(':'), problem.size())));
      if (shading) settings.shading = request.shading.applied_to(*shading);
      settings.progress = scene::progress_of(reporter, "rendering");
      if (drawn != kept_) {  // a new scene: the old one's buffers go, this one's stay
        renderer_->keep_uploaded(drawn.get());
        kept_ = drawn;
      }
      frame = scene::background(request).transparent
                  ? render::render_transparent(*renderer_, *drawn, settings, scene::line_style(*drawn))
                  : render::render_with_lines(*renderer_, *drawn, settings, scene::line_style(*drawn));
      for (const std::string& w : scene::annotate(frame, request, *drawn, settings))
        reporter.message(scene::Level::Warning, "legend=" + w.substr(std::min(w.find(':'), w.size())));
    });
    return frame;
  }

 private:
  // A Shading (cycleshade.Shading: its to_json()) or JSON text.
  static core::ShadingParams preset_from_object(const py::handle& h) {
    const std::string text = py::hasattr(h, "to_json") ? h.attr("to_json")().cast<std::string>() : h.cast<std::string>();
    try {
      return io::preset_from_json(text);
    } catch (const std::runtime_error& e) {
      throw py::value_error(std::string("shading: ") + e.what());
    }
  }

  std::unique_ptr<Worker> worker_;
  std::unique_ptr<render::Renderer> renderer_;
  std::shared_ptr<const geom::Scene> kept_;  // held while uploaded
  std::string note_, backend_, device_;
};

}  // namespace

void bind_rendering(py::module_& m) {
  py::class_<Renderer>(m, "Renderer",
                       "A renderer of one backend (cpu, gl, or auto: gl where OpenGL 4.5 can be had, else cpu). It "
                       "keeps its context, and the Scene it last drew uploaded, between render() calls.")
      .def(py::init<const std::string&>(), py::arg("backend") = "auto")
      .def_property_readonly("backend", &Renderer::backend)
      .def_property_readonly("device", &Renderer::device)
      .def_property_readonly("note", &Renderer::note, "Why auto chose cpu, where it did")
      .def_property_readonly("scene_uploads", &Renderer::uploads,
                             "How often scene geometry went to the GPU (gl): once per new Scene")
      .def("_render", &Renderer::render, py::arg("model"), py::arg("kwargs"));
  m.def("backend_names", &render::backend_names);
}

}  // namespace cs::py
