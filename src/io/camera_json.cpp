#include "cs/io/camera_json.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cs/io/atomic_write.h"
#include "cs/io/io_error.h"
#include "cs/io/text_file.h"

namespace cs::io {

using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& key, const std::string& what) { throw std::runtime_error(key + ": " + what); }

double number(const json& j, const std::string& key) {
  if (!j.is_number()) bad(key, "expected a number");
  return j.get<double>();
}

core::Vec3 vec3(const json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 3) bad(key, "expected [x, y, z]");
  return {number(j[0], key), number(j[1], key), number(j[2], key)};
}

}  // namespace

geom::Camera camera_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, numbers out of range
    throw std::runtime_error(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::runtime_error("expected an object with eye, target and up");
  geom::Camera c;
  bool eye = false;
  for (const auto& [key, value] : j.items()) {
    if (key == "projection") {
      if (value == "perspective") c.projection = geom::Projection::Perspective;
      else if (value == "orthographic") c.projection = geom::Projection::Orthographic;
      else bad(key, "expected \"perspective\" or \"orthographic\"");
    } else if (key == "eye") {
      c.eye = vec3(value, key), eye = true;
    } else if (key == "target") {
      c.target = vec3(value, key);
    } else if (key == "up") {
      c.up = vec3(value, key);
    } else if (key == "fov_deg") {
      c.fov_y = number(value, key) * M_PI / 180;
    } else if (key == "view_height") {
      c.view_height = number(value, key);
    } else {
      bad(key, "unknown key");
    }
  }
  if (!eye) bad("eye", "missing");
  if (auto e = geom::validate(c); !e.empty()) throw std::runtime_error(e);
  return c;
}

std::string camera_to_json(const geom::Camera& c) {
  json j;
  const bool ortho = c.projection == geom::Projection::Orthographic;
  j["projection"] = ortho ? "orthographic" : "perspective";
  j["eye"] = {c.eye.x, c.eye.y, c.eye.z};
  j["target"] = {c.target.x, c.target.y, c.target.z};
  j["up"] = {c.up.x, c.up.y, c.up.z};
  if (ortho) j["view_height"] = c.view_height;
  else j["fov_deg"] = c.fov_y * 180 / M_PI;
  return j.dump(2) + "\n";
}

geom::Camera read_camera_file(const std::filesystem::path& file) {
  return parse_text_file(file, "camera file", camera_from_json);
}

void write_camera_file(const std::filesystem::path& file, const geom::Camera& camera) {
  write_text_atomically(file, camera_to_json(camera), "camera file");
}

}  // namespace cs::io
