// The programs' Reporter: one line a message, never onto an open progress line, and
// progress from worker threads that arrives out of order never runs backwards.
#include <gtest/gtest.h>

#include <unistd.h>

#include "terminal_reporter.h"

namespace cs::app {
namespace {

TEST(TerminalReporter, ProgressOnlyGrowsAndABarOfTheSameNameStartsAgain) {
  TerminalReporter r("cycleshade", true);
  testing::internal::CaptureStderr();
  r.progress("rendering", 0.10);
  r.progress("rendering", 0.12);  // the same 5 % step: not shown
  r.progress("rendering", 0.07);  // a late report of an earlier row: dropped
  r.message(scene::Level::Warning, "a warning");  // on its own line
  r.progress("rendering", 1.0);
  r.progress("rendering", 0.97);  // late, after the end: dropped
  r.progress("rendering", 0.0);   // the next render
  r.message(scene::Level::Status, "done");
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "\rrendering  10%\ncycleshade: warning: a warning\n\rrendering 100%\n\rrendering   0%\ndone\n");
}

TEST(TerminalReporter, StatusLinesOnlyWhereSomeoneWatches) {
  // Not watched: not verbose, and stderr no terminal (as under CTest; run by hand in a
  // terminal the reporter rightly shows more).
  if (::isatty(STDERR_FILENO)) GTEST_SKIP() << "stderr is a terminal";
  TerminalReporter quiet("cycleshade", false);
  testing::internal::CaptureStderr();
  quiet.message(scene::Level::Status, "tessellating");
  quiet.progress("reading", 0.5);
  quiet.message(scene::Level::Note, "isosurface at 0.5");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "cycleshade: note: isosurface at 0.5\n");
}

}  // namespace
}  // namespace cs::app
