#pragma once
// Where the scene library reports while it works: warnings and notes (one line each,
// naming the file or option), status lines, progress, and a way to cancel. Libraries never
// print; the program (or the Python module) gives a Reporter and decides what to show.
#include <functional>
#include <stdexcept>
#include <string>

namespace cs::scene {

enum class Level {
  Warning,  // something was read but is suspect ("3 degenerate triangles skipped")
  Note,     // a default the library chose that the user should know ("isosurface at 0.5")
  Status,   // what is being done ("tessellating 40 faces of part.step ..."): for -v or a terminal
};

class Reporter {
 public:
  virtual ~Reporter() = default;
  // `line`: one line, no prefix (the program adds "cycleshade: warning: " or shows it in a
  // window). May be called from worker threads, never from two at once.
  virtual void message(Level level, const std::string& line) { (void)level, (void)line; }
  // `what` ("reading", "tracing"), `fraction` 0..1. May be called from several worker
  // threads at once.
  virtual void progress(const std::string& what, double fraction) { (void)what, (void)fraction; }
  // Polled by long work (with each progress report); true ends it with Cancelled.
  [[nodiscard]] virtual bool cancelled() const { return false; }
};

// Thrown out of a load, a trace or a render when the Reporter said cancelled().
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

// A Reporter that drops everything and never cancels.
[[nodiscard]] Reporter& silent();

// A progress callback for the readers, tracers and renderers (their std::function<void(double)>):
// forwards to `reporter` under `what` and throws Cancelled once it is cancelled.
[[nodiscard]] std::function<void(double)> progress_of(Reporter& reporter, const std::string& what);

}  // namespace cs::scene
