#include "terminal_reporter.h"

#include <unistd.h>

#include <cstdio>

namespace cs::app {

TerminalReporter::TerminalReporter(std::string program, bool verbose)
    : program_(std::move(program)), watched_(verbose || ::isatty(STDERR_FILENO)) {}

void TerminalReporter::message(scene::Level level, const std::string& line) {
  const std::lock_guard lock(mutex_);
  switch (level) {
    case scene::Level::Warning: std::fprintf(stderr, "%s: warning: %s\n", program_.c_str(), line.c_str()); break;
    case scene::Level::Note: std::fprintf(stderr, "%s: note: %s\n", program_.c_str(), line.c_str()); break;
    case scene::Level::Status:
      if (watched_) std::fprintf(stderr, "%s\n", line.c_str());
      break;
  }
}

void TerminalReporter::progress(const std::string& what, double fraction) {
  if (!watched_) return;
  const int percent = static_cast<int>(fraction * 100);
  const std::lock_guard lock(mutex_);
  if (what == label_ && percent / 5 == last_percent_ / 5 && percent < 100) return;
  if (what == label_ && last_percent_ >= 100 && percent >= 100) return;
  label_ = what;
  last_percent_ = percent;
  std::fprintf(stderr, "\r%s %3d%%%s", what.c_str(), percent, percent >= 100 ? "\n" : "");
}

}  // namespace cs::app
