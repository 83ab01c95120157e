#pragma once
// Progress of long work on stderr: "\rrendering  45%", at most every 5 percent.
#include <functional>

namespace cs::app {

// Empty (no reports) when not `enabled`; else a thread-safe printer of fractions 0..1.
[[nodiscard]] std::function<void(double)> progress_printer(bool enabled, const char* what);

}  // namespace cs::app
