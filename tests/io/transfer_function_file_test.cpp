// Transfer functions from JSON: our form over a given window, ParaView's exported colour map
// (its data positions set the window), and broken files named.
#include <cs/io/io_error.h>
#include <cs/io/transfer_function_file.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(TransferFunctionFile, OursAndParaViewsColourMap) {
  const fs::path dir = test::temp_dir();
  const auto a = read_transfer_function(
      write(dir, "ours.json", R"({"points": [{"at": 0, "rgb": [0, 0, 1], "opacity": 0}, {"at": 1, "rgb": [1, 0, 0], "opacity": 0.8}]})"),
      100, 300);
  EXPECT_NEAR(a.at(200).rgb.r, 0.5, 1e-12);
  EXPECT_NEAR(a.at(200).opacity, 0.4, 1e-12);
  EXPECT_NEAR(a.at(50).opacity, 0.0, 1e-12);  // below the window: the first point
  // As ParaView's "Export Color Map" writes it: data positions -1000..3000 (a CT's HU).
  const auto p = read_transfer_function(write(dir, "pv.json", R"([{"ColorSpace": "RGB", "Name": "ct",
      "RGBPoints": [-1000, 0, 0, 0, 1000, 1, 0.5, 0, 3000, 1, 1, 1],
      "Points": [-1000, 0, 0.5, 0, 200, 0, 0.5, 0, 3000, 1, 0.5, 0]}])"),
                                        0, 1);
  EXPECT_DOUBLE_EQ(p.lo(), -1000);
  EXPECT_DOUBLE_EQ(p.hi(), 3000);
  EXPECT_NEAR(p.at(0).rgb.r, 0.5, 1e-9);          // halfway to the colour at 1000
  EXPECT_NEAR(p.at(0).opacity, 0.0, 1e-9);        // transparent up to 200
  EXPECT_NEAR(p.at(1600).opacity, 0.5, 1e-9);     // then linear to 1 at 3000
  EXPECT_NEAR(p.at(2000).rgb.g, 0.75, 1e-9);
}

TEST(TransferFunctionFile, BrokenFilesAreNamed) {
  const fs::path dir = test::temp_dir();
  const auto error_of = [&](const std::string& name, const std::string& text) {
    try {
      (void)read_transfer_function(write(dir, name, text), 0, 1);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("a.json", "{").find("a.json: is not a transfer function"), std::string::npos);
  EXPECT_NE(error_of("b.json", R"({"colours": []})").find("neither"), std::string::npos);
  EXPECT_NE(error_of("c.json", R"({"points": [{"at": 0, "rgb": [0, 0, 0], "opacity": 0}]})").find("at least two points"),
            std::string::npos);
  EXPECT_NE(error_of("d.json", R"({"points": [{"at": 0, "rgb": [0, 0, 0], "opacity": 0}, {"at": 1, "rgb": [0, 0, 0], "opacity": 2}]})")
                .find("opacities"),
            std::string::npos);
  EXPECT_NE(error_of("e.json", R"({"points": [{"at": 0, "rgb": [0, 0], "opacity": 0}, {"at": 1, "rgb": [0, 0, 0], "opacity": 1}]})")
                .find("three numbers"),
            std::string::npos);
  EXPECT_NE(error_of("f.json", R"([{"RGBPoints": [0, 0, 0, 0]}])").find("at least two points"), std::string::npos);
  EXPECT_NE(error_of("g.json", R"({"points": [{"at": 0, "rgb": [0, 0, 0], "opacity": 0, "alpha": 1}, {"at": 1, "rgb": [0, 0, 0], "opacity": 1}]})")
                .find("unknown key 'alpha'"),
            std::string::npos);
}

}  // namespace
}  // namespace cs::io
