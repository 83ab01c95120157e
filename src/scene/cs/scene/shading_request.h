#pragma once
// The shading as the user asks for it: a preset (built in or a file), then overrides.
#include <optional>
#include <string>

#include <cs/core/shading_params.h>

namespace cs::scene {

struct ShadingRequest {
  std::string preset = "default";
  std::string mode, base, profile, hprofile, arccos, highlights, combine, tubes;
  // Numbers count only when given (a NaN given on the command line must reach validation).
  std::optional<double> spacing, width, hspacing, hwidth, strength, hstrength;
  bool silhouettes = false;
  std::string save_preset;

  // The preset with the overrides applied; throws std::invalid_argument or IoError.
  [[nodiscard]] core::ShadingParams resolve() const;
  // The preset alone (a built-in one or a file's); throws likewise.
  [[nodiscard]] core::ShadingParams preset_params() const;
  // The overrides applied to `p` (the viewer's edited preset); throws std::invalid_argument.
  [[nodiscard]] core::ShadingParams applied_to(core::ShadingParams p) const;
  // True if `preset` names a file rather than a built-in preset.
  [[nodiscard]] bool preset_is_file() const;
};

}  // namespace cs::scene
