// cycleshade inside ParaView 5.11 (Debian 12's), under Xvfb: the JSON that `cycleshade
// paraview-preset` writes, loaded into a representation's Shader Replacements by pvpython,
// shades the sphere as `cycleshade render` does; and `mpirun -np 2 pvbatch`, each rank
// drawing its piece and IceT compositing them, gives the image of one process.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <cs/core/presets.h>
#include <cs/core/shading_model.h>
#include <cs/flow/integrate.h>
#include <cs/io/image_writers.h>
#include <cs/io/line_export.h>

#include <glm/geometric.hpp>

#include "support/xvfb.h"

namespace cs::test {
namespace {

const std::string kScript = std::string(CS_SOURCE_DIR) + "/tests/paraview/render_sphere.py";
const std::string kPvpython = "pvpython";

struct Difference {
  double mean = 0;   // over the pixels either image covers, in 1/255
  double bad = 0;    // share of them differing by more than 13/255 (0.05) in a channel
  int pixels = 0;
};

Difference compare(const io::RgbImage& a, const io::RgbImage& b) {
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
std::pair<double, double> red_and_blue(const io::RgbImage& img) {
  int red = 0, blue = 0;
  for (std::size_t p = 0; p < img.rgb.size(); p += 3) {
    red += img.rgb[p] > img.rgb[p + 2] + 0.15f;
    blue += img.rgb[p + 2] > img.rgb[p] + 0.15f;
  }
  const double n = static_cast<double>(img.rgb.size() / 3);
  return {red / n, blue / n};
}

class ParaView : public XvfbTest {
 protected:
  void SetUp() override {
    XvfbTest::SetUp();
    ASSERT_EQ(std::system("command -v pvpython >/dev/null && command -v pvbatch >/dev/null && command -v mpirun >/dev/null"), 0)
        << "ParaView and Open MPI are needed (scripts/install-deps installs python3-paraview and openmpi-bin)";
  }
  // Runs a shell command with this test's display; its output goes to `log`.
  int run(const std::string& command, const std::string& log) const {
    return std::system((display_env() + " " + command + " >" + (dir / log).string() + " 2>&1").c_str());
  }
  fs::path preset(const std::string& name, const std::string& args) const {
    const fs::path file = dir / (name + ".json");
    EXPECT_EQ(run(std::string(CS_CYCLESHADE_EXE) + " paraview-preset " + args + " -o " + file.string(), name + ".log"), 0)
        << slurp(dir / (name + ".log"));
    return file;
  }
};

TEST_F(ParaView, PresetsShadeTheSphereAsCycleshadeRenderDoes) {
  struct Case {
    std::string name, args;
    double mean, bad;
  };
  // Tolerances: ParaView draws a 512 x 256 sphere with interpolated normals, cycleshade the
  // exact one, in float against double. A normal interpolated over a triangle errs by about
  // (pi / 256)^2 / 8 = 2e-5 rad, the steepest stripes (1 degree wide, 35 per radian) move by
  // 1e-3 of their height: seen, 0.12/255 on average, and below 0.01% of the pixels past
  // 0.05 (the rim, rasterised a little differently). With anti-aliasing, VTK's dFdx (coarse,
  // per 2 x 2 quad) meets the CPU's one-sided differences: levels differ where they change
  // fast, seen 0.54/255 and 0.6% of the pixels.
  const Case cases[] = {{"default", "--aa off", 0.5, 0.002},
                        {"default-aa", "--aa on", 1.5, 0.015},
                        {"hatched", "--preset hatched --aa off", 0.5, 0.002},
                        {"zebra", "--preset zebra --aa off", 1.0, 0.005},
                        {"fig8b", "--preset fig8b --aa off --light 0.2,0.9,0.6", 0.5, 0.002}};
  for (const Case& c : cases) {
    const fs::path json = preset(c.name, c.args);
    const fs::path pv = dir / (c.name + "-paraview.png"), cs = dir / (c.name + "-cycleshade.png");
    ASSERT_EQ(run(kPvpython + " " + kScript + " " + json.string() + " " + pv.string() + " 300 300", c.name + "-pv.log"), 0)
        << slurp(dir / (c.name + "-pv.log"));
    std::string render = std::string(CS_CYCLESHADE_EXE) + " render --scene sphere --backend cpu --size 300x300 -o " +
                         cs.string() + " " + c.args;
    ASSERT_EQ(run(render, c.name + "-cs.log"), 0) << slurp(dir / (c.name + "-cs.log"));
    const Difference d = compare(io::read_png(pv), io::read_png(cs));
    EXPECT_GT(d.pixels, 300 * 300 / 3) << c.name;  // the sphere fills 80% of the height
    EXPECT_LT(d.mean, c.mean) << c.name;
    EXPECT_LT(d.bad, c.bad) << c.name;
  }
}

TEST_F(ParaView, TwoPvbatchRanksCompositeTheImageOfOneProcess) {
  const fs::path json = preset("default", "");
  const fs::path one = dir / "one.png", two = dir / "two.png", ranks = dir / "ranks.png";
  const std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -np 2 pvbatch " + kScript + " " + json.string();
  ASSERT_EQ(run(kPvpython + " " + kScript + " " + json.string() + " " + one.string() + " 300 300", "one.log"), 0)
      << slurp(dir / "one.log");
  ASSERT_EQ(run(mpirun + " " + two.string() + " 300 300", "two.log"), 0) << slurp(dir / "two.log");
  const Difference d = compare(io::read_png(one), io::read_png(two));
  EXPECT_LT(d.mean, 0.05) << "two ranks composited differ from one process";
  EXPECT_EQ(d.bad, 0.0);
  // Both ranks drew: coloured by the rank, red (rank 0) and blue (rank 1) halves.
  ASSERT_EQ(run(mpirun + " " + ranks.string() + " 300 300 by-rank", "ranks.log"), 0) << slurp(dir / "ranks.log");
  const auto [red, blue] = red_and_blue(io::read_png(ranks));
  EXPECT_GT(red, 0.12);
  EXPECT_GT(blue, 0.12);
}

TEST_F(ParaView, AClientOfATwoRankPvserverRendersRemotelyAndLocally) {
  const fs::path json = preset("default", "");
  const fs::path one = dir / "one.png";
  ASSERT_EQ(run(kPvpython + " " + kScript + " " + json.string() + " " + one.string() + " 300 300", "one.log"), 0)
      << slurp(dir / "one.log");
  for (const std::string remote : {"on", "off"}) {
    // A server on two ranks for one client (it ends when the client goes).
    const int port = 21000 + 10 * display + (remote == "on" ? 1 : 2);
    const fs::path server_log = dir / ("server-" + remote + ".log");
    Child server({"mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", "pvserver",
                  "--server-port=" + std::to_string(port)},
                 {display_env()}, server_log);
    ASSERT_TRUE(wait_for(server_log, "Accepting connection", 1, 60)) << slurp(server_log);
    const fs::path out = dir / ("client-" + remote + ".png");
    // Remote rendering: coloured by rank, so the picture shows both server ranks drew it.
    const std::string extra = remote == "on" ? " by-rank" : "";
    ASSERT_EQ(run(kPvpython + " " + kScript + " " + json.string() + " " + out.string() + " 300 300" + extra +
                      " server=localhost:" + std::to_string(port) + " remote=" + remote,
                  "client-" + remote + ".log"),
              0)
        << slurp(dir / ("client-" + remote + ".log")) << slurp(server_log);
    if (remote == "on") {
      const auto [red, blue] = red_and_blue(io::read_png(out));
      EXPECT_GT(red, 0.12);
      EXPECT_GT(blue, 0.12);
    } else {
      // The geometry delivered to the client and drawn there: the image of one process.
      const Difference d = compare(io::read_png(one), io::read_png(out));
      EXPECT_LT(d.mean, 0.05);
    }
  }
}

TEST_F(ParaView, LinesWithTheirTangentsAsNormalsAreShadedByEquation7) {
  // Straight lines in many directions, written with their tangents as `cycleshade
  // streamlines` writes them, seen in parallel projection: along each line T, V = (0, 0, 1)
  // and the light are constant, so ParaView's colour at its middle must be core's
  // shade_curve of them (Eq. 7, the illuminated lines' diffuse term).
  std::vector<flow::FieldLine> lines;
  std::vector<core::Vec3> centres, tangents;
  for (int k = 0; k < 12; ++k) {
    const double theta = core::radians(15.0 * k), phi = core::radians(-50.0 + 9.0 * k);
    const core::Vec3 t{std::cos(theta) * std::cos(phi), std::sin(theta) * std::cos(phi), std::sin(phi)};
    const core::Vec3 c{-1.5 + 1.0 * (k % 4), -1.0 + 1.0 * (k / 4), 0.0};
    flow::FieldLine line;
    for (int i = 0; i <= 20; ++i) line.points.push_back(c + (i / 20.0 - 0.5) * 0.6 * t), line.times.push_back(i);
    lines.push_back(line);
    centres.push_back(c), tangents.push_back(t);
  }
  const fs::path vtp = dir / "lines.vtp";
  io::write_lines_vtp(vtp, lines);
  const int w = 400, h = 300;
  const double scale = 1.6;  // world units from the centre to the top
  for (const std::string preset_name : {"visualization", "kinks"}) {
    const fs::path json = preset("lines-" + preset_name, "--lines --aa off --preset " + preset_name);
    const fs::path pv = dir / ("lines-" + preset_name + ".png");
    ASSERT_EQ(run(kPvpython + " " + std::string(CS_SOURCE_DIR) + "/tests/paraview/render_lines.py " + vtp.string() + " " +
                      json.string() + " " + pv.string() + " " + std::to_string(w) + " " + std::to_string(h) +
                      " 0,0,5 0,0,0 0,1,0 parallel:" + std::to_string(scale) + " 7",
                  "lines-" + preset_name + ".log"),
              0)
        << slurp(dir / ("lines-" + preset_name + ".log"));
    const io::RgbImage img = io::read_png(pv);
    const core::ShadingModel model(*core::preset(preset_name), core::Eval::Direct);
    const core::Vec3 light = glm::normalize(core::Vec3{0.5, 0.7, 1.0});  // the presets' default, camera space
    for (std::size_t k = 0; k < centres.size(); ++k) {
      const int x = static_cast<int>(std::floor(w / 2.0 + centres[k].x * (h / 2.0) / scale));
      const int y = static_cast<int>(std::floor(h / 2.0 - centres[k].y * (h / 2.0) / scale));
      const core::Rgb expected = model.shade_curve({tangents[k], light, {0, 0, 1}, {0, 1, 0}}).colour;
      const std::size_t p = 3 * (static_cast<std::size_t>(y) * img.width + x);
      for (int c = 0; c < 3; ++c)  // 8 bits and float: within 2/255
        EXPECT_NEAR(img.rgb[p + c], expected[c], 2.0 / 255) << preset_name << " line " << k << " channel " << c;
    }
  }
}

TEST_F(ParaView, StreamTracerLinesOfTheMotorbikeAreCycleShaded) {
  // ParaView's own StreamTracer through the solver's cells (../shared/data/motorbike, not in
  // every checkout: skipped without it, as the other motorbike tests are), its lines in a
  // lines preset. Upstream of the bike only lines are on screen: cycle shading puts stripes
  // along them, so their grey varies far more than that of the same lines illuminated
  // (`--lines --preset phong`, the same pipeline).
  const fs::path data = fs::path(CS_SOURCE_DIR) / ".." / "shared" / "data" / "motorbike";
  if (!fs::exists(data / "near_cells.vtu")) GTEST_SKIP() << data << " is not here";
  const fs::path surface = preset("surface", "");
  double sd[2] = {0, 0};
  const char* presets[2] = {"kinks", "phong"};
  for (int k = 0; k < 2; ++k) {
    const fs::path lines = preset(std::string("lines-") + presets[k], std::string("--lines --preset ") + presets[k]);
    const fs::path out = dir / (std::string("streamlines-") + presets[k] + ".png");
    const std::string log = std::string("streamlines-") + presets[k] + ".log";
    ASSERT_EQ(run(kPvpython + " " + std::string(CS_SOURCE_DIR) + "/scripts/paraview-streamlines.py " +
                      (data / "near_cells.vtu").string() + " " + (data / "surface.stl").string() + " " +
                      surface.string() + " " + lines.string() + " " + out.string() + " 640 400",
                  log),
              0)
        << slurp(dir / log);
    EXPECT_NE(slurp(dir / log).find("lines 8"), std::string::npos) << slurp(dir / log);  // 80-odd lines traced
    const io::RgbImage img = io::read_png(out);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int y = 20; y < 220; ++y)
      for (int x = 60; x < 130; ++x) {
        const float v = img.rgb[3 * (static_cast<std::size_t>(y) * img.width + x)];
        if (std::abs(v - img.rgb[0]) < 0.1f) continue;  // background
        sum += v, sum2 += v * v, ++n;
      }
    ASSERT_GT(n, 1000) << presets[k] << ": the lines upstream";
    sd[k] = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  }
  // Seen: 0.17 against 0.04.
  EXPECT_GT(sd[0], 0.1) << "stripes along the lines";
  EXPECT_GT(sd[0], 2.5 * sd[1]) << "cycle " << sd[0] << ", illuminated lines " << sd[1];
}

TEST(ParaViewPresets, EveryBuiltInPresetIsGeneratedAtBuildTime) {
  // apps/cycleshade/CMakeLists.txt lists the presets for build/paraview/: it must name each
  // of core's, and its files must be what the program writes now.
  const fs::path built = fs::path(CS_TEST_OUTPUT_DIR).parent_path() / "paraview";
  const fs::path dir = temp_dir();
  for (const std::string& name : core::preset_names()) {
    const fs::path file = built / ("cycleshade-" + name + ".json");
    ASSERT_TRUE(fs::exists(file)) << file << ": add " << name << " to paraview_presets";
    const fs::path now = dir / (name + ".json");
    ASSERT_EQ(std::system((std::string(CS_CYCLESHADE_EXE) + " paraview-preset --preset " + name + " -o " + now.string() +
                           " >/dev/null").c_str()),
              0);
    EXPECT_EQ(slurp(file), slurp(now)) << name;
    EXPECT_NE(slurp(now).find("//VTK::Light::Impl"), std::string::npos);
  }
}

}  // namespace
}  // namespace cs::test
