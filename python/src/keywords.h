#pragma once
// Python keywords to a SceneRequest through the option table: a keyword is the flag
// without "--", '-' as '_' (`--hspacing` is hspacing=, `--aa off` is aa=False), so what a
// user learned on the command line works in Python unchanged. Values may be what the
// command line takes (text) or their Python shapes: True/False for flags and on|off
// options, sequences for x,y,z and a,b, (w, h) for sizes, numbers for numbers.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <cs/scene/option_table.h>

namespace cs::py {
namespace py = pybind11;

// Sets every keyword of `kwargs` but those named in `skip`. An unknown keyword raises
// TypeError naming it; an option of a group `function` does not take raises ValueError
// saying where it belongs (`why`, e.g. "give it to load()"); a value of the wrong shape
// ValueError naming the keyword.
void apply_keywords(scene::SceneRequest& request, const py::dict& kwargs, const std::vector<std::string>& skip,
                    const char* function, const std::vector<scene::Group>& groups, const std::string& why = "");

// What render(Scene) takes (load(), builtin() and render(path) take scene::input_groups()):
// the camera, render, shading and the curves' looks.
[[nodiscard]] const std::vector<scene::Group>& view_groups();

// Keywords accepted by the functions that take the table's options, for docstrings.
[[nodiscard]] std::string keyword_list(const std::vector<scene::Group>& groups);

}  // namespace cs::py
