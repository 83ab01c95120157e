#include "arrays.h"

#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

namespace cs::py {

Doubles doubles_of(const py::handle& a, const std::string& expected) {
  Doubles d;
  try {
    d = Doubles::ensure(a);
  } catch (const py::error_already_set&) {
    throw py::value_error(expected);
  }
  if (!d) throw py::value_error(expected);
  return d;
}

Doubles rows(const py::handle& a, const char* name, py::ssize_t k) {
  const Doubles d = doubles_of(a, std::string(name) + ": expected an array of numbers");
  if (d.ndim() != 2 || d.shape(1) != k)
    throw py::value_error(std::string(name) + ": expected an (N, " + std::to_string(k) + ") array");
  return d;
}

core::Vec3 vec3_of(const py::handle& h, const char* name) {
  std::vector<double> v;
  try {
    v = h.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(name) + ": expected three numbers");
  }
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw py::value_error(std::string(name) + ": expected three numbers");
  return {v[0], v[1], v[2]};
}

}  // namespace cs::py
