// _cycleshade: the engine for Python (docs/python.md). Errors keep the command line's
// one-line messages: ValueError for parameters, cycleshade.FileError (an OSError) for
// files, RuntimeError for what the machine cannot do (no OpenGL 4.5).
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include <cs/io/io_error.h>
#include <cs/scene/reporter.h>

#include "bindings.h"

namespace {

// A file's message names the command line's options where the user can change what
// happened; here they are keywords.
std::string in_python_terms(std::string message) {
  for (const auto& [flag, keyword] : {std::pair<std::string, std::string>{"--allow-external-files", "allow_external_files=True"},
                                      {"--memory-budget", "memory_budget="}})
    for (std::size_t at = message.find(flag); at != std::string::npos; at = message.find(flag, at + keyword.size()))
      message.replace(at, flag.size(), keyword);
  return message;
}

}  // namespace

PYBIND11_MODULE(_cycleshade, m) {
  namespace py = pybind11;
  m.doc() = "cycleshade's engine: cycle shading and hatched cycle shading (Weiskopf & Hauser 2005)";
  static py::exception<cs::io::IoError> file_error(m, "FileError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cs::io::IoError& e) {
      PyErr_SetString(file_error.ptr(), in_python_terms(e.what()).c_str());
    } catch (const cs::scene::Cancelled& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  cs::py::bind_frame(m);
  cs::py::bind_scenes(m);
  cs::py::bind_rendering(m);
  cs::py::bind_shading(m);
  cs::py::bind_flow(m);
  cs::py::bind_cad(m);
}
