#include "cs/scene/reporter.h"

namespace cs::scene {

Reporter& silent() {
  static Reporter none;
  return none;
}

std::function<void(double)> progress_of(Reporter& reporter, const std::string& what) {
  return [&reporter, what](double fraction) {
    if (reporter.cancelled()) throw Cancelled();
    reporter.progress(what, fraction);
  };
}

}  // namespace cs::scene
