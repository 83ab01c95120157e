#include "terminal_reporter.h"

#include <unistd.h>

#include <cstdio>

namespace cs::app {

TerminalReporter::TerminalReporter(std::string program, bool verbose)
    : program_(std::move(program)), watched_(verbose || ::isatty(STDERR_FILENO)) {}

void TerminalReporter::message(scene::Level level, const std::string& line) {
  const std::lock_guard lock(mutex_);
  if (line_open_) std::fputc('\n', stderr), line_open_ = false;  // not onto a "\rtracing 45%" line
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
  if (what == label_) {
    // Worker threads report out of order: late reports of a finished bar are dropped, and a
    // bar of the same name starts again only from its beginning.
    if (finished_ && percent >= 5) return;
    if (!finished_ && (percent <= last_percent_ || (percent / 5 == last_percent_ / 5 && percent < 100))) return;
    if (finished_) last_percent_ = -1;
  }
  label_ = what;
  last_percent_ = percent;
  finished_ = percent >= 100;
  std::fprintf(stderr, "\r%s %3d%%%s", what.c_str(), percent, finished_ ? "\n" : "");
  line_open_ = !finished_;
}

}  // namespace cs::app
