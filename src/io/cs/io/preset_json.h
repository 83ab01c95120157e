#pragma once
// Shading parameters as JSON (angles in degrees). A file may start from a named preset
// ("from_preset": "fig8b") and override any part; unknown keys are errors, so typos
// do not pass silently. docs/cli.md shows the format.
#include <filesystem>
#include <string>

#include <cs/core/shading_params.h>

namespace cs::io {

// Parses JSON text; throws std::runtime_error with a one-line message naming the bad key
// or value. The result passes core::validate() or this throws.
[[nodiscard]] core::ShadingParams preset_from_json(const std::string& text);
[[nodiscard]] std::string preset_to_json(const core::ShadingParams& params);

// Reads a preset file; throws IoError naming the file and the problem.
[[nodiscard]] core::ShadingParams read_preset_file(const std::filesystem::path& file);
void write_preset_file(const std::filesystem::path& file, const core::ShadingParams& params);

}  // namespace cs::io
