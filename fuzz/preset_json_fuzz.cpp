// Any bytes as a preset file: either parameters that pass validation, or a
// std::runtime_error; never a crash, a hang or undefined behaviour.
#include <cs/core/presets.h>
#include <cs/io/preset_json.h>

#include <cstdlib>
#include <stdexcept>

#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const cs::core::ShadingParams p = cs::io::preset_from_json(std::string(reinterpret_cast<const char*>(data), size));
    if (!cs::core::validate(p).empty()) std::abort();  // accepted parameters must be valid
  } catch (const std::runtime_error&) {
  }
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  std::vector<std::string> seeds{R"({"from_preset": "fig8b", "cycle": {"mapping": {"spacing_deg": 5}}})",
                                 R"({"hatch": {"mapping": {"colours": [[1,0,0], 0.5], "imax": 3}}})"};
  for (const auto& name : cs::core::preset_names()) seeds.push_back(cs::io::preset_to_json(*cs::core::preset(name)));
  return seeds;
}
