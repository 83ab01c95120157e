#pragma once
// numpy arrays in, checked: a wrong shape or a non-number names the argument.
#include <pybind11/numpy.h>

#include <string>

#include <cs/core/math.h>

namespace cs::py {
namespace py = pybind11;

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Any array-like as doubles; ValueError "`expected`" where it holds no numbers.
[[nodiscard]] Doubles doubles_of(const py::handle& a, const std::string& expected);
// An (N, k) array of doubles; ValueError naming `name` otherwise.
[[nodiscard]] Doubles rows(const py::handle& a, const char* name, py::ssize_t k);
// Three finite numbers (a tuple, a list, an array); ValueError naming `name` otherwise.
[[nodiscard]] core::Vec3 vec3_of(const py::handle& h, const char* name);

}  // namespace cs::py
