#pragma once
// What the ParaView tests share (paraview_test.cpp: our shader-replacement presets;
// paraview_plugin_test.cpp: the Cycle Shading plugin): ParaView's programs under this
// test's Xvfb, the image comparison, and a preset file written by `cycleshade
// paraview-preset`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <string>
#include <utility>

#include <cs/io/image_writers.h>

#include "support/xvfb.h"

namespace cs::test {

inline const std::string kScript = std::string(CS_SOURCE_DIR) + "/tests/paraview/render_sphere.py";
inline const std::string kPvpython = "pvpython";

struct Difference {
  double mean = 0;   // over the pixels either image covers, in 1/255
  double bad = 0;    // share of them differing by more than 13/255 (0.05) in a channel
  int pixels = 0;
};

inline Difference compare(const io::RgbImage& a, const io::RgbImage& b) {
  Difference d;
  if (a.width != b.width || a.height != b.height) return {1e9, 1, 0};
  const float* bg_a = &a.rgb[0];
  const float* bg_b = &b.rgb[0];
  double sum = 0;
  int bad = 0;
  for (std::size_t p = 0; p < a.rgb.size(); p += 3) {
    bool covered = false;
    for (int c = 0; c < 3; ++c) covered = covered || a.rgb[p + c] != bg_a[c] || b.rgb[p + c] != bg_b[c];
    if (!covered) continue;
    float worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.rgb[p + c] - b.rgb[p + c]));
    sum += 255.0 * worst, bad += worst > 0.05f, ++d.pixels;
  }
  d.mean = sum / std::max(d.pixels, 1);
  d.bad = static_cast<double>(bad) / std::max(d.pixels, 1);
  return d;
}

// The share of the image's pixels that are clearly red, and clearly blue.
inline std::pair<double, double> red_and_blue(const io::RgbImage& img) {
  int red = 0, blue = 0;
  for (std::size_t p = 0; p < img.rgb.size(); p += 3) {
    red += img.rgb[p] > img.rgb[p + 2] + 0.15f;
    blue += img.rgb[p + 2] > img.rgb[p] + 0.15f;
  }
  const double n = static_cast<double>(img.rgb.size() / 3);
  return {red / n, blue / n};
}

// The two ways our shading gets into ParaView: shader-replacement presets (JSON files of
// `cycleshade paraview-preset`) and the Cycle Shading plugin's representation.
enum class Route { Presets, Plugin };
inline void PrintTo(Route r, std::ostream* os) { *os << (r == Route::Plugin ? "the plugin" : "preset files"); }

// What a case shades with, in terms both routes and `cycleshade render` understand.
struct Shading {
  std::string preset = "default";
  bool aa = true;
  std::string light;  // "x,y,z" towards the light in camera space; empty: the default
};

class ParaView : public XvfbTest, public testing::WithParamInterface<Route> {
 protected:
  void SetUp() override {
    XvfbTest::SetUp();
    ASSERT_EQ(std::system("command -v pvpython >/dev/null && command -v pvbatch >/dev/null && command -v mpirun >/dev/null"), 0)
        << "ParaView and Open MPI are needed (scripts/install-deps installs python3-paraview and openmpi-bin)";
  }
  [[nodiscard]] bool plugin() const { return GetParam() == Route::Plugin; }
  // The environment of ParaView's programs: this test's display, and for the plugin the
  // folder ParaView loads it from in every process (PV_PLUGIN_PATH).
  [[nodiscard]] std::string env() const {
#ifdef CS_PARAVIEW_PLUGIN_DIR
    if (plugin()) return display_env() + " PV_PLUGIN_PATH=" + CS_PARAVIEW_PLUGIN_DIR;
#endif
    return display_env();
  }
  // mpirun, passing the environment on to its ranks.
  [[nodiscard]] std::string mpirun(int ranks, const std::string& program) const {
    return "mpirun --allow-run-as-root --oversubscribe" + std::string(plugin() ? " -x PV_PLUGIN_PATH" : "") + " -np " +
           std::to_string(ranks) + " " + program;
  }
  // Runs a shell command with env(); its output goes to `log`.
  int run(const std::string& command, const std::string& log) const {
    return std::system((env() + " " + command + " >" + (dir / log).string() + " 2>&1").c_str());
  }
  fs::path preset(const std::string& name, const std::string& args) const {
    const fs::path file = dir / (name + ".json");
    EXPECT_EQ(run(std::string(CS_CYCLESHADE_EXE) + " paraview-preset " + args + " -o " + file.string(), name + ".log"), 0)
        << slurp(dir / (name + ".log"));
    return file;
  }
  // `cycleshade render`'s options for `s`.
  static std::string cycleshade_args(const Shading& s) {
    return "--preset " + s.preset + " --aa " + (s.aa ? "on" : "off") + (s.light.empty() ? "" : " --light " + s.light);
  }
  // The scripts' shading spec (scripts/cycleshade_paraview.py) for `s` by this test's
  // route: a preset file written now (named `name`), or the plugin with properties.
  std::string spec(const std::string& name, const Shading& s, bool lines = false) const {
    if (!plugin()) return preset(name, cycleshade_args(s) + (lines ? " --lines" : "")).string();
    std::string light = s.light;
    std::replace(light.begin(), light.end(), ',', ':');
    return "plugin:" + s.preset + ",CyclePatternAntiAliasing=" + (s.aa ? "1" : "0") +
           (light.empty() ? "" : ",CycleLightDirection=" + light);
  }
  // The sphere drawn by pvpython (render_sphere.py) with `spec` and `options`, into `png`.
  void paraview_sphere(const std::string& spec_text, const fs::path& png, const std::string& options = "") const {
    const std::string log = png.stem().string() + ".log";
    ASSERT_EQ(run(kPvpython + " " + kScript + " " + spec_text + " " + png.string() + " 300 300 " + options, log), 0)
        << slurp(dir / log);
  }
  // The same sphere drawn by `cycleshade render --backend cpu` with `args`.
  void cycleshade_sphere(const std::string& args, const fs::path& png) const {
    const std::string log = png.stem().string() + ".log";
    ASSERT_EQ(run(std::string(CS_CYCLESHADE_EXE) + " render --scene sphere --backend cpu --size 300x300 -o " +
                      png.string() + " " + args,
                  log),
              0)
        << slurp(dir / log);
  }
};

}  // namespace cs::test
