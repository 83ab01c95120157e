#include "scene_loader.h"

#include <exception>
#include <utility>

namespace cs::view {

SceneLoader::~SceneLoader() {
  if (worker_.joinable()) worker_.join();  // a load cannot be cancelled; the window is gone by now
}

bool SceneLoader::start(app::ViewOptions options) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true, progress_ = -1;
  start_ = std::chrono::steady_clock::now();
  file_ = options.model.empty() ? options.scene : options.model;
  worker_ = std::thread([this, o = std::move(options)]() mutable {
    Result r;
    try {
      geom::Scene scene = load_(o, [this](double f) { progress_ = f; });
      r.settings = app::make_settings(o, scene);
      r.scene = std::move(scene);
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
