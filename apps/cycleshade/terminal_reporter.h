#pragma once
// The programs' Reporter: warnings and notes on stderr ("cycleshade: warning: ..."), and
// status lines and progress ("\rtracing  45%", every 5 percent) where someone watches: on
// a terminal, or with -v.
#include <mutex>
#include <string>

#include <cs/scene/reporter.h>

namespace cs::app {

class TerminalReporter : public scene::Reporter {
 public:
  // `program`: the prefix of warnings and notes. `verbose`: status and progress even when
  // stderr is not a terminal.
  TerminalReporter(std::string program, bool verbose);
  void message(scene::Level level, const std::string& line) override;
  void progress(const std::string& what, double fraction) override;
  // Whether status lines and progress are shown.
  [[nodiscard]] bool watched() const { return watched_; }

 private:
  std::string program_;
  bool watched_;
  std::mutex mutex_;
  std::string label_;
  int last_percent_ = -1;
  bool finished_ = false;   // label_'s bar reached 100%
  bool line_open_ = false;  // a progress line without its newline yet
};

}  // namespace cs::app
