#include "keywords.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include <cs/scene/values.h>

namespace cs::py {
namespace {

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw py::value_error(key + "=: " + what);
}

// A sequence of numbers joined by `sep` ("1,2,3", "800x600"), of `count` items.
std::string joined(const std::string& key, const py::handle& value, const char* sep, std::size_t count, bool whole) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (!py::isinstance<py::sequence>(value) && !py::hasattr(value, "__len__"))
    bad(key, "expected a sequence of " + std::to_string(count) + " numbers");
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(py::module_::import("builtins").attr("list")(value));
  if (seq.size() != count) bad(key, "expected " + std::to_string(count) + " numbers, got " + std::to_string(seq.size()));
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    double v = 0;
    try {
      v = seq[i].cast<double>();
    } catch (const py::cast_error&) {
      bad(key, "expected numbers");
    }
    if (whole && (v != std::floor(v) || !std::isfinite(v))) bad(key, "expected whole numbers");
    out += (i ? sep : "") + (whole ? std::to_string(static_cast<long long>(v)) : scene::exact_number(v));
  }
  return out;
}

std::string text_of(const scene::Option& o, const std::string& key, const py::handle& value) {
  switch (o.form) {
    case scene::Form::OnOff:
      if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "on" : "off";
      break;
    case scene::Form::Vec3: return joined(key, value, ",", 3, false);
    case scene::Form::Pair: return joined(key, value, ",", 2, false);
    case scene::Form::Size: return joined(key, value, "x", 2, true);
    case scene::Form::Dims: return joined(key, value, "x", 3, true);
    case scene::Form::Text: break;
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  // Paths (pathlib) as their text.
  if (py::hasattr(value, "__fspath__")) return py::str(value.attr("__fspath__")()).cast<std::string>();
  bad(key, "expected text");
}

void set(const scene::Option& o, scene::SceneRequest& r, const std::string& key, const py::handle& value) {
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, std::string>) {
          *field = text_of(o, key, value);
        } else if constexpr (std::is_same_v<T, bool>) {
          if (!py::isinstance<py::bool_>(value)) bad(key, "expected True or False");
          *field = value.cast<bool>();
        } else if constexpr (std::is_same_v<T, std::optional<double>> || std::is_same_v<T, double>) {
          if (value.is_none() && std::is_same_v<T, std::optional<double>>) {
            *field = T{};
            return;
          }
          const bool number = py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
                              py::hasattr(value, "__float__");
          if (py::isinstance<py::bool_>(value) || !number)
            bad(key, "expected a number");
          *field = value.cast<double>();
        } else {
          if (py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__")) bad(key, "expected a whole number");
          long long v = 0;
          try {
            v = value.cast<long long>();
          } catch (const py::cast_error&) {
            bad(key, "out of range");
          }
          if constexpr (std::is_unsigned_v<T>) {
            if (v < 0) bad(key, "expected a whole number of 0 or more");
          } else {
            if (v < static_cast<long long>(std::numeric_limits<T>::min())) bad(key, "out of range");
          }
          if (v > 0 && static_cast<unsigned long long>(v) > static_cast<unsigned long long>(std::numeric_limits<T>::max()))
            bad(key, "out of range");
          *field = static_cast<T>(v);
        }
      },
      o.field(r));
}

}  // namespace

const std::vector<scene::Group>& view_groups() {
  using G = scene::Group;
  static const std::vector<G> groups{G::Camera, G::Render, G::Shading, G::Analysis, G::Curves};
  return groups;
}

namespace {
// What load() fixes in a Scene's geometry even among the Curves group: the lines' colours.
bool shapes_geometry(const std::string& key) {
  return key == "colour_by" || key == "colour_map" || key == "colour_range";
}
}  // namespace

void apply_keywords(scene::SceneRequest& request, const py::dict& kwargs, const std::vector<std::string>& skip,
                    const char* function, const std::vector<scene::Group>& groups, const std::string& why) {
  for (const auto& [k, value] : kwargs) {
    const std::string key = py::str(k).cast<std::string>();
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    const scene::Option* o = scene::find_option(key);
    if (!o || o->flag == "MODEL" || key.starts_with("-") || o->group == scene::Group::Output ||
        key == "save_preset") {
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + key +
                           "' (the keywords are the command line's options: cycleshade render --help)");
    }
    const bool taken = std::find(groups.begin(), groups.end(), o->group) != groups.end() &&
                       !(why.size() && shapes_geometry(key));
    if (!taken)
      throw py::value_error(key + "= is not an option of " + function + "()" + (why.empty() ? "" : ": " + why));
    set(*o, request, key, value);
  }
}

std::string keyword_list(const std::vector<scene::Group>& groups) {
  std::string s;
  for (const scene::Option& o : scene::options()) {
    if (o.flag == "MODEL") continue;
    if (!groups.empty() && std::find(groups.begin(), groups.end(), o.group) == groups.end()) continue;
    s += "    " + scene::keyword(o) + ": " + o.help + "\n";
  }
  return s;
}

}  // namespace cs::py
