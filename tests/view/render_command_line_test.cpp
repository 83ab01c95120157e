// "Copy render command": what the viewer was given stays, what it sets (camera, shading,
// size) follows with the current values, exactly, once each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include <cs/scene/option_table.h>

#include "cs/view/render_command_line.h"

namespace cs::view {
namespace {

TEST(RenderCommandLine, QuotesForTheShell) {
  EXPECT_EQ(shell_quoted("a b"), "'a b'");
  EXPECT_EQ(shell_quoted("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quoted("/data/part-1.step"), "/data/part-1.step");
}

// The request the viewer was started with, as its command line would have made it.
scene::SceneRequest shown(const std::vector<std::string>& args) {
  scene::SceneRequest r;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const scene::Option* o = scene::find_option(args[i]);
    if (!o) {
      r.model = args[i];
      continue;
    }
    if (std::holds_alternative<bool*>(o->field(r))) scene::set_from_text(*o, r, "");
    else scene::set_from_text(*o, r, args.at(++i));
  }
  return r;
}

TEST(RenderCommandLine, CarriesTheViewExactly) {
  ViewState v;
  v.camera.eye = {0.1, -2.0 / 3, 1e-7};
  v.camera.target = {0, 0, 0};
  v.camera.up = {0, 0, 1};
  v.camera.fov_y = 0.5;
  v.shading.preset = "kinks";
  v.shading.spacing = 7.25;
  v.shading.silhouettes = true;
  v.shading.tubes = "vertical";
  v.aa = false;
  v.width = 320, v.height = 200;
  const std::vector<std::string> out =
      render_arguments(shown({"--scene", "torus", "--spacing", "30", "--size", "90x90", "--tubes", "horizontal"}), v, "o.png");
  const auto value = [&](const std::string& name) {
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i] == name) return out[i + 1];
    return std::string("(none)");
  };
  EXPECT_EQ(out[0], "cycleshade");
  EXPECT_EQ(out[1], "render");
  EXPECT_EQ(value("--scene"), "torus");
  EXPECT_EQ(value("--spacing"), "7.25");  // the viewer's, not the 30 it was given
  EXPECT_EQ(value("--size"), "320x200");
  EXPECT_EQ(value("--preset"), "kinks");
  EXPECT_EQ(value("--aa"), "off");
  EXPECT_EQ(value("--tubes"), "vertical");  // the viewer's, once
  EXPECT_EQ(value("--backend"), "gl");
  EXPECT_EQ(value("-o"), "o.png");
  // Numbers read back to the same doubles.
  const std::string eye = value("--eye");
  EXPECT_EQ(std::strtod(eye.c_str(), nullptr), 0.1);
  EXPECT_EQ(std::strtod(eye.substr(eye.find(',') + 1).c_str(), nullptr), -2.0 / 3);
  EXPECT_DOUBLE_EQ(std::strtod(value("--fov").c_str(), nullptr) * 3.14159265358979323846 / 180, 0.5);
  int spacings = 0;
  for (const std::string& a : out) spacings += a == "--spacing";
  EXPECT_EQ(spacings, 1);
  EXPECT_NE(std::find(out.begin(), out.end(), "--silhouettes"), out.end());
  EXPECT_EQ(value("--light"), "0.5,0.7,1");  // the default, said, as short as reads back exactly
  EXPECT_EQ(value("--lock-eye"), "(none)");
  EXPECT_EQ(std::find(out.begin(), out.end(), "--legend"), out.end());  // no legend shown, none asked for
  ViewState with_legend = v;
  with_legend.legend = true;  // the view shows the scene's legends: the command draws them too
  const std::vector<std::string> legend_out = render_arguments(shown({"--scene", "torus"}), with_legend, "o.png");
  EXPECT_NE(std::find(legend_out.begin(), legend_out.end(), "--legend"), legend_out.end());
  EXPECT_EQ(std::find(out.begin(), out.end(), "--world-light"), out.end());
  // The viewer's camera in full replaces the standard view and zoom it was started with
  // (--view beside --eye would be refused).
  const std::vector<std::string> from_view =
      render_arguments(shown({"--scene", "torus", "--view", "top", "--zoom", "2"}), v, "o.png");
  EXPECT_EQ(std::find(from_view.begin(), from_view.end(), "--view"), from_view.end());
  EXPECT_EQ(std::find(from_view.begin(), from_view.end(), "--zoom"), from_view.end());
  EXPECT_NE(std::find(from_view.begin(), from_view.end(), "--eye"), from_view.end());
}

TEST(RenderCommandLine, CarriesLockedPatternsLightAndEdges) {
  ViewState v;
  v.lock = geom::Camera{};
  v.lock->eye = {3, 0.25, 1};
  v.lock->projection = geom::Projection::Orthographic;
  v.light = {0, 1, 0};
  v.world_light = true;
  v.edges = "continuity";
  const std::vector<std::string> out = render_arguments(
      shown({"part.step", "--lock-eye", "9,9,9", "--light", "1,1,1", "--edges", "none", "--camera", "c.json"}), v, "o.png");
  const auto count = [&](const std::string& a) { return std::count(out.begin(), out.end(), a); };
  const auto value = [&](const std::string& name) {
    const auto it = std::find(out.begin(), out.end(), name);
    return it == out.end() || it + 1 == out.end() ? std::string("(none)") : *(it + 1);
  };
  EXPECT_EQ(value("--lock-eye"), "3,0.25,1");
  EXPECT_EQ(count("--lock-eye"), 1);
  EXPECT_EQ(count("--lock-ortho"), 1);
  EXPECT_EQ(value("--light"), "0,1,0");
  EXPECT_EQ(count("--light"), 1);
  EXPECT_EQ(count("--world-light"), 1);
  EXPECT_EQ(value("--edges"), "continuity");
  EXPECT_EQ(count("--edges"), 1);
  EXPECT_EQ(count("--camera"), 0);  // the camera is given in full by --eye, --target, --up
  EXPECT_EQ(out[2], "part.step");
}

}  // namespace
}  // namespace cs::view
