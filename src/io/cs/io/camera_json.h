#pragma once
// A camera as JSON: the viewer's "save camera" and `render --camera FILE`.
//   {"projection": "perspective", "eye": [x, y, z], "target": [x, y, z], "up": [x, y, z],
//    "fov_deg": 40}                       (or "projection": "orthographic", "view_height": h)
// Unknown keys are errors, so typos do not pass silently; numbers keep all 17 digits.
#include <filesystem>
#include <string>

#include <cs/geom/camera.h>

namespace cs::io {

// Throws std::runtime_error with one line naming the bad key or value; the result passes
// geom::validate().
[[nodiscard]] geom::Camera camera_from_json(const std::string& text);
[[nodiscard]] std::string camera_to_json(const geom::Camera& camera);

// Throws IoError naming the file and the problem; writing replaces the file atomically.
[[nodiscard]] geom::Camera read_camera_file(const std::filesystem::path& file);
void write_camera_file(const std::filesystem::path& file, const geom::Camera& camera);

}  // namespace cs::io
