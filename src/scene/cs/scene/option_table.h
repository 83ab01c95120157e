#pragma once
// The options of a SceneRequest, defined once: flag, group, help (with units) and the field
// each sets. The command line registers from this table (apps/cycleshade/cli_options.h),
// the viewer's "copy render command" writes from it (to_arguments), and the Python
// module takes its keywords from it (keyword(): "--hspacing" is hspacing=).
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cs/scene/scene_request.h"

namespace cs::scene {

// Which command takes an option: `render` takes all, the viewer all but Output (--aov);
// `streamlines` takes Flow, `continuity` Continuity, `plot` and `paraview-preset` Shading.
enum class Group { Scene, Files, Camera, Render, Output, Shading, Analysis, Cad, Continuity, Curves, Flow, Volume, Study };

// Every group (what `render` takes), and every group but Output (the viewer, Python's load()).
[[nodiscard]] const std::vector<Group>& all_groups();
[[nodiscard]] const std::vector<Group>& input_groups();

// How a text value is written: a plain word or path, on|off (a bool in Python), or numbers
// ("x,y,z", "a,b", "WxH", "NXxNYxNZ": sequences in Python).
enum class Form { Text, OnOff, Vec3, Pair, Size, Dims };

// The field an option sets, in a given request.
using Field = std::variant<std::string*, double*, int*, long long*, std::size_t*, bool*, std::optional<double>*>;

struct Option {
  std::string flag;  // "--spacing"; "MODEL" for the positional argument
  Group group;
  std::string help;  // one sentence with units, as `--help` shows it
  Field (*field)(SceneRequest&);
  Form form = Form::Text;
};

// Every option, in the order `render --help` lists them.
[[nodiscard]] const std::vector<Option>& options();
// The option of that flag ("--spacing") or Python keyword ("spacing"); null if none.
[[nodiscard]] const Option* find_option(const std::string& flag_or_keyword);
// The Python keyword: the flag without "--", '-' as '_' ("--aa-spacing" is aa_spacing).
[[nodiscard]] std::string keyword(const Option& option);

// The option's value in `request` as the command line writes it (numbers exactly, so that
// they read back as the same double); nullopt where it is unset (an empty optional, a
// false flag).
[[nodiscard]] std::optional<std::string> value_text(const Option& option, const SceneRequest& request);
// Sets the option in `request` from command-line text (a flag from "", on or true, off or
// false); throws std::invalid_argument naming the flag when the text is not of its type.
void set_from_text(const Option& option, SceneRequest& request, const std::string& text);

// The arguments that make `request` from defaults: MODEL first, then every option whose
// value differs from a default SceneRequest's ("--flag value", or "--flag" for a flag).
// `groups` empty: all of them.
[[nodiscard]] std::vector<std::string> to_arguments(const SceneRequest& request, const std::vector<Group>& groups = {});

}  // namespace cs::scene
