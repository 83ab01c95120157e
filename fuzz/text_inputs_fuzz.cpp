// Any bytes as each of the small text inputs we parse ourselves (the first byte picks one):
// a seeds CSV (--seeds), a transfer function JSON (--tf), a study file and a study's event
// script. Their values, or the reader's one error; never a crash or a hang.
#include <cs/geom/transfer_function.h>
#include <cs/io/io_error.h>
#include <cs/io/points_csv.h>
#include <cs/io/transfer_function_file.h>
#include <cs/study/event_script.h>
#include <cs/study/study_config.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fuzz_target.h"

namespace {
std::string with_kind(int kind, const std::string& bytes) { return std::string(1, static_cast<char>(kind)) + bytes; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int kind = data[0] % 4;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto file = std::filesystem::temp_directory_path() / ("cs-text-fuzz-" + std::to_string(::getpid()) + ".txt");
  std::ofstream(file, std::ios::binary) << text;
  try {
    switch (kind) {
      case 0:
        for (const auto& p : cs::io::read_points_csv(file))
          if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) std::abort();
        break;
      case 1: (void)cs::io::read_transfer_function(file, 0, 1).at(0.5); break;
      case 2: (void)cs::study::study_to_json(cs::study::study_from_json(text)); break;
      case 3: (void)cs::study::parse_event_script(text); break;
    }
  } catch (const cs::io::IoError&) {
  } catch (const std::runtime_error&) {  // the study readers' "line N: ..." and JSON errors
  } catch (const std::invalid_argument&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  return {with_kind(0, "x,y,z\n0,0,0\n1,2,3\n-1.5,2e3,0.25\n"),
          with_kind(1, R"({"points":[{"at":0,"rgb":[0,0,0],"opacity":0},{"at":1,"rgb":[1,1,1],"opacity":1}]})"),
          with_kind(1, R"([{"Name":"cool","RGBPoints":[0,0,0,1,1,1,0,0],"Points":[0,0,0.5,0,1,1,0.5,0]}])"),
          with_kind(2, cs::study::study_to_json(cs::study::paper_study())),
          with_kind(3, "# a session\n0 text P01\n+100 key enter\n+500 drag -0.5 0 0.5 0.2\n+100 answer right\n+50 shot\n")};
}
