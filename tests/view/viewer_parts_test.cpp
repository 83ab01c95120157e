// The viewer's parts that need no window: the light's drag, the worker-thread loader, the
// file dialog's listing.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <atomic>
#include <future>
#include <thread>

#include <glm/geometric.hpp>

#include <cs/render/renderer.h>
#include <cs/geom/torus.h>
#include <cs/view/analysis_readout.h>
#include <cs/view/directory_listing.h>
#include "cs/view/orbit_camera.h"
#include "cs/view/scene_loader.h"
#include "support/temp_dir.h"

namespace cs::view {
namespace {

using namespace std::chrono_literals;

TEST(DragLight, FollowsTheCursorHalfATurnPerWindowHeight) {
  const core::Vec3 head{0, 0, 1};
  const core::Vec3 right = drag_light(head, 50, 0, 100);  // a quarter turn to the right
  EXPECT_NEAR(right.x, 1, 1e-12);
  EXPECT_NEAR(right.z, 0, 1e-12);
  const core::Vec3 down = drag_light(head, 0, 25, 100);  // an eighth of a turn down
  EXPECT_NEAR(down.y, -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(down.z, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(glm::length(drag_light({3, 4, 0}, 17, -9, 300)), 1, 1e-12);
  // There and back: the same direction.
  const core::Vec3 back = drag_light(drag_light(glm::normalize(core::Vec3{0.5, 0.7, 1}), 0, 30, 200), 0, -30, 200);
  EXPECT_NEAR(glm::length(back - glm::normalize(core::Vec3{0.5, 0.7, 1})), 0, 1e-12);
}

SceneLoader::Result wait(SceneLoader& loader) {
  for (int i = 0; i < 600; ++i) {
    if (auto r = loader.take()) return std::move(*r);
    std::this_thread::sleep_for(50ms);
  }
  ADD_FAILURE() << "the load did not finish";
  return {};
}

TEST(SceneLoader, LoadsOnAWorkerAndOneAtATime) {
  // A load held back until the test lets it go: meanwhile the loader is busy, says how far
  // it got, and refuses a second load.
  std::promise<void> go;
  std::shared_future<void> released = go.get_future().share();
  SceneLoader loader([released](const scene::SceneRequest& o, scene::Reporter& reporter) {
    reporter.progress("reading", 0.25);
    reporter.message(scene::Level::Warning, "a warning from the library");
    released.wait();
    return scene::load_scene(o, reporter);
  });
  scene::SceneRequest o;
  o.scene = "torus";
  ASSERT_TRUE(loader.start(o));
  for (int i = 0; i < 200 && loader.progress() < 0; ++i) std::this_thread::sleep_for(10ms);
  EXPECT_EQ(loader.progress(), 0.25);
  EXPECT_TRUE(loader.busy());
  EXPECT_FALSE(loader.start(o)) << "a second load while the first runs";
  EXPECT_FALSE(loader.take());
  go.set_value();
  SceneLoader::Result r = wait(loader);
  ASSERT_TRUE(r.scene) << r.error;
  EXPECT_FALSE(r.scene->surfaces.empty());
  ASSERT_TRUE(r.settings);
  EXPECT_EQ(r.options.scene, "torus");
  EXPECT_EQ(r.warnings, std::vector<std::string>{"warning: a warning from the library"});
  EXPECT_FALSE(loader.busy());
  EXPECT_TRUE(loader.start(o));  // free again
  (void)wait(loader);
}

TEST(SceneLoader, ReportsAMeshFilesProgressAndErrorsNamingTheFile) {
  const auto dir = test::temp_dir();
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "bad.stl") << "not an stl";
  SceneLoader loader;
  scene::SceneRequest o;
  o.model = (dir / "tri.obj").string();
  ASSERT_TRUE(loader.start(o));
  SceneLoader::Result r = wait(loader);
  ASSERT_TRUE(r.scene) << r.error;
  EXPECT_EQ(r.scene->meshes.size(), 1u);
  EXPECT_EQ(loader.progress(), 1.0);
  o.model = (dir / "bad.stl").string();
  ASSERT_TRUE(loader.start(o));
  r = wait(loader);
  EXPECT_FALSE(r.scene);
  // The reader's own words after the file's name (the loader adds the name where a message lacks it).
  EXPECT_EQ(r.error.rfind(o.model + ": is not an STL: 10 bytes", 0), 0u) << r.error;
  EXPECT_EQ(r.error.find(o.model, 1), std::string::npos) << "the name once: " << r.error;
  o.model.clear();
  o.shading.spacing = -3;  // an option's error stays the option's, without a file in front
  ASSERT_TRUE(loader.start(o));
  r = wait(loader);
  EXPECT_EQ(r.error, "--spacing: cycle spacing must be between 0.01 and 180 degrees, inclusive, got -3");
}

TEST(SceneLoader, ALoaderDestroyedMidLoadCancelsIt) {
  // The load reports progress until it is cancelled; the destructor must not wait for a
  // load that would never end by itself.
  std::atomic<bool> cancelled{false};
  {
    SceneLoader loader([&cancelled](const scene::SceneRequest&, scene::Reporter& reporter) -> geom::Scene {
      const auto progress = scene::progress_of(reporter, "reading");
      for (;;) {
        try {
          progress(0.5);
        } catch (const scene::Cancelled&) {
          cancelled = true;
          throw;
        }
        std::this_thread::sleep_for(1ms);
      }
    });
    ASSERT_TRUE(loader.start({}));
    for (int i = 0; i < 200 && loader.progress() < 0; ++i) std::this_thread::sleep_for(10ms);
  }
  EXPECT_TRUE(cancelled);
}

TEST(FileBrowser, ListsFoldersFirstThenWhatTheViewerOpens) {
  const auto dir = test::temp_dir();
  std::filesystem::create_directory(dir / "parts");
  std::ofstream(dir / "b.STEP") << "";
  std::ofstream(dir / "a.stl") << "";
  std::ofstream(dir / "notes.txt") << "";
  std::ofstream(dir / ".hidden.stl") << "";
  std::ofstream(dir / "c.nii.gz") << "";  // the registry's two-part extension
  std::ofstream(dir / "d.json") << "";    // a preset or camera
  const auto openable = list_directory(dir, true);
  ASSERT_EQ(openable.size(), 5u);
  EXPECT_EQ(openable[0].name, "parts");
  EXPECT_TRUE(openable[0].directory);
  EXPECT_EQ(openable[1].name, "a.stl");
  EXPECT_EQ(openable[2].name, "b.STEP");
  EXPECT_EQ(openable[3].name, "c.nii.gz");
  EXPECT_EQ(openable[4].name, "d.json");
  EXPECT_EQ(list_directory(dir, false).size(), 6u);  // notes.txt too, never the hidden file
  EXPECT_THROW((void)list_directory(dir / "missing", true), std::filesystem::filesystem_error);
}

TEST(AnalysisReadout, NamesTheValuesUnderTheCursor) {
  // A torus map's channels: on its outer equator k1 = 1/r = 2.5, k2 = 1/(R + r) = 1/1.4.
  geom::Scene scene;
  scene.surfaces.push_back(std::make_shared<geom::Torus>(1.0, 0.4));
  render::RenderSettings s;
  s.width = 64, s.height = 48;
  s.camera.eye = {0, -6, 0}, s.camera.target = {0, 0, 0}, s.camera.up = {0, 0, 1};
  s.analysis.kind = core::AnalysisKind::Curvature;
  s.aovs = readout_channels();
  const render::Frame f = render::make_renderer("cpu")->render(scene, s);
  // The pixel centre on the outer equator facing the eye is on the ring's front, near x = 0.
  const auto text = readout(f, 32, 24);
  ASSERT_TRUE(text);
  EXPECT_NE(text->find("k1 2.5 "), std::string::npos) << *text;
  EXPECT_NE(text->find("k2 0.71"), std::string::npos) << *text;  // 5 degrees below the equator
  EXPECT_NE(text->find("H 1.61"), std::string::npos) << *text;
  EXPECT_NE(text->find("radius 0.4 "), std::string::npos) << *text;
  EXPECT_NE(text->find("draft -5 deg"), std::string::npos) << *text;  // the pixel centre's normal, 5 deg down
  EXPECT_FALSE(readout(f, 0, 0)) << "off the surface";
  EXPECT_FALSE(readout(f, -1, 3));
  EXPECT_FALSE(readout(f, 64, 3));
  render::Frame bare = f;
  bare.aovs.pop_back();  // without the draft channel
  EXPECT_FALSE(readout(bare, 32, 24));
}

}  // namespace
}  // namespace cs::view
