// The real viewer under Xvfb, driven by real X input events (xdotool): it starts on a part
// from occt-misc, a drag turns the view (the screenshots before and after differ), and the
// command that "copy render command" prints renders, through `cycleshade render`, the same
// image as the screenshot taken there. A bad file typed into the open field shows an error
// and the viewer keeps running (a later screenshot still works). The view lies right of the
// docked panels (Tab gives it the window), and a drag turns it by the distance dragged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <glm/geometric.hpp>

#include <cs/core/math.h>
#include <cs/io/image_writers.h>

#include "support/xvfb.h"

namespace cs::test {
namespace {

// The mean difference of the channels, in 1/255.
double mean_difference(const io::RgbImage& a, const io::RgbImage& b) {
  if (a.width != b.width || a.height != b.height) return 1e9;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
  return 255 * sum / static_cast<double>(a.rgb.size());
}

class Viewer : public XvfbTest {
 public:
  int xdotool(const std::string& args) const {
    return std::system(("DISPLAY=:" + std::to_string(display) + " xdotool " + args + " >/dev/null 2>&1").c_str());
  }
};

TEST_F(Viewer, DragTurnsTheViewAndTheCopiedCommandRendersTheSameImage) {
  const std::string part = "/usr/share/opencascade/data/stl/propeller.stl";
  ASSERT_TRUE(fs::exists(part)) << "occt-misc is needed";
  const fs::path log = dir / "viewer.log";
  const std::string display_env = "DISPLAY=:" + std::to_string(display);
  Child viewer({CS_VIEWER_EXE, part, "--size", "640x420", "--screenshot-dir", dir.string()}, {display_env}, log);
  ASSERT_TRUE(wait_for(log, "cycleshade-view: ", 1, 60)) << slurp(log);
  ASSERT_EQ(xdotool("search --sync --name cycleshade-view"), 0);
  std::this_thread::sleep_for(1s);
  // The window opens at the screen's corner (no window manager); the panel takes its top
  // left, so the mouse works right of it. Keys go to the window under the pointer.
  xdotool("mousemove 500 330");
  xdotool("key s");
  ASSERT_TRUE(wait_for(log, "screenshot ", 1, 30)) << slurp(log);
  // A drag of 80 px to the right, in steps as a hand makes it.
  // (Pauses as a hand makes: the viewer sees the button held over several frames.)
  xdotool("mousemove 480 330 mousedown 1");
  std::this_thread::sleep_for(300ms);
  for (int x = 490; x <= 560; x += 10) {
    xdotool("mousemove " + std::to_string(x) + " 330");
    std::this_thread::sleep_for(60ms);
  }
  std::this_thread::sleep_for(300ms);
  xdotool("mouseup 1");
  std::this_thread::sleep_for(2s);  // the full-resolution frame once still
  xdotool("key s");
  ASSERT_TRUE(wait_for(log, "screenshot ", 2, 30)) << slurp(log);
  xdotool("key c");
  ASSERT_TRUE(wait_for(log, "command ", 1, 30)) << slurp(log);
  const io::RgbImage before = io::read_png(line_after(log, "screenshot ", 1));
  const io::RgbImage after = io::read_png(line_after(log, "screenshot ", 2));
  EXPECT_GT(mean_difference(before, after), 2.0) << "the drag turned the view";

  // The command, run as it stands (its first word the program), renders the screenshot.
  std::string command = line_after(log, "command ", 1);
  ASSERT_EQ(command.rfind("cycleshade render ", 0), 0u) << command;
  command = std::string(CS_CYCLESHADE_EXE) + command.substr(std::string("cycleshade").size());
  // (Under the sanitizers, without leak checks: `cycleshade --backend gl` leaves 112 bytes,
  // now and then, from the EGL driver unloaded at exit, in no module LSan can name.)
  const fs::path render_log = dir / "render.log";
  ASSERT_EQ(std::system(("env -u DISPLAY ASAN_OPTIONS=detect_leaks=0 " + command + " >" + render_log.string() + " 2>&1").c_str()), 0)
      << command << "\n" << slurp(render_log);
  const std::size_t o = command.rfind(" -o ");
  const io::RgbImage rendered = io::read_png(command.substr(o + 4));
  // The same renderer on the same view (the numbers printed with 17 digits read back
  // exactly): identical here; 0.05 of 255 on average leaves room for a driver that rounds
  // differently between runs, while a camera 2% further away already differs by 0.53.
  EXPECT_LT(mean_difference(after, rendered), 0.05) << command;

  // A file that is not a model, typed into the open field (O focuses it): an error in the
  // window (echoed to stderr), and the viewer goes on: a click on the view, a screenshot.
  const fs::path bad = dir / "bad.stl";
  std::ofstream(bad) << "this is not an STL file";
  xdotool("key o");
  std::this_thread::sleep_for(500ms);
  xdotool("type --delay 20 " + bad.string());
  xdotool("key Return");
  EXPECT_TRUE(wait_for(log, "cycleshade-view: error: " + bad.string(), 1, 30)) << slurp(log);
  // (A pause as a person makes: the frame after Enter still gives the keys to the field.)
  std::this_thread::sleep_for(1s);
  xdotool("mousemove 500 330 click 1");
  std::this_thread::sleep_for(500ms);
  xdotool("key s");
  EXPECT_TRUE(wait_for(log, "screenshot ", 3, 30)) << slurp(log);
  EXPECT_TRUE(viewer.running());
}

// A drag of `dx` pixels to the right at height y, in steps as a hand makes it, with
// `modifier` (xdotool's name, or empty) held.
void drag(const Viewer& t, int x, int y, int dx, const std::string& modifier = "") {
  if (!modifier.empty()) t.xdotool("keydown " + modifier);
  t.xdotool("mousemove " + std::to_string(x) + " " + std::to_string(y) + " mousedown 1");
  std::this_thread::sleep_for(300ms);
  for (int step = 10; step <= dx; step += 10) {
    t.xdotool("mousemove " + std::to_string(x + step) + " " + std::to_string(y));
    std::this_thread::sleep_for(60ms);
  }
  std::this_thread::sleep_for(300ms);
  t.xdotool("mouseup 1");
  if (!modifier.empty()) t.xdotool("keyup " + modifier);
  std::this_thread::sleep_for(2s);  // the full-resolution frame once still
}

TEST_F(Viewer, LockedPatternsTheLightAHighResolutionRenderAndLoadingAnotherPart) {
  const std::string part = "/usr/share/opencascade/data/stl/propeller.stl";
  const std::string other = "/usr/share/opencascade/data/stl/sh1.stl";
  ASSERT_TRUE(fs::exists(part) && fs::exists(other)) << "occt-misc is needed";
  const fs::path log = dir / "viewer.log";
  Child viewer({CS_VIEWER_EXE, part, "--size", "640x420", "--screenshot-dir", dir.string()},
               {"DISPLAY=:" + std::to_string(display)}, log);
  ASSERT_TRUE(wait_for(log, "cycleshade-view: ", 1, 60)) << slurp(log);
  ASSERT_EQ(xdotool("search --sync --name cycleshade-view"), 0);
  std::this_thread::sleep_for(1s);
  xdotool("mousemove 500 330");
  for (int i = 0; i < 6; ++i) xdotool("click 4");  // the wheel: nearer, the part fills more of the view
  xdotool("key l");  // lock the patterns, then turn the part
  drag(*this, 480, 330, 80);
  xdotool("key s");
  ASSERT_TRUE(wait_for(log, "screenshot ", 1, 30)) << slurp(log);
  drag(*this, 480, 330, 100, "ctrl");  // the light moves, the view does not
  xdotool("key s");
  ASSERT_TRUE(wait_for(log, "screenshot ", 2, 30)) << slurp(log);
  const io::RgbImage turned = io::read_png(line_after(log, "screenshot ", 1));
  const io::RgbImage lit = io::read_png(line_after(log, "screenshot ", 2));
  EXPECT_GT(mean_difference(turned, lit), 2.0) << "ctrl+drag moved the light";

  // The copied command carries the lock and the light, and renders the screenshot.
  xdotool("key c");
  ASSERT_TRUE(wait_for(log, "command ", 1, 30)) << slurp(log);
  std::string command = line_after(log, "command ", 1);
  EXPECT_NE(command.find(" --lock-eye "), std::string::npos) << command;
  EXPECT_EQ(command.find(" --light 0.5,0.69999999999999996,1 "), std::string::npos) << "the light moved: " << command;
  command = std::string(CS_CYCLESHADE_EXE) + command.substr(std::string("cycleshade").size());
  const fs::path render_log = dir / "render.log";
  ASSERT_EQ(std::system(("env -u DISPLAY ASAN_OPTIONS=detect_leaks=0 " + command + " >" + render_log.string() + " 2>&1").c_str()), 0)
      << command << "\n" << slurp(render_log);
  const io::RgbImage rendered = io::read_png(command.substr(command.rfind(" -o ") + 4));
  EXPECT_LT(mean_difference(lit, rendered), 0.05) << command;  // as the first test's bound

  // R: the same view at 4 x the size of the view (the window right of the panels).
  xdotool("key r");
  ASSERT_TRUE(wait_for(log, "\nrender ", 1, 120)) << slurp(log);
  const io::RgbImage big = io::read_png(line_after(log, "\nrender ", 1));
  EXPECT_EQ(big.width, 4 * lit.width);
  EXPECT_EQ(big.height, 4 * lit.height);

  // Another part, typed into the open field: loaded on the worker thread, then shown.
  xdotool("key o");
  std::this_thread::sleep_for(500ms);
  xdotool("type --delay 20 " + other);
  xdotool("key Return");
  ASSERT_TRUE(wait_for(log, "opened " + other, 1, 60)) << slurp(log);
  std::this_thread::sleep_for(1s);
  xdotool("mousemove 500 330 click 1");
  std::this_thread::sleep_for(500ms);
  xdotool("key s");
  ASSERT_TRUE(wait_for(log, "screenshot ", 3, 30)) << slurp(log);
  EXPECT_GT(mean_difference(lit, io::read_png(line_after(log, "screenshot ", 3))), 2.0) << "the other part shows";
  EXPECT_TRUE(viewer.running());
}

// The numbers of option `name` (x,y,z) in a copied command.
core::Vec3 option_vec3(const std::string& command, const std::string& name) {
  const std::size_t at = command.find(" " + name + " ");
  EXPECT_NE(at, std::string::npos) << name << " in " << command;
  core::Vec3 v{0};
  if (at != std::string::npos) std::sscanf(command.c_str() + at + name.size() + 2, "%lf,%lf,%lf", &v.x, &v.y, &v.z);
  return v;
}

TEST_F(Viewer, TheViewLiesBesideThePanelsAndADragTurnsByItsDistance) {
  const std::string part = "/usr/share/opencascade/data/occ/bottle.brep";
  ASSERT_TRUE(fs::exists(part)) << "occt-misc is needed";
  const fs::path log = dir / "viewer.log";
  Child viewer({CS_VIEWER_EXE, part, "--size", "800x600", "--screenshot-dir", dir.string()},
               {"DISPLAY=:" + std::to_string(display)}, log);
  ASSERT_TRUE(wait_for(log, "cycleshade-view: ", 1, 60)) << slurp(log);
  ASSERT_EQ(xdotool("search --sync --name cycleshade-view"), 0);
  std::this_thread::sleep_for(1s);
  xdotool("mousemove 600 300");
  xdotool("key s");  // the view's image
  ASSERT_TRUE(wait_for(log, "screenshot ", 1, 30)) << slurp(log);
  xdotool("key shift+s");  // the window, panels included
  ASSERT_TRUE(wait_for(log, "window ", 1, 30)) << slurp(log);
  const io::RgbImage view = io::read_png(line_after(log, "screenshot ", 1));
  const io::RgbImage window = io::read_png(line_after(log, "window ", 1));
  // The panels take a 340-pixel column (view_layout.h); the view is the rest of the window
  // and shows the frame pixel for pixel (within a step of 8 bits for the texture's rounding).
  ASSERT_EQ(view.width, 800 - 340);
  ASSERT_EQ(view.height, 600);
  ASSERT_EQ(window.width, 800);
  ASSERT_EQ(window.height, 600);
  double worst = 0;
  for (int y = 0; y < 600; ++y)
    for (int x = 0; x < view.width; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(double(view.rgb[(y * view.width + x) * 3 + c]) -
                                         double(window.rgb[(y * 800 + 340 + x) * 3 + c])));
  EXPECT_LE(255 * worst, 1.001) << "the window right of the panels is the frame";
  // The part is framed into the view: its pixels (brighter than the background) centred.
  double sum_x = 0, count = 0;
  for (int y = 0; y < 600; ++y)
    for (int x = 0; x < view.width; ++x)
      if (view.rgb[(y * view.width + x) * 3 + 1] > 0.3f) sum_x += x, ++count;
  ASSERT_GT(count, 1000);
  EXPECT_NEAR(sum_x / count, view.width / 2.0, 0.15 * view.width) << "the part lies in the middle of the view";

  // A drag of 100 pixels to the right, in steps over many frames, turns the view by
  // 100 * pi / 600 about the up axis (half a turn per view height).
  xdotool("key c");
  ASSERT_TRUE(wait_for(log, "command ", 1, 30)) << slurp(log);
  drag(*this, 500, 300, 100);
  xdotool("key c");
  ASSERT_TRUE(wait_for(log, "command ", 2, 30)) << slurp(log);
  const std::string first = line_after(log, "command ", 1), turned = line_after(log, "command ", 2);
  const core::Vec3 up = glm::normalize(option_vec3(first, "--up")), target = option_vec3(first, "--target");
  const auto level = [&](const core::Vec3& eye) {  // the eye's direction in the horizon's plane
    const core::Vec3 d = eye - target;
    return glm::normalize(d - glm::dot(d, up) * up);
  };
  const double turn =
      std::acos(std::clamp(glm::dot(level(option_vec3(first, "--eye")), level(option_vec3(turned, "--eye"))), -1.0, 1.0));
  EXPECT_NEAR(turn, 100 * 3.14159265358979323846 / 600, 1e-6) << first << "\n" << turned;

  // Down by 400 pixels (past the pole, where the pitch stops at 89 degrees) and back up in
  // one jump, the button held: the view is where it was, as the cursor is (a sum of
  // per-frame steps would have lost what the limit cut off).
  xdotool("mousemove 500 100 mousedown 1");
  std::this_thread::sleep_for(300ms);
  for (int y = 150; y <= 500; y += 50) {
    xdotool("mousemove 500 " + std::to_string(y));
    std::this_thread::sleep_for(60ms);
  }
  xdotool("mousemove 500 100");
  std::this_thread::sleep_for(300ms);
  xdotool("mouseup 1");
  std::this_thread::sleep_for(2s);
  xdotool("key c");
  ASSERT_TRUE(wait_for(log, "command ", 3, 30)) << slurp(log);
  const std::string back = line_after(log, "command ", 3);
  const double distance = glm::length(option_vec3(turned, "--eye") - target);
  EXPECT_LT(glm::length(option_vec3(back, "--eye") - option_vec3(turned, "--eye")), 1e-9 * distance)
      << turned << "\n" << back;

  // Tab hides the panels: the view takes the whole window.
  xdotool("key Tab");
  std::this_thread::sleep_for(1s);
  xdotool("key s");
  ASSERT_TRUE(wait_for(log, "screenshot ", 2, 30)) << slurp(log);
  const io::RgbImage whole = io::read_png(line_after(log, "screenshot ", 2));
  EXPECT_EQ(whole.width, 800);
  EXPECT_EQ(whole.height, 600);
  EXPECT_TRUE(viewer.running());
}

}  // namespace
}  // namespace cs::test
