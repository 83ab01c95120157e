// The scene loader: one entry for every kind of input, warnings and progress through the
// caller's Reporter (never on stderr), cancellation, and one framing for what it loads.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>

#include <glm/geometric.hpp>

#include <cs/io/io_error.h>
#include <cs/scene/scene_request.h>

#include "support/temp_dir.h"

namespace cs::scene {
namespace {
namespace fs = std::filesystem;

// Keeps what the library reports; cancels after `cancel_after` progress reports.
class Recorder : public Reporter {
 public:
  explicit Recorder(int cancel_after = -1) : cancel_after_(cancel_after) {}
  void message(Level level, const std::string& line) override {
    const std::lock_guard lock(mutex_);
    (level == Level::Warning ? warnings : level == Level::Note ? notes : status).push_back(line);
  }
  void progress(const std::string& what, double fraction) override {
    const std::lock_guard lock(mutex_);
    ++reports;
    last_what = what;
    last_fraction = fraction;
  }
  [[nodiscard]] bool cancelled() const override { return cancel_after_ >= 0 && reports >= cancel_after_; }

  std::vector<std::string> warnings, notes, status;
  std::atomic<int> reports{0};
  std::string last_what;
  double last_fraction = -1;

 private:
  int cancel_after_;
  std::mutex mutex_;
};

TEST(LoadScene, WarningsGoToTheReporterNotStderr) {
  const fs::path dir = test::temp_dir();
  std::ofstream(dir / "some-degenerate.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 2 2 3\n";
  SceneRequest r;
  r.model = (dir / "some-degenerate.obj").string();
  Recorder recorder;
  testing::internal::CaptureStderr();
  const geom::Scene scene = load_scene(r, recorder);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_EQ(recorder.warnings.size(), 1u);
  EXPECT_NE(recorder.warnings[0].find("some-degenerate.obj: 2 degenerate"), std::string::npos) << recorder.warnings[0];
  EXPECT_EQ(recorder.last_what, "reading");
  EXPECT_EQ(recorder.last_fraction, 1.0);
  EXPECT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.name, "some-degenerate");
}

TEST(LoadScene, NotesOfChosenDefaultsGoToTheReporter) {
  SceneRequest r;
  r.field = "abc";
  r.flow.random = 20;
  r.curves.colour_by = "speed";
  Recorder recorder;
  testing::internal::CaptureStderr();
  const geom::Scene scene = load_scene(r, recorder);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(scene.curves.size(), 20u);
  ASSERT_EQ(recorder.notes.size(), 1u);
  EXPECT_NE(recorder.notes[0].find("viridis speed from"), std::string::npos) << recorder.notes[0];
}

TEST(LoadScene, ACancelledLoadStopsWithCancelled) {
  // Tracing reports progress for 1000 seeds or more; the reporter cancels at the first.
  SceneRequest r;
  r.field = "abc";
  r.flow.random = 5000;
  Recorder recorder(1);
  EXPECT_THROW((void)load_scene(r, recorder), Cancelled);
  Recorder at_once(0);  // cancelled before any report: the first progress call throws
  SceneRequest small;
  small.field = "abc";
  small.flow.random = 10;
  EXPECT_THROW((void)load_scene(small, at_once), Cancelled);
}

TEST(LoadScene, ModelsAndFieldsAreFramedFromTheFrontRightAbove) {
  const fs::path dir = test::temp_dir();
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n";
  SceneRequest r;
  r.model = (dir / "tri.obj").string();
  r.up = "0,0,1";
  const geom::Scene scene = load_scene(r);
  const geom::Camera expected = geom::model_camera(scene.bounds(), {0, 0, 1});
  EXPECT_EQ(scene.camera.eye, expected.eye);
  EXPECT_EQ(scene.camera.target, expected.target);
  EXPECT_EQ(scene.camera.up, core::Vec3(0, 0, 1));
  // The camera looks from the front-right-above: -y, +x, +z of the target.
  EXPECT_GT(scene.camera.eye.x, scene.camera.target.x);
  EXPECT_LT(scene.camera.eye.y, scene.camera.target.y);
  EXPECT_GT(scene.camera.eye.z, scene.camera.target.z);
  // A field alone: its domain framed likewise, z up (abc's domain is the cube [0, 2 pi]^3).
  SceneRequest field;
  field.field = "abc";
  field.flow.random = 5;
  const geom::Camera c = load_scene(field).camera;
  const core::Vec3 centre(M_PI, M_PI, M_PI);
  EXPECT_NEAR(glm::length(c.target - centre), 0, 1e-9);
  EXPECT_EQ(c.up, core::Vec3(0, 0, 1));
  const core::Vec3 from = glm::normalize(c.eye - c.target);
  EXPECT_NEAR(glm::length(from - glm::normalize(core::Vec3(1.2, -1.6, 1.0))), 0, 1e-12);
  // The domain's bounding sphere fills 90% of the 40-degree view.
  EXPECT_NEAR(glm::length(c.eye - c.target), 0.9 * std::sqrt(3.0) * M_PI / std::tan(core::radians(20)), 1e-9);
}

TEST(LoadScene, ErrorsNameTheFileOrTheOption) {
  const fs::path dir = test::temp_dir();
  SceneRequest r;
  r.model = (dir / "missing.stl").string();
  try {
    (void)load_scene(r);
    FAIL();
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.stl: no such file"), std::string::npos) << e.what();
  }
  SceneRequest both;
  both.model = "x.obj";
  both.scene = "torus";
  EXPECT_THROW((void)load_scene(both), std::invalid_argument);
  SceneRequest bad;
  bad.scene = "teapot";
  try {
    (void)load_scene(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--scene: unknown scene 'teapot'"), std::string::npos) << e.what();
  }
}

TEST(LoadScene, AVectorFieldAsTheModelSaysToUseField) {
  const fs::path dir = test::temp_dir();
  std::ofstream(dir / "grid.vtu") << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"/>\n";
  SceneRequest r;
  r.model = (dir / "grid.vtu").string();
  try {
    (void)load_scene(r);
    FAIL();
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("--field"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cs::scene
