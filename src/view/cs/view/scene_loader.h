#pragma once
// Loads a scene on a worker thread, so the window stays responsive while a big file is read
// (and its progress can be shown). The library's warnings come back with the result; a
// loader destroyed mid-load cancels it.
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <cs/geom/scene.h>
#include <cs/render/render_settings.h>

#include <cs/scene/scene_request.h>

namespace cs::view {

class SceneLoader {
 public:
  struct Result {
    scene::SceneRequest options;  // what was loaded
    std::optional<geom::Scene> scene;
    std::optional<render::RenderSettings> settings;
    std::string error;  // one line, naming the file, when the scene is empty
    std::vector<std::string> warnings;  // the library's warnings and notes, one line each
  };

  // What loads a scene (scene::load_scene; a test gives one it can hold back).
  using Load = std::function<geom::Scene(const scene::SceneRequest&, scene::Reporter& reporter)>;

  explicit SceneLoader(Load load = default_load()) : load_(std::move(load)) {}
  ~SceneLoader();
  SceneLoader(const SceneLoader&) = delete;
  SceneLoader& operator=(const SceneLoader&) = delete;

  // Starts loading `options`' scene; false (and nothing starts) while a load is running.
  bool start(scene::SceneRequest options);
  [[nodiscard]] bool busy() const { return running_; }
  // The fraction done, or a negative value where the reader does not say.
  [[nodiscard]] double progress() const { return progress_; }
  [[nodiscard]] double seconds() const;
  [[nodiscard]] const std::string& file() const { return file_; }
  // The finished load, once (then empty until the next one finishes).
  [[nodiscard]] std::optional<Result> take();

 private:
  class Watcher;
  static Load default_load();

  Load load_;
  std::atomic<bool> cancel_{false};
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<double> progress_{-1};
  std::chrono::steady_clock::time_point start_;
  std::string file_;
  std::mutex mutex_;
  std::optional<Result> result_;
};

}  // namespace cs::view
