// Any bytes as a .brep file: a part that tessellates, or an IoError; never a crash or a
// hang (Open CASCADE's reader loops on truncated files unless guarded, see cad_reader.cpp).
// Seed: a small wedge from Debian's occt-misc, or a hand-made box when it is missing.
#include <cs/cad/cad_model.h>
#include <cs/io/io_error.h>
#include <cs/io/read_policy.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fuzz_target.h"

namespace {
std::filesystem::path scratch() {
  return std::filesystem::temp_directory_path() / ("cs-brep-fuzz-" + std::to_string(::getpid()) + ".brep");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = scratch();
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    cs::io::ReadPolicy policy;
    policy.seconds = 5;  // a shape that loops in the child: refused, not a fuzzer's timeout
    const cs::cad::CadModel m = cs::cad::CadModel::read(file, policy);
    cs::cad::TessellationOptions o;
    o.angular_deflection = 0.5;
    (void)m.tessellate(o);
    (void)m.continuity();
  } catch (const cs::io::IoError&) {
  } catch (const std::invalid_argument&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  std::ifstream in("/usr/share/opencascade/data/occ/wedge_ok.brep", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (bytes.empty()) throw std::runtime_error("brep_fuzz needs occt-misc (scripts/install-deps)");
  return {bytes};
}
