// Frame: a rendered image as numpy arrays, its PNG, and its AOVs by name.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cs/io/image_writers.h>
#include <cs/render/frame.h>

#include "bindings.h"

namespace cs::py {
namespace {

py::array_t<float> channel(const render::Frame& f, const std::string& name) {
  for (std::size_t c = 0; c < f.aovs.size(); ++c) {
    if (render::to_string(f.aovs[c]) != name) continue;
    py::array_t<float> out({f.height, f.width});
    float* d = out.mutable_data();
    for (std::size_t i = 0; i < static_cast<std::size_t>(f.width) * f.height; ++i) d[i] = f.aov_data[i * f.aovs.size() + c];
    return out;
  }
  std::string names;
  for (render::Aov a : f.aovs) names += (names.empty() ? "" : ", ") + render::to_string(a);
  throw py::key_error("no AOV '" + name + "' in this frame (it has: " + (names.empty() ? "none; render with aovs=[...]" : names) + ")");
}

}  // namespace

void bind_frame(py::module_& m) {
  py::class_<render::Frame>(m, "Frame", "A rendered image: colour and the AOVs asked for, row 0 at the top.")
      .def_readonly("width", &render::Frame::width)
      .def_readonly("height", &render::Frame::height)
      .def_property_readonly(
          "image",
          [](const render::Frame& f) {
            const std::vector<unsigned char> bytes = io::to_rgb8(f.rgb);
            py::array_t<unsigned char> out({f.height, f.width, 3});
            std::copy(bytes.begin(), bytes.end(), out.mutable_data());
            return out;
          },
          "(H, W, 3) uint8: exactly the PNG's pixels")
      .def_property_readonly(
          "rgb",
          [](const render::Frame& f) {
            py::array_t<float> out({f.height, f.width, 3});
            std::copy(f.rgb.begin(), f.rgb.end(), out.mutable_data());
            return out;
          },
          "(H, W, 3) float32: linear display values in [0, 1]")
      .def_property_readonly(
          "analysis_range",
          [](const render::Frame& f) -> py::object {
            if (!f.analysis_range) return py::none();
            return py::make_tuple(f.analysis_range->first, f.analysis_range->second);
          },
          "(lo, hi): a curvature map's colour range (as given by range= or chosen), else None")
      .def("aov", &channel, py::arg("name"), "(H, W) float32: one AOV channel by name (s_c, alpha, depth, ...)")
      .def_property_readonly(
          "aovs",
          [](const render::Frame& f) {
            py::dict d;
            for (render::Aov a : f.aovs) d[py::str(render::to_string(a))] = channel(f, render::to_string(a));
            return d;
          },
          "dict: every AOV channel by name")
      .def_property_readonly(
          "alpha",
          [](const render::Frame& f) -> py::object {
            if (f.alpha.empty()) return py::none();
            py::array_t<float> out({f.height, f.width});
            std::copy(f.alpha.begin(), f.alpha.end(), out.mutable_data());
            return out;
          },
          "(H, W) float32: each pixel's coverage where background='transparent', else None")
      .def(
          "save",
          [](const render::Frame& f, const std::filesystem::path& path) {
            if (f.alpha.empty()) io::write_png(path, f.width, f.height, f.rgb);
            else io::write_png_rgba(path, f.width, f.height, f.rgb, f.alpha);
          },
          py::arg("path"), "Writes the image as an 8-bit PNG (atomically): RGB, or RGBA over a transparent background")
      .def("_repr_png_",
           [](const render::Frame& f) {
             const std::vector<unsigned char> png = io::encode_png(f.width, f.height, f.rgb);
             return py::bytes(reinterpret_cast<const char*>(png.data()), png.size());
           })
      .def("__repr__", [](const render::Frame& f) {
        std::string aovs;
        for (render::Aov a : f.aovs) aovs += (aovs.empty() ? "" : ", ") + render::to_string(a);
        return "<cycleshade.Frame " + std::to_string(f.width) + "x" + std::to_string(f.height) +
               (aovs.empty() ? "" : " aovs: " + aovs) + ">";
      });
}

}  // namespace cs::py
