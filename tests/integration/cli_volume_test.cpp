// Volumes through the program: the analytic volumes' isosurfaces as --scene names, a scalar
// .vti file as MODEL, and the messages for what is not there or not possible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "integration/cli_run.h"
#include "support/temp_dir.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;

TEST(CliVolume, IsosurfacesOfAnalyticVolumesAndOfAScalarFile) {
  const fs::path dir = temp_dir();
  for (const char* scene : {"marschner-lobb", "sphere-sdf", "torus-sdf"}) {
    const CliResult r = run_cycleshade({"render", "--scene", scene, "--volume-samples", "32", "--size", "64x48", "-o",
                                        (dir / (std::string(scene) + ".png")).string()});
    EXPECT_EQ(r.exit_code, 0) << scene << ": " << r.err;
  }
  // A 3^3 scalar field: the distance from the centre voxel; its isosurface at 1.2.
  std::string vti = R"(<VTKFile type="ImageData" version="1.0"><ImageData WholeExtent="0 2 0 2 0 2" Origin="0 0 0" Spacing="1 1 1">
<Piece Extent="0 2 0 2 0 2"><PointData Scalars="d"><DataArray type="Float32" Name="d" format="ascii">)";
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) vti += std::to_string(std::sqrt((i - 1.0) * (i - 1) + (j - 1.0) * (j - 1) + (k - 1.0) * (k - 1))) + " ";
  vti += "</DataArray></PointData></Piece></ImageData></VTKFile>";
  std::ofstream(dir / "d.vti") << vti;
  const CliResult file = run_cycleshade({"render", (dir / "d.vti").string(), "--iso", "0.9", "--size", "64x48", "-o",
                                         (dir / "d.png").string()});
  EXPECT_EQ(file.exit_code, 0) << file.err;
  // (The gl runs without leak checks under the sanitizers: `cycleshade --backend gl` leaves
  // 112 bytes, now and then, from the EGL driver unloaded at exit, in no module LeakSanitizer
  // can name or suppress; the in-process gl tests keep their leak checks.)
  const std::vector<std::string> gl_env{"ASAN_OPTIONS=detect_leaks=0"};
  for (const char* mode : {"dvr", "mip"}) {
    for (const char* backend : {"cpu", "gl"}) {
      const bool gl = std::string(backend) == "gl";
      const CliResult r = run_cycleshade({"render", (dir / "d.vti").string(), "--volume-mode", mode, "--tf", "hot", "--backend",
                                          backend, "--gradient", "sobel", "--size", "64x48", "-o",
                                          (dir / (std::string(mode) + backend + ".png")).string()},
                                         gl ? gl_env : std::vector<std::string>{});
      EXPECT_EQ(r.exit_code, 0) << mode << " " << backend << ": " << r.err;
    }
    const CliResult a = run_cycleshade({"render", "--scene", "marschner-lobb", "--volume-samples", "24", "--volume-mode", mode,
                                        "--size", "48x36", "-o", (dir / (std::string(mode) + "-ml.png")).string()});
    EXPECT_EQ(a.exit_code, 0) << mode << ": " << a.err;
  }
  // Raw big-endian uint16: 1000 x the distance from the centre of 8^3 voxels, 866 to 6062 (read little-endian they would not be).
  {
    std::ofstream raw(dir / "r.raw", std::ios::binary);
    for (int k = 0; k < 8; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
          const auto v = static_cast<unsigned>(1000 * std::sqrt((i - 3.5) * (i - 3.5) + (j - 3.5) * (j - 3.5) + (k - 3.5) * (k - 3.5)));
          raw.put(static_cast<char>(v >> 8)).put(static_cast<char>(v & 0xFF));
        }
  }
  const CliResult raw = run_cycleshade({"render", (dir / "r.raw").string(), "--raw-dims", "8x8x8", "--raw-type", "uint16",
                                        "--raw-endian", "big", "--raw-spacing", "0.5,0.5,1", "--size", "48x36", "-o",
                                        (dir / "r.png").string()});
  EXPECT_EQ(raw.exit_code, 0) << raw.err;
  EXPECT_NE(raw.err.find("the middle of its range 866 to 6062"), std::string::npos) << raw.err;
  const CliResult wrong = run_cycleshade({"render", (dir / "r.raw").string(), "--raw-dims", "8x8x9", "--raw-type", "uint16",
                                          "-o", (dir / "w.png").string()});
  EXPECT_NE(wrong.err.find("r.raw: holds 1024 bytes; 8x8x9 uint16 after 0 header bytes need 1152"), std::string::npos) << wrong.err;
  // A volume added to another scene, drawn with its surfaces (iso on both backends' terms,
  // dvr composited up to the surfaces).
  for (const char* mode : {"iso", "dvr"}) {
    const CliResult r = run_cycleshade({"render", "--scene", "sphere", "--volume", (dir / "d.vti").string(), "--volume-mode", mode,
                                        "--size", "48x36", "-o", (dir / (std::string("with-") + mode + ".png")).string()});
    EXPECT_EQ(r.exit_code, 0) << mode << ": " << r.err;
  }
  const CliResult middle = run_cycleshade({"render", (dir / "d.vti").string(), "--size", "64x48", "-o", (dir / "m.png").string()});
  EXPECT_EQ(middle.exit_code, 0) << middle.err;
  EXPECT_NE(middle.err.find("isosurface at 0.866026, the middle of its range 0 to 1.73205"), std::string::npos) << middle.err;
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad{
      {{(dir / "d.vti").string(), "--iso", "5"}, "--iso 5: outside the volume's range 0 to 1.73205"},
      {{(dir / "d.vti").string(), "--volume-mode", "slices"}, "--volume-mode: expected iso, dvr or mip"},
      {{(dir / "d.vti").string(), "--volume-mode", "dvr", "--tf", "jet"}, "--tf: expected grey, bone, hot"},
      {{(dir / "d.vti").string(), "--volume-mode", "dvr", "--iso", "1"}, "--iso is for --volume-mode iso"},
      {{(dir / "d.vti").string(), "--volume-mode", "mip", "--tf-window", "3,1"}, "--tf-window: expected lo,hi with lo < hi"},
      {{(dir / "d.vti").string(), "--volume-mode", "dvr", "--gradient", "prewitt"}, "--gradient: expected central, central-precomputed or sobel, got 'prewitt'"},
      {{"--scene", "torus", "--volume-mode", "dvr"}, "--volume-mode dvr needs a volume"},
      {{(dir / "d.vti").string(), "--volume-mode", "dvr", "--gradient-ramp", "0.5,0.1"}, "--gradient-ramp: expected lo,hi"},
      {{"--scene", "sphere-sdf", "--volume-samples", "1"}, "--volume-samples: 2 to 1024"},
      {{(dir / "missing.nii.gz").string()}, "missing.nii.gz: no such file"},
  };
  for (const auto& [args, text] : bad)
    expect_one_line_error({"render"}, args, {"--size", "32x24", "-o", (dir / "bad.png").string()}, text,
                          (dir / "bad.png").string());
}

}  // namespace
}  // namespace cs::test
