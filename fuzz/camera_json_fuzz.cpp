// Any bytes as a camera file: either a camera that passes validation, or a
// std::runtime_error; never a crash, a hang or undefined behaviour.
#include <cs/io/camera_json.h>

#include <cstdlib>
#include <stdexcept>

#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const cs::geom::Camera c = cs::io::camera_from_json(std::string(reinterpret_cast<const char*>(data), size));
    if (!cs::geom::validate(c).empty()) std::abort();  // accepted cameras must be valid
  } catch (const std::runtime_error&) {
  }
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  cs::geom::Camera ortho;
  ortho.projection = cs::geom::Projection::Orthographic;
  return {cs::io::camera_to_json(cs::geom::Camera{}), cs::io::camera_to_json(ortho),
          R"({"eye": [1, 2, 3], "up": [0, 0, 1]})"};
}
