// cycleshade inside ParaView 5.11 (Debian 12's), under Xvfb, by both routes (Route): the
// JSON that `cycleshade paraview-preset` writes, loaded into a representation's Shader
// Replacements, and the Cycle Shading plugin's representation (src/paraview), where it is
// built. Each shades the sphere as `cycleshade render` does; `mpirun -np 2 pvbatch`, each
// rank drawing its piece and IceT compositing them, gives the image of one process; a
// client of a two-rank pvserver works with remote rendering on and off; lines are shaded
// by Eq. 7. The plugin's own properties, light and errors are tested after those.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <cs/core/presets.h>
#include <cs/core/shading_model.h>
#include <cs/flow/integrate.h>
#include <cs/io/image_writers.h>
#include <cs/io/line_export.h>

#include <glm/geometric.hpp>

#include "paraview/paraview_fixture.h"
#include "support/require.h"

namespace cs::test {
namespace {

TEST_P(ParaView, TheSphereIsShadedAsCycleshadeRenderDoes) {
  struct Case {
    std::string name;
    Shading shading;
    double mean, bad;
  };
  // Tolerances: ParaView draws a 512 x 256 sphere with interpolated normals, cycleshade the
  // exact one, in float against double. A normal interpolated over a triangle errs by about
  // (pi / 256)^2 / 8 = 2e-5 rad, the steepest stripes (1 degree wide, 35 per radian) move by
  // 1e-3 of their height: seen, 0.12/255 on average, and below 0.01% of the pixels past
  // 0.05 (the rim, rasterised a little differently). With anti-aliasing, VTK's dFdx (coarse,
  // per 2 x 2 quad) meets the CPU's one-sided differences: levels differ where they change
  // fast, seen 0.54/255 and 0.6% of the pixels. Both routes run the same GLSL.
  const Case cases[] = {{"default", {"default", false, ""}, 0.5, 0.002},
                        {"default-aa", {"default", true, ""}, 1.5, 0.015},
                        {"hatched", {"hatched", false, ""}, 0.5, 0.002},
                        {"zebra", {"zebra", false, ""}, 1.0, 0.005},
                        {"fig8b", {"fig8b", false, "0.2,0.9,0.6"}, 0.5, 0.002}};
  for (const Case& c : cases) {
    const fs::path pv = dir / (c.name + "-paraview.png"), cs = dir / (c.name + "-cycleshade.png");
    paraview_sphere(spec(c.name, c.shading), pv);
    cycleshade_sphere(cycleshade_args(c.shading), cs);
    const Difference d = compare(io::read_png(pv), io::read_png(cs));
    EXPECT_GT(d.pixels, 300 * 300 / 3) << c.name;  // the sphere fills 80% of the height
    EXPECT_LT(d.mean, c.mean) << c.name;
    EXPECT_LT(d.bad, c.bad) << c.name;
  }
}

TEST_P(ParaView, TwoPvbatchRanksCompositeTheImageOfOneProcess) {
  const std::string shading = spec("default", {});
  const fs::path one = dir / "one.png", two = dir / "two.png", ranks = dir / "ranks.png";
  const std::string pvbatch = mpirun(2, "pvbatch " + kScript + " " + shading);
  paraview_sphere(shading, one);
  ASSERT_EQ(run(pvbatch + " " + two.string() + " 300 300", "two.log"), 0) << slurp(dir / "two.log");
  const Difference d = compare(io::read_png(one), io::read_png(two));
  EXPECT_LT(d.mean, 0.05) << "two ranks composited differ from one process";
  EXPECT_EQ(d.bad, 0.0);
  // Both ranks drew: coloured by the rank, red (rank 0) and blue (rank 1) halves.
  ASSERT_EQ(run(pvbatch + " " + ranks.string() + " 300 300 by-rank", "ranks.log"), 0) << slurp(dir / "ranks.log");
  const auto [red, blue] = red_and_blue(io::read_png(ranks));
  EXPECT_GT(red, 0.12);
  EXPECT_GT(blue, 0.12);
}

TEST_P(ParaView, AClientOfATwoRankPvserverRendersRemotelyAndLocally) {
  const std::string shading = spec("default", {});
  const fs::path one = dir / "one.png";
  paraview_sphere(shading, one);
  for (const std::string remote : {"on", "off"}) {
    // A server on two ranks for one client (it ends when the client goes).
    const int port = 21000 + 10 * display + (remote == "on" ? 1 : 2) + (plugin() ? 4 : 0);
    const fs::path server_log = dir / ("server-" + remote + ".log");
    Child server({"sh", "-c", "exec env " + env() + " " + mpirun(2, "pvserver --server-port=" + std::to_string(port))}, {},
                 server_log);
    ASSERT_TRUE(wait_for(server_log, "Accepting connection", 1, 60)) << slurp(server_log);
    const fs::path out = dir / ("client-" + remote + ".png");
    // Remote rendering: coloured by rank, so the picture shows both server ranks drew it.
    paraview_sphere(shading, out,
                    std::string(remote == "on" ? "by-rank" : "") + " server=localhost:" + std::to_string(port) +
                        " remote=" + remote);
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

TEST_P(ParaView, LinesWithTheirTangentsAsNormalsAreShadedByEquation7) {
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
    const std::string shading = spec("lines-" + preset_name, {preset_name, false, ""}, true);
    const fs::path pv = dir / ("lines-" + preset_name + ".png");
    ASSERT_EQ(run(kPvpython + " " + std::string(CS_SOURCE_DIR) + "/tests/paraview/render_lines.py " + vtp.string() + " " +
                      shading + " " + pv.string() + " " + std::to_string(w) + " " + std::to_string(h) +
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

TEST_P(ParaView, StreamTracerLinesOfTheMotorbikeAreCycleShaded) {
  // ParaView's own StreamTracer through the solver's cells (../shared/data/motorbike, not in
  // every checkout: skipped without it, as the other motorbike tests are), its lines in a
  // lines preset. Upstream of the bike only lines are on screen: cycle shading puts stripes
  // along them, so their grey varies far more than that of the same lines illuminated
  // (`--lines --preset phong`, the same pipeline).
  const fs::path data = fs::path(CS_SOURCE_DIR) / ".." / "shared" / "data" / "motorbike";
  if (!fs::exists(data / "near_cells.vtu")) CS_SKIP_OR_FAIL_IN_CI(data << " is not here");
  const std::string surface = spec("surface", {});
  double sd[2] = {0, 0};
  const char* presets[2] = {"kinks", "phong"};
  for (int k = 0; k < 2; ++k) {
    const std::string lines = spec(std::string("lines-") + presets[k], {presets[k], true, ""}, true);
    const fs::path out = dir / (std::string("streamlines-") + presets[k] + ".png");
    const std::string log = std::string("streamlines-") + presets[k] + ".log";
    ASSERT_EQ(run(kPvpython + " " + std::string(CS_SOURCE_DIR) + "/scripts/paraview-streamlines.py " +
                      (data / "near_cells.vtu").string() + " " + (data / "surface.stl").string() + " " +
                      surface + " " + lines + " " + out.string() + " 640 400",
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

// The plugin alone: its properties, its light fixed to the world, its filter, its errors.
class ParaViewPlugin : public ParaView {};

TEST_P(ParaViewPlugin, TheGuiClientLoadsItAndShadesAsPvpythonDoes) {
  // The Qt client (paraview) runs render_sphere.py as its startup script and exits; the
  // script's arguments come through a small wrapper, since --script takes none.
  const fs::path gui = dir / "gui.png", batch = dir / "pvpython.png", wrapper = dir / "gui.py";
  std::ofstream(wrapper) << "import sys\nsys.argv = ['render_sphere.py', 'plugin:hatched', '" << gui.string()
                         << "', '300', '300']\nexec(open('" << kScript << "').read(), {'__file__': '" << kScript
                         << "', '__name__': '__main__'})\n";
  // (timeout: a client that waits on a dialog must not hold the suite.)
  ASSERT_EQ(run("timeout 120 paraview --script=" + wrapper.string() + " --exit", "gui.log"), 0) << slurp(dir / "gui.log");
  ASSERT_TRUE(fs::exists(gui)) << slurp(dir / "gui.log");
  paraview_sphere("plugin:hatched", batch);
  const Difference d = compare(io::read_png(gui), io::read_png(batch));
  EXPECT_GT(d.pixels, 300 * 300 / 3);
  EXPECT_LT(d.mean, 0.05);
}

TEST_P(ParaViewPlugin, ItsPropertiesChangeThePresetAsCycleshadesOptionsDo) {
  struct Case {
    std::string name, properties, args;
  };
  const Case cases[] = {
      {"spacing-profile", ",CycleSpacing=20.0,CycleWidth=4.0,CycleProfile=1", "--spacing 20 --width 4 --profile hat"},
      {"mode-hatched", ",CycleShadingMode=2,HatchSpacing=15.0,HatchWidth=3.0", "--mode hatched --hspacing 15 --hwidth 3"},
      {"mode-zebra", ",CycleShadingMode=3", "--mode zebra"},
      {"mode-phong", ",CycleShadingMode=4", "--mode phong"}};
  for (const Case& c : cases) {
    const fs::path pv = dir / (c.name + "-paraview.png"), cs = dir / (c.name + "-cycleshade.png");
    paraview_sphere("plugin:default,CyclePatternAntiAliasing=0" + c.properties, pv);
    cycleshade_sphere("--preset default --aa off " + c.args, cs);
    const Difference d = compare(io::read_png(pv), io::read_png(cs));
    EXPECT_LT(d.mean, 1.0) << c.name;  // as the presets' cases
    EXPECT_LT(d.bad, 0.005) << c.name;
  }
}

TEST_P(ParaViewPlugin, AChangeAfterTheFirstFramesRebuildsTheShader) {
  // As in the GUI: drawn with one preset, then switched to another and drawn again, it
  // shows the other, as if it had started with it.
  const fs::path changed = dir / "changed.png", fresh = dir / "fresh.png", before = dir / "before.png";
  paraview_sphere("plugin:default", changed, "then=CycleShadingPreset=hatched");
  paraview_sphere("plugin:hatched", fresh);
  paraview_sphere("plugin:default", before);
  EXPECT_LT(compare(io::read_png(changed), io::read_png(fresh)).mean, 0.05);
  EXPECT_GT(compare(io::read_png(changed), io::read_png(before)).mean, 5.0);
}

TEST_P(ParaViewPlugin, ALightFixedToTheWorldIsTheCameraLightOfTheView) {
  // From the eye E looking at the centre with y up, VTK's view rotation has the rows right,
  // up and back: the world's light w is (right.w, up.w, back.w) to the camera.
  const core::Vec3 eye{2.1, 1.2, 2.5}, world{-0.4, 0.8, 0.3};
  const core::Vec3 back = glm::normalize(eye), right = glm::normalize(glm::cross(core::Vec3{0, 1, 0}, back));
  const core::Vec3 up = glm::cross(back, right);
  const auto colon = [](const core::Vec3& v) {
    return std::to_string(v.x) + ":" + std::to_string(v.y) + ":" + std::to_string(v.z);
  };
  const std::string camera = "camera=2.1,1.2,2.5", base = "plugin:default,CyclePatternAntiAliasing=0,";
  const fs::path fixed_to_world = dir / "world.png", its_camera_light = dir / "camera.png", other = dir / "other.png";
  paraview_sphere(base + "CycleLightFixedTo=1,CycleLightDirection=" + colon(world), fixed_to_world, camera);
  paraview_sphere(base + "CycleLightDirection=" + colon({glm::dot(right, world), glm::dot(up, world), glm::dot(back, world)}),
                  its_camera_light, camera);
  paraview_sphere(base + "CycleLightDirection=" + colon(world), other, camera);
  EXPECT_LT(compare(io::read_png(fixed_to_world), io::read_png(its_camera_light)).mean, 0.05);
  // The same vector fixed to the camera is another light: the stripes move.
  EXPECT_GT(compare(io::read_png(fixed_to_world), io::read_png(other)).mean, 5.0);
}

TEST_P(ParaViewPlugin, ABadValueIsReportedAndTheLastGoodShadingStays) {
  // ParaView sets the properties in the XML's order: the shading before a bad value is
  // the default preset's (the representation starts with it), and it stays.
  const fs::path good = dir / "good.png";
  paraview_sphere("plugin:default", good);
  struct Case {
    std::string name, spec, message;
  };
  const Case cases[] = {
      {"spacing", "plugin:default,CycleSpacing=500.0",
       "Cycle Shading: cycle spacing must be between 0.01 and 180 degrees, got 500"},
      {"preset", "plugin:nonsense", "Cycle Shading: unknown preset 'nonsense'"},
      {"light", "plugin:default,CycleLightDirection=0.0:0.0:0.0",
       "Cycle Shading: the light direction must be a non-zero vector"},
      {"mode", "plugin:default,CycleShadingMode=9", "Cycle Shading: mode: 0 to 7, got 9"}};
  for (const Case& c : cases) {
    const fs::path out = dir / ("bad-" + c.name + ".png");
    paraview_sphere(c.spec, out);
    EXPECT_NE(slurp(dir / ("bad-" + c.name + ".log")).find(c.message), std::string::npos)
        << c.name << ": " << slurp(dir / ("bad-" + c.name + ".log"));
    EXPECT_LT(compare(io::read_png(good), io::read_png(out)).mean, 0.05) << c.name;
  }
}

TEST_P(ParaViewPlugin, LineTangentsAreUnitCentralDifferencesAndFillRepeatedPoints) {
  // A line bent at a right angle, its first point repeated (so that its one-sided
  // difference is zero): Line Tangents, through pvpython (line_tangents.py prints the point
  // normals it made), against cs::geom's differences, p[i+1] - p[i-1] inside.
  flow::FieldLine line;
  line.points = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}};
  line.times = {0, 1, 2, 3, 4};
  const fs::path vtp = dir / "bent.vtp";
  io::write_lines_vtp(vtp, {line});
  ASSERT_EQ(run(kPvpython + " " + std::string(CS_SOURCE_DIR) + "/tests/paraview/line_tangents.py " + vtp.string(),
                "tangents.log"),
            0)
      << slurp(dir / "tangents.log");
  std::istringstream in(slurp(dir / "tangents.log"));
  std::vector<core::Vec3> t;
  std::string word;
  while (in >> word)
    if (word == "tangent") {
      core::Vec3 v;
      in >> v.x >> v.y >> v.z;
      t.push_back(v);
    }
  ASSERT_EQ(t.size(), 5u) << slurp(dir / "tangents.log");
  EXPECT_NE(slurp(dir / "tangents.log").find("array Tangents"), std::string::npos);
  const double r = 1 / std::sqrt(5.0);
  // The first takes the second's tangent; (2, 0, 0) lies between (1, 0, 0) and (2, 2, 0).
  const core::Vec3 expected[] = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {r, 2 * r, 0}, {0, 1, 0}};
  for (std::size_t i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[i][c], expected[i][c], 1e-6) << "point " << i << " component " << c;
}

TEST_P(ParaViewPlugin, WhereOurTermsCannotBeShadedParaViewsShadingStaysWithAWarning) {
  // Lines without normals (VTK declares none for them), and lines drawn as tubes (VTK's
  // shader then has no point normal): a GLSL error would end pvbatch, so the plugin keeps
  // VTK's shading there and says why.
  flow::FieldLine line;
  for (int i = 0; i <= 10; ++i) line.points.push_back({0.1 * i - 0.5, 0.05 * i, 0}), line.times.push_back(i);
  const fs::path vtp = dir / "raw.vtp";
  io::write_lines_vtp(vtp, {line});
  struct Case {
    std::string name, options, message;
  };
  const Case cases[] = {
      {"raw", "raw", "Cycle Shading: lines without point normals (apply Line Tangents first): ParaView's shading stays"},
      {"tubes", "tubes", "Cycle Shading: ParaView's shader here has no point normal or view position (Render Lines As Tubes?)"}};
  for (const Case& c : cases) {
    const std::string log = c.name + ".log";
    ASSERT_EQ(run(kPvpython + " " + std::string(CS_SOURCE_DIR) + "/tests/paraview/render_lines.py " + vtp.string() +
                      " plugin:default " + (dir / (c.name + ".png")).string() + " 200 200 0,0,5 0,0,0 0,1,0 40 6 " +
                      c.options,
                  log),
              0)
        << slurp(dir / log);
    EXPECT_NE(slurp(dir / log).find(c.message), std::string::npos) << slurp(dir / log);
    EXPECT_TRUE(fs::exists(dir / (c.name + ".png"))) << c.name;
  }
}

// Named Presets/ParaView.Case/0 and Plugin/ParaView.Case/0.
const auto kIndex = [](const testing::TestParamInfo<Route>& info) { return std::to_string(info.index); };
INSTANTIATE_TEST_SUITE_P(Presets, ParaView, testing::Values(Route::Presets), kIndex);
#ifdef CS_PARAVIEW_PLUGIN_DIR
INSTANTIATE_TEST_SUITE_P(Plugin, ParaView, testing::Values(Route::Plugin), kIndex);
INSTANTIATE_TEST_SUITE_P(Plugin, ParaViewPlugin, testing::Values(Route::Plugin), kIndex);
#else
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ParaViewPlugin);
#endif

TEST(ParaViewPluginXml, ItsPresetListIsCores) {
  // The representation's Preset property offers core's presets, no more, no fewer.
  const std::string xml = slurp(fs::path(CS_SOURCE_DIR) / "src/paraview/plugin/module/CycleShading.xml");
  const std::size_t from = xml.find("<StringListDomain"), to = xml.find("</StringListDomain>");
  ASSERT_NE(from, std::string::npos);
  std::vector<std::string> listed;
  for (std::size_t at = xml.find("<String value=\"", from); at < to; at = xml.find("<String value=\"", at + 1)) {
    const std::size_t begin = at + 15;
    listed.push_back(xml.substr(begin, xml.find('"', begin) - begin));
  }
  EXPECT_EQ(listed, core::preset_names());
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
