// The scene loader: one entry for every kind of input, warnings and progress through the
// caller's Reporter (never on stderr), cancellation, and one framing for what it loads.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

#include <glm/geometric.hpp>

#include <cs/core/colour_map.h>
#include <cs/flow/integrate.h>
#include <cs/io/io_error.h>
#include <cs/scene/scene_request.h>
#include <cs/scene/values.h>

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

TEST(CurveColours, TheAutomaticRangeIsThe2ndTo98thPercentile) {
  // 1000 points with speeds 1..1000 on one line, and a line of three stalled points.
  flow::FieldLine fast, stalled;
  for (int i = 1; i <= 1000; ++i) {
    fast.points.emplace_back(i, 0, 0);
    fast.speeds.push_back(i);
  }
  for (int i = 0; i < 3; ++i) {
    stalled.points.emplace_back(0, i, 0);
    stalled.speeds.push_back(6.4e-11);
  }
  CurveRequest c;
  c.colour_by = "speed";
  Recorder recorder;
  std::optional<geom::Scene::CurveColourKey> key;
  const auto colours = c.colours({fast, stalled}, nullptr, recorder, &key);
  ASSERT_EQ(recorder.notes.size(), 1u);
  ASSERT_TRUE(key);  // the legend's bar spans what the note says
  EXPECT_EQ(key->quantity, "speed");
  EXPECT_EQ(key->colour_map, "viridis");
  EXPECT_EQ(key->lo, 18);
  EXPECT_EQ(key->hi, 980);
  // 1003 values: the 2nd percentile is the 20th smallest (index round(0.02 * 1002) = 20:
  // speed 18), the 98th the value at index 982 (speed 980).
  EXPECT_EQ(recorder.notes[0].rfind("viridis speed from 18 (the 2nd percentile", 0), 0u) << recorder.notes[0];
  EXPECT_NE(recorder.notes[0].find(" to 980 (the 98th"), std::string::npos) << recorder.notes[0];
  const auto map = core::ColourMap::named("viridis");
  EXPECT_EQ(colours[1][0], map->at(0.0));  // below the range: the map's start
  EXPECT_EQ(colours[0][999], map->at(1.0));
  EXPECT_EQ(colours[0][98], map->at((99.0 - 18) / (980 - 18)));
  c.colour_range = "0,1000";  // given: the ends as given
  Recorder given;
  (void)c.colours({fast, stalled}, nullptr, given);
  EXPECT_EQ(given.notes.at(0), "viridis speed from 0 (map's start) to 1000 (end)");
}

TEST(RenderSettings, AFinalPictureHasAtLeastSixteenSamplesAPixel) {
  SceneRequest r;
  r.scene = "torus";
  const geom::Scene scene = load_scene(r);
  EXPECT_EQ(render_settings(r, scene).spp, 1);  // draft: as --spp says
  r.quality = "final";
  EXPECT_EQ(render_settings(r, scene).spp, 16);
  r.spp = 64;  // more where asked for
  EXPECT_EQ(render_settings(r, scene).spp, 64);
  r.quality = "best";
  try {
    (void)render_settings(r, scene);
    ADD_FAILURE() << "--quality best accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--quality: expected draft or final, got 'best'");
  }
}

