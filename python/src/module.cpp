// _cycleshade: the engine for Python (docs/python.md). Errors keep the command line's
// one-line messages: ValueError for parameters, cycleshade.FileError (an OSError) for
// files, RuntimeError for what the machine cannot do (no OpenGL 4.5).
#include <pybind11/pybind11.h>

#include <stdexcept>

#include <cs/io/io_error.h>
#include <cs/scene/reporter.h>

#include "bindings.h"

PYBIND11_MODULE(_cycleshade, m) {
  namespace py = pybind11;
  m.doc() = "cycleshade's engine: cycle shading and hatched cycle shading (Weiskopf & Hauser 2005)";
  static py::exception<cs::io::IoError> file_error(m, "FileError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cs::io::IoError& e) {
      PyErr_SetString(file_error.ptr(), e.what());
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
