#include "cli_options.h"

// All of CLI11 once in the library: the out-of-line parts (Formatter's and ConfigBase's
// vtables) its users need, the tests that link cs::cli without a main of their own too.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <type_traits>

namespace cs::app {

namespace {

void add_option(CLI::App& cmd, scene::SceneRequest& request, const scene::Option& o) {
  static const scene::SceneRequest defaults;
  const auto shown = scene::value_text(o, defaults);
    const bool has_default = shown && !shown->empty() && *shown != "nan";
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, bool>) {
            cmd.add_flag(o.flag, *field, o.help);
          } else {
            CLI::Option* option = cmd.add_option(o.flag, *field, o.help);
            if (has_default) option->capture_default_str();
          }
        },
        o.field(request));
}

}  // namespace

void add_options(CLI::App& cmd, scene::SceneRequest& request, const std::vector<scene::Group>& groups) {
  for (const scene::Option& o : scene::options())
    if (std::find(groups.begin(), groups.end(), o.group) != groups.end()) add_option(cmd, request, o);
}

void add_options(CLI::App& cmd, scene::SceneRequest& request, const std::vector<std::string>& flags) {
  for (const std::string& flag : flags) add_option(cmd, request, *scene::find_option(flag));
}

}  // namespace cs::app