TEST(RenderSettings, StandardViewsAndZoomFrameTheModel) {
  const fs::path dir = test::temp_dir();
  std::ofstream(dir / "box.obj") << "v 0 0 0\nv 4 0 0\nv 0 2 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n";
  SceneRequest r;
  r.model = (dir / "box.obj").string();
  r.up = "0,0,1";
  const geom::Scene scene = load_scene(r);
  const core::Vec3 centre = scene.bounds().centre();
  // How far out the model's vertices reach in the image (1: its edge), computed here from
  // the camera's own frame, for the default 800x600.
  const auto reach = [&](const geom::Camera& c) {
    const core::Vec3 f = glm::normalize(c.target - c.eye), rt = glm::normalize(glm::cross(f, c.up)), u = glm::cross(rt, f);
    const double ty = std::tan(0.5 * c.fov_y), tx = 800.0 / 600.0 * ty;
    double most = 0;
    for (const glm::vec3& p : scene.meshes[0].positions) {
      const core::Vec3 q = core::Vec3(p) - c.eye;
      most = std::max({most, std::abs(glm::dot(q, rt)) / (glm::dot(q, f) * tx), std::abs(glm::dot(q, u)) / (glm::dot(q, f) * ty)});
    }
    return most;
  };
  const auto from = [](const geom::Camera& c) { return glm::normalize(c.eye - c.target); };
  const auto near = [](const core::Vec3& a, const core::Vec3& b) { return glm::length(a - b) < 1e-9; };
  r.view = "front";
  geom::Camera c = render_settings(r, scene).camera;
  EXPECT_TRUE(near(from(c), {0, -1, 0})) << from(c).x << "," << from(c).y << "," << from(c).z;
  EXPECT_NEAR(c.target.y, centre.y, 1e-9);  // moved only across the view, to centre the picture
  EXPECT_NEAR(reach(c), 0.85, 1e-9);  // framed by what is drawn, as the first view is (geom::fitted_camera)
  SceneRequest first = r;
  first.view.clear();
  EXPECT_NEAR(reach(render_settings(first, scene).camera), 0.85, 1e-9);
  const double framed = glm::length(c.eye - c.target);
  EXPECT_EQ(c.up, core::Vec3(0, 0, 1));
  r.view = "side";
  EXPECT_TRUE(near(from(render_settings(r, scene).camera), {1, 0, 0}));
  r.view = "top";
  c = render_settings(r, scene).camera;
  EXPECT_TRUE(near(from(c), {0, 0, 1}));
  EXPECT_TRUE(near(c.up, {0, 1, 0}));  // the model's back up on the screen
  r.view = "iso";
  EXPECT_TRUE(near(from(render_settings(r, scene).camera), glm::normalize(core::Vec3{1, -1, 1})));
  // A y-up model's front is +z.
  r.up = "0,1,0";
  r.view = "front";
  EXPECT_TRUE(near(from(render_settings(r, load_scene(r)).camera), {0, 0, 1}));
  r.up = "0,0,1";
  // --up counts where the loader does not frame with it (a built-in scene).
  SceneRequest builtin_scene;
  builtin_scene.scene = "torus";
  builtin_scene.view = "front";
  builtin_scene.up = "0,1,0";
  const geom::Camera torus_front = render_settings(builtin_scene, load_scene(builtin_scene)).camera;
  EXPECT_TRUE(near(from(torus_front), {0, 0, 1}));
  EXPECT_EQ(torus_front.up, core::Vec3(0, 1, 0));
  // --zoom 2: half the distance, and half the orthographic view's height.
  r.zoom = 2.0;
  c = render_settings(r, scene).camera;
  EXPECT_NEAR(glm::length(c.eye - c.target), framed / 2, 1e-9);  // nearer than the fitted front view
  EXPECT_TRUE(near(from(c), {0, -1, 0}));
  r.ortho = 3.0;
  EXPECT_NEAR(render_settings(r, scene).camera.view_height, 1.5, 1e-12);
  r.ortho.reset();
  // What -v prints reproduces the camera.
  const std::string printed = camera_arguments(c);
  SceneRequest again;
  again.model = r.model;
  std::istringstream words(printed);
  std::string flag, value;
  while (words >> flag >> value) {
    if (flag == "--eye") again.eye = value;
    else if (flag == "--target") again.target = value;
    else if (flag == "--up") again.up = value;
    else if (flag == "--fov") again.fov = std::stod(value);
    else ADD_FAILURE() << "unexpected " << flag << " in " << printed;
  }
  const geom::Camera back = render_settings(again, scene).camera;
  EXPECT_EQ(back.eye, c.eye) << printed;  // exact numbers, the same doubles
  EXPECT_EQ(back.target, c.target) << printed;
  EXPECT_EQ(back.up, c.up) << printed;
  EXPECT_NEAR(back.fov_y, c.fov_y, 1e-15);  // (through degrees and back)
}

TEST(RenderSettings, ViewAndZoomSayWhatIsAccepted) {
  const fs::path dir = test::temp_dir();
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n";
  SceneRequest r;
  r.model = (dir / "tri.obj").string();
  const geom::Scene scene = load_scene(r);
  const auto error = [&](const SceneRequest& q) {
    try {
      (void)render_settings(q, scene);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  r.view = "under";
  EXPECT_EQ(error(r), "--view: unknown view 'under' (front, top, side, iso)");
  r.view = "top";
  r.eye = "1,2,3";
  EXPECT_EQ(error(r), "--view and --eye exclude each other");
  r.eye.clear();
  for (double z : {0.0, -2.0, 1e4, std::nan("")}) {
    r.zoom = z;
    EXPECT_EQ(error(r), "--zoom: must be between 0.001 and 1000, inclusive (a factor: 2 shows the model twice as large), "
                        "got " + exact_number(z))
        << z;
  }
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
