// The real viewer under Xvfb, driven by real X input events (xdotool): it starts on a part
// from occt-misc, a drag turns the view (the screenshots before and after differ), and the
// command that "copy render command" prints renders, through `cycleshade render`, the same
// image as the screenshot taken there. A bad file typed into the open field shows an error
// and the viewer keeps running (a later screenshot still works).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <cs/io/image_writers.h>

#include "support/temp_dir.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A child process, killed when this goes.
struct Child {
  pid_t pid = -1;
  Child(const std::vector<std::string>& argv, const std::vector<std::string>& env, const fs::path& out) {
    pid = ::fork();
    if (pid == 0) {
      for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
      const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      std::vector<char*> a;
      for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
      a.push_back(nullptr);
      ::execvp(a[0], a.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid > 0 && ::waitpid(pid, nullptr, WNOHANG) == 0) {
      ::kill(pid, SIGTERM);
      ::waitpid(pid, nullptr, 0);
    }
  }
  [[nodiscard]] bool running() const { return pid > 0 && ::waitpid(pid, nullptr, WNOHANG) == 0; }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Waits up to `seconds` for `text` to appear in `file`'s (count-th occurrence).
bool wait_for(const fs::path& file, const std::string& text, int count, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    const std::string s = slurp(file);
    int n = 0;
    for (std::size_t at = s.find(text); at != std::string::npos; at = s.find(text, at + 1)) ++n;
    if (n >= count) return true;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

// The text after the count-th "prefix" up to the line's end.
std::string line_after(const fs::path& file, const std::string& prefix, int count) {
  const std::string s = slurp(file);
  std::size_t at = std::string::npos;
  for (int i = 0; i < count; ++i) at = s.find(prefix, at == std::string::npos ? 0 : at + 1);
  if (at == std::string::npos) return "";
  const std::size_t start = at + prefix.size(), end = s.find('\n', start);
  return s.substr(start, end - start);
}

// The mean difference of the channels, in 1/255.
double mean_difference(const io::RgbImage& a, const io::RgbImage& b) {
  if (a.width != b.width || a.height != b.height) return 1e9;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
  return 255 * sum / static_cast<double>(a.rgb.size());
}

class Viewer : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(std::system("command -v Xvfb >/dev/null && command -v xdotool >/dev/null"), 0)
        << "Xvfb and xdotool are needed (scripts/install-deps installs them)";
    for (display = 90; display < 140 && fs::exists("/tmp/.X11-unix/X" + std::to_string(display)); ++display) {
    }
    dir = temp_dir();
    xvfb = std::make_unique<Child>(std::vector<std::string>{"Xvfb", ":" + std::to_string(display), "-screen", "0",
                                                            "800x600x24", "-nolisten", "tcp"},
                                   std::vector<std::string>{}, dir / "xvfb.log");
    for (int i = 0; i < 100 && !fs::exists("/tmp/.X11-unix/X" + std::to_string(display)); ++i) std::this_thread::sleep_for(50ms);
    ASSERT_TRUE(fs::exists("/tmp/.X11-unix/X" + std::to_string(display))) << slurp(dir / "xvfb.log");
  }

 public:
  int xdotool(const std::string& args) const {
    return std::system(("DISPLAY=:" + std::to_string(display) + " xdotool " + args + " >/dev/null 2>&1").c_str());
  }

 protected:
  int display = 90;
  fs::path dir;
  std::unique_ptr<Child> xvfb;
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

  // R: the same view at 4 x the window's size.
  xdotool("key r");
  ASSERT_TRUE(wait_for(log, "\nrender ", 1, 120)) << slurp(log);
  const io::RgbImage big = io::read_png(line_after(log, "\nrender ", 1));
  EXPECT_EQ(big.width, 4 * 640);
  EXPECT_EQ(big.height, 4 * 420);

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

}  // namespace
}  // namespace cs::test
