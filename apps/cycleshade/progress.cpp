#include "progress.h"

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

namespace cs::app {

std::function<void(double)> progress_printer(bool enabled, const char* what) {
  if (!enabled) return {};
  auto mutex = std::make_shared<std::mutex>();
  auto last = std::make_shared<int>(-1);
  return [mutex, last, label = std::string(what)](double f) {
    const int percent = static_cast<int>(f * 100);
    std::lock_guard lock(*mutex);
    if (percent / 5 == *last / 5 && percent < 100) return;
    *last = percent;
    std::fprintf(stderr, "\r%s %3d%%%s", label.c_str(), percent, percent >= 100 ? "\n" : "");
  };
}

}  // namespace cs::app
