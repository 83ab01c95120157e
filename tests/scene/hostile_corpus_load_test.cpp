// The library's loader (what the viewer and the Python module call) on every error case of
// the hostile corpus (tests/data/make-bad-inputs): load_scene throws a std::exception whose
// what() is one line naming the file and holding the case's TEXT.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <cs/scene/scene_request.h>

#include "support/bad_input_corpus.h"
#include "support/temp_dir.h"

namespace cs::scene {
namespace {
namespace fs = std::filesystem;

struct Outcome {
  char how = '?';    // 'e': threw a std::exception, 'u': threw something else, 'n': returned
  std::string what;  // the exception's what()
  int signal = 0;    // the signal that ended the load, if one did
};

// load_scene(request) in a child process: a reader that crashes on one case (a signal)
// fails that case and not the cases after it. The child starts no threads before it loads
// (the parent never loads), and a load that takes over a minute is ended by SIGALRM.
Outcome load_in_child(const SceneRequest& request) {
  int fds[2];
  if (::pipe(fds) != 0) return {'?', "pipe failed", 0};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::alarm(60);
    char how = 'n';
    std::string what;
    try {
      (void)load_scene(request);
    } catch (const std::exception& e) {
      how = 'e';
      what = e.what();
    } catch (...) {
      how = 'u';
    }
    const std::string message = how + what;
    for (std::size_t at = 0; at < message.size();) {
      const ssize_t n = ::write(fds[1], message.data() + at, message.size() - at);
      if (n <= 0) break;
      at += static_cast<std::size_t>(n);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string message;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Outcome o;
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  if (!message.empty()) {
    o.how = message[0];
    o.what = message.substr(1);
  }
  return o;
}

TEST(HostileCorpusLoad, EveryErrorCaseThrowsOneLineNamingTheFileAndTheProblem) {
  const fs::path dir = test::temp_dir();
  int n = 0;
  for (const test::BadInput& c : test::make_bad_inputs(dir / "corpus")) {
    if (c.kind != "error") continue;
    SceneRequest request;
    (c.field ? request.field : request.model) = c.file.string();
    const Outcome o = load_in_child(request);
    SCOPED_TRACE(c.file.string() + ": " + o.what);
    EXPECT_EQ(o.signal, 0) << "the load was killed by signal " << o.signal;
    EXPECT_EQ(o.how, 'e') << (o.how == 'n' ? "it loaded" : "no std::exception");
    EXPECT_EQ(o.what.find('\n'), std::string::npos) << "one line";
    EXPECT_NE(o.what.find(c.file.filename().string()), std::string::npos) << "the message must name the file";
    EXPECT_NE(test::without_path(o.what, c.file).find(c.text), std::string::npos) << "expected: " << c.text;
    ++n;
  }
  EXPECT_GE(n, 130);  // make-bad-inputs writes 143 error cases, 4 more from occt-misc
}

}  // namespace
}  // namespace cs::scene
