#include "cs/view/scene_loader.h"

#include <exception>
#include <utility>

namespace cs::view {

// What the worker reports to: progress into the loader, warnings into the result, and the
// loader's cancel flag.
class SceneLoader::Watcher : public scene::Reporter {
 public:
  Watcher(std::atomic<double>& progress, const std::atomic<bool>& cancel, std::vector<std::string>& lines)
      : progress_(progress), cancel_(cancel), lines_(lines) {}
  void message(scene::Level level, const std::string& line) override {
    if (level == scene::Level::Status) return;
    const std::lock_guard lock(mutex_);
    lines_.push_back((level == scene::Level::Warning ? "warning: " : "note: ") + line);
  }
  void progress(const std::string&, double fraction) override {
    // Worker threads finish out of order: keep the largest fraction.
    for (double seen = progress_; fraction > seen && !progress_.compare_exchange_weak(seen, fraction);) {
    }
  }
  [[nodiscard]] bool cancelled() const override { return cancel_; }

 private:
  std::atomic<double>& progress_;
  const std::atomic<bool>& cancel_;
  std::vector<std::string>& lines_;
  std::mutex mutex_;
};

SceneLoader::Load SceneLoader::default_load() {
  return [](const scene::SceneRequest& r, scene::Reporter& reporter) { return scene::load_scene(r, reporter); };
}

SceneLoader::~SceneLoader() {
  cancel_ = true;  // the window is gone: a load still running stops at its next progress report
  if (worker_.joinable()) worker_.join();
}

bool SceneLoader::start(scene::SceneRequest options) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true, progress_ = -1;
  start_ = std::chrono::steady_clock::now();
  file_ = options.model.empty() ? options.scene : options.model;
  worker_ = std::thread([this, o = std::move(options)]() mutable {
    Result r;
    Watcher watcher(progress_, cancel_, r.warnings);
    try {
      geom::Scene scene = load_(o, watcher);
      r.settings = scene::render_settings(o, scene);
      // The window draws with the gl backend, which shades with the tessellation's normals.
      if (o.exact_normals)
        r.warnings.push_back("--exact-normals: the viewer draws with the tessellation's normals (gl); "
                             "`cycleshade render --exact-normals` evaluates them at every pixel");
      for (const std::string& w : core::shading_warnings(r.settings->shading)) r.warnings.push_back(w);
      r.scene = std::move(scene);
    } catch (const std::invalid_argument& e) {
      r.error = e.what();  // an option, named in the message
    } catch (const std::exception& e) {
      r.error = e.what();
      if (!o.model.empty() && r.error.find(o.model) == std::string::npos) r.error = o.model + ": " + r.error;
    }
    r.options = std::move(o);
    const std::lock_guard lock(mutex_);
    result_ = std::move(r);
    running_ = false;
  });
  return true;
}

double SceneLoader::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::optional<SceneLoader::Result> SceneLoader::take() {
  const std::lock_guard lock(mutex_);
  return std::exchange(result_, std::nullopt);
}

}  // namespace cs::view
