#include "cs/io/isolated_read.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <new>
#include <sstream>
#include <stdexcept>

#include <cs/core/sanitizers.h>
#ifdef CS_ADDRESS_SANITIZER
#include <sanitizer/asan_interface.h>
#include <sanitizer/common_interface_defs.h>
#endif

#include "cs/io/io_error.h"
#include "cs/io/read_policy.h"

namespace cs::io {
namespace {

// The pipe carries messages: one tag byte, an 8-byte length, the payload.
enum Tag : char {
  kProgress = 'p', kWarning = 'w', kError = 'e', kOutOfMemory = 'm', kResult = 'r',
  kSanitizerError = 's'  // sanitizer builds: a report of ASan or UBSan in the child (a bug, not the file's)
};

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool send(int fd, Tag tag, const std::string& payload) {
  char head[9];
  head[0] = tag;
  const std::uint64_t size = payload.size();
  std::memcpy(head + 1, &size, 8);
  if (payload.size() <= 4096) {  // one write: the parent wakes once
    std::string message(head, 9);
    message += payload;
    return write_all(fd, message.data(), message.size());
  }
  return write_all(fd, head, 9) && write_all(fd, payload.data(), payload.size());
}

class PipeReport : public ChildReport {
 public:
  explicit PipeReport(int fd) : fd_(fd) {}
  void progress(double fraction) override {
    // Ten messages a second at most: each wakes the parent, and a small file's read would
    // spend more time in those switches than in reading.
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1 && now - last_sent_ < std::chrono::milliseconds(100)) return;
    last_sent_ = now;
    std::string p(sizeof fraction, '\0');
    std::memcpy(p.data(), &fraction, sizeof fraction);
    send(fd_, kProgress, p);
  }
  void warning(const std::string& text) override { send(fd_, kWarning, text); }

 private:
  int fd_;
  std::chrono::steady_clock::time_point last_sent_{};
};

// The address space the child already has (its parent's libraries, heaps, thread stacks).
std::size_t inherited_address_space() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// Set in a reader's child: a read there (one reader calling another) runs in that process,
// already limited, instead of forking again (the child's copy of the fork mutex is still
// locked: taking it again would deadlock).
bool in_reader_child = false;

#ifdef CS_ADDRESS_SANITIZER
int child_pipe = -1;  // the reader child's end of the pipe, for the sanitizers' death callback

// An allocation the sanitizer refused (ASan has no RLIMIT_AS to hit: its shadow needs the
// address space) is what a hostile count does, and what the isolation is for: out of memory,
// as a release build's bad_alloc. Any other report is a bug of ours or of a library: the
// parent is told, and stops (its report went to the parent's stderr).
void on_sanitizer_death() {
  const char* what = __asan_get_report_description();
  const std::string kind = what ? what : "";
  for (const char* resource : {"out-of-memory", "allocation-size-too-big", "calloc-overflow", "rss-limit-exceeded",
                               "malloc-limit-exceeded"})
    if (kind == resource) {
      send(child_pipe, kOutOfMemory, "");
      return;
    }
  send(child_pipe, kSanitizerError, kind.empty() ? "undefined behaviour" : kind);
}

// ASan before LLVM 18 does not hold its allocator's locks across fork: a child forked while
// another thread of the parent was inside malloc inherits a lock no one will release and
// hangs at its first allocation (seen in CI, one read in a few hundred with threads reading
// beside each other). LLVM 18 installs these atfork handlers itself; for clang 14's runtime
// they are installed here, with the same internal functions (weak: a runtime without them
// is left as it is).
}  // namespace
}  // namespace cs::io
namespace __lsan {
void LockThreadRegistry() __attribute__((weak));
void UnlockThreadRegistry() __attribute__((weak));
void LockAllocator() __attribute__((weak));
void UnlockAllocator() __attribute__((weak));
}  // namespace __lsan
namespace __sanitizer {
void StackDepotLockAll() __attribute__((weak));
void StackDepotUnlockAll() __attribute__((weak));
}  // namespace __sanitizer
namespace cs::io {
namespace {

void lock_sanitizer_state() {
  __lsan::LockThreadRegistry();
  __lsan::LockAllocator();
  __sanitizer::StackDepotLockAll();
}

void unlock_sanitizer_state() {
  __sanitizer::StackDepotUnlockAll();
  __lsan::UnlockAllocator();
  __lsan::UnlockThreadRegistry();
}

void hold_sanitizer_locks_across_fork() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    if (__lsan::LockThreadRegistry && __lsan::UnlockThreadRegistry && __lsan::LockAllocator &&
        __lsan::UnlockAllocator && __sanitizer::StackDepotLockAll && __sanitizer::StackDepotUnlockAll)
      ::pthread_atfork(lock_sanitizer_state, unlock_sanitizer_state, unlock_sanitizer_state);
  });
}
#else
void hold_sanitizer_locks_across_fork() {}
#endif

// Sanitizer builds: the pipe a reader child's sanitizer reports go through, for the parent
// to show (the child cannot write them to a stderr that is a file: RLIMIT_FSIZE is 0 there).
// Both ends non-blocking: a report past the pipe's 64 KiB is cut short, not a hung child.
struct ReportPipe {
  int read_end = -1, write_end = -1;
  ReportPipe() {
#ifdef CS_ADDRESS_SANITIZER
    int ends[2];
    if (::pipe2(ends, O_CLOEXEC | O_NONBLOCK) != 0) return;
    read_end = ends[0];
    write_end = ends[1];
#endif
  }
  ReportPipe(const ReportPipe&) = delete;
  ReportPipe& operator=(const ReportPipe&) = delete;
  ~ReportPipe() {
    close_read_end();
    close_write_end();
  }
  void close_read_end() {
    if (read_end >= 0) ::close(read_end);
    read_end = -1;
  }
  void close_write_end() {
    if (write_end >= 0) ::close(write_end);
    write_end = -1;
  }
  // What the child wrote, once it has ended.
  std::string drain() const {
    std::string text;
    char buffer[4096];
    ssize_t n;
    while (read_end >= 0 && ((n = ::read(read_end, buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR)))
      if (n > 0) text.append(buffer, static_cast<std::size_t>(n));
    return text;
  }
};

[[noreturn]] void run_child(int fd, ReportPipe& reports, const IsolationLimits& limits,
                            const std::function<std::string(ChildReport&)>& read) {
  in_reader_child = true;
  reports.close_read_end();
#ifdef CS_ADDRESS_SANITIZER
  // The sanitizers' reports go to the parent (not to /dev/null with the readers' chatter),
  // and their death is told to the parent instead of a host's callback (libFuzzer would
  // write an empty finding: the child may write no files).
  child_pipe = fd;
  if (reports.write_end >= 0)
    __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(reports.write_end)));
  __sanitizer_set_death_callback(on_sanitizer_death);
#endif
  // Readers print progress and complaints: to nowhere, not into our stdout.
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) {
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
  }
  std::cout.rdbuf(nullptr);
  rlimit none{0, 0};
  ::setrlimit(RLIMIT_CORE, &none);   // a crash leaves no core file
  ::setrlimit(RLIMIT_FSIZE, &none);  // a reader writes no files (the pipe is not one)
  ::signal(SIGXFSZ, SIG_IGN);
  // A crash or the alarm ends the child by its signal, which the parent names: not through
  // handlers the host installed (libFuzzer's would write a finding for a crash this read
  // handles; an application's crash reporter might hang).
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM}) ::signal(sig, SIG_DFL);
  if (isolation_limits_memory()) {
    const rlim_t as = inherited_address_space() + limits.memory_bytes;
    rlimit r{as, as};
    ::setrlimit(RLIMIT_AS, &r);
  }
  ::alarm(static_cast<unsigned>(limits.seconds) + 1);  // the parent kills it first; this in case it cannot
  PipeReport report(fd);
  int status = 0;
  try {
    const std::string result = read(report);
    if (!send(fd, kResult, result)) status = 3;
  } catch (const std::bad_alloc&) {
    send(fd, kOutOfMemory, "");
  } catch (const std::length_error&) {  // a vector asked for more than it can hold
    send(fd, kOutOfMemory, "");
  } catch (const std::exception& e) {
    send(fd, kError, e.what());
  } catch (...) {
    send(fd, kError, "the reader failed with an unknown error");
  }
  ::_exit(status);
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "a segmentation fault";
    case SIGBUS: return "a bus error";
    case SIGABRT: return "an abort";
    case SIGFPE: return "an arithmetic exception";
    case SIGILL: return "an illegal instruction";
    default: return "signal " + std::to_string(sig);
  }
}

// A started reader: its end of the pipe and its process. Whatever leaves read_isolated (an
// answer, an exception of ours or of a callback) closes the pipe and reaps the child,
// killing it first unless it has ended.
class ReaderProcess {
 public:
  ReaderProcess(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
  ReaderProcess(const ReaderProcess&) = delete;
  ReaderProcess& operator=(const ReaderProcess&) = delete;
  ~ReaderProcess() {
    if (pid_ > 0) wait(true);
  }
  [[nodiscard]] int fd() const { return fd_; }
  // Closes the pipe, kills the child where `kill`, and returns its wait status.
  int wait(bool kill) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (kill) ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_;
  int fd_;
};

// Held from a pipe's creation until the parent has closed the pipe's writing end: a thread
// that forks meanwhile would give its child a copy of that end (O_CLOEXEC acts on exec, not
// on fork), and this read would not see its end of file until that other child ended.
std::mutex& fork_mutex() {
  static std::mutex m;
  return m;
}

// The message of the child's exception without the file's name it starts with.
std::string problem_of(const std::filesystem::path& file, std::string what) {
  const std::string prefix = one_line(file.string()) + ": ";  // as IoError wrote it in the child
  if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
  return what;
}

}  // namespace

IsolationLimits isolation_limits(const std::filesystem::path& file, const ReadPolicy& policy, double per_file_byte) {
  IsolationLimits limits;
  std::error_code ec;
  const double size = static_cast<double>(std::filesystem::file_size(file, ec));
  limits.seconds = policy.seconds > 0 ? policy.seconds : reading_seconds(ec ? 0 : size);
  double data = static_cast<double>(policy.memory_budget);
  if (per_file_byte > 0 && !ec) {
    const double cap = std::max(static_cast<double>(std::size_t{512} << 20), per_file_byte * size);
    if (cap < data) {
      data = cap;
      limits.memory_limit_text = memory_size_text(static_cast<std::size_t>(cap)) + ", the most a file of " +
                                 memory_size_text(static_cast<std::size_t>(size)) + " can need";
    }
  }
  // Twice the data: a reader holds its own structures beside the arrays it sends back. But
  // not past three quarters of the machine (twice the default budget is all of it), unless
  // the budget the user gave needs more.
  const double slack = static_cast<double>(std::size_t{256} << 20);
  const double machine = 0.75 * static_cast<double>(physical_memory());
  limits.memory_bytes = static_cast<std::size_t>(std::min(2 * data + slack, std::max(data + slack, machine)));
  if (limits.memory_limit_text.empty())
    limits.memory_limit_text = "the memory budget of " + memory_size_text(policy.memory_budget) + " (--memory-budget)";
  limits.output_bytes = policy.memory_budget;
  limits.in_process = policy.in_process;
  return limits;
}

double reading_seconds(double bytes) { return std::min(3600.0, 30 + bytes / (1 << 20)); }

bool isolation_limits_memory() { return !kAddressSanitizer; }

std::string read_isolated(const std::filesystem::path& file, const std::string& reader, const IsolationLimits& limits,
                          const std::function<std::string(ChildReport&)>& read, const ReportCallbacks& callbacks) {
  if (limits.in_process || in_reader_child) {
    struct Here : ChildReport {
      const ReportCallbacks* to = nullptr;
      void progress(double f) override {
        if (to->progress) to->progress(f);
      }
      void warning(const std::string& w) override {
        if (to->warning) to->warning(one_line(w));
      }
    } here;
    here.to = &callbacks;
    return read(here);
  }
  hold_sanitizer_locks_across_fork();
  std::unique_lock<std::mutex> forking(fork_mutex());
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw IoError(file, std::string("cannot start the reader: ") + std::strerror(errno));
  ReportPipe reports;
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw IoError(file, std::string("cannot start the reader's process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], reports, limits, read);
  }
  ::close(fds[1]);
  reports.close_write_end();
  forking.unlock();
  ReaderProcess child(pid, fds[0]);
  const int fd = child.fd();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.seconds);
  bool timed_out = false, over_output = false, out_of_memory = false, have_result = false, too_big_here = false;
  std::string sanitizer_error;  // kSanitizerError's (sanitizer builds)
  std::exception_ptr cancelled;  // what a callback threw
  std::string error, result;
  // Reads exactly `size` bytes into `into`, waiting until the deadline; false at EOF or timeout.
  auto read_exactly = [&](char* into, std::size_t size) {
    while (size > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) {
        timed_out = true;
        return false;
      }
      pollfd p{fd, POLLIN, 0};
      const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) continue;
      const ssize_t n = ::read(fd, into, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      into += n;
      size -= static_cast<std::size_t>(n);
    }
    return true;
  };
  for (;;) {
    char head[9];
    if (!read_exactly(head, 9)) break;
    std::uint64_t size = 0;
    std::memcpy(&size, head + 1, 8);
    if (size > limits.output_bytes) {
      over_output = true;
      break;
    }
    std::string payload;
    try {
      payload.resize(size);
    } catch (const std::bad_alloc&) {  // within the budget, but more than this process can have
      too_big_here = true;
      break;
    }
    if (!read_exactly(payload.data(), payload.size())) break;
    switch (head[0]) {
      case kProgress: {
        double f = 0;
        if (payload.size() == sizeof f) std::memcpy(&f, payload.data(), sizeof f);
        try {
          if (callbacks.progress) callbacks.progress(f);
        } catch (...) {  // the caller cancels: the child is stopped, the exception goes on
          cancelled = std::current_exception();
        }
        break;
      }
      case kWarning:
        try {
          if (callbacks.warning) callbacks.warning(one_line(payload));  // a library's text, from the file
        } catch (...) {
          cancelled = std::current_exception();
        }
        break;
      case kError: error = std::move(payload); break;
      case kOutOfMemory: out_of_memory = true; break;
      case kSanitizerError: sanitizer_error = std::move(payload); break;
      case kResult:
        result = std::move(payload);
        have_result = true;
        break;
      default: over_output = true; break;  // not our protocol: the child is not to be believed
    }
    if (over_output || cancelled) break;
  }
  const int status = child.wait(timed_out || over_output || too_big_here || cancelled);
#ifdef CS_ADDRESS_SANITIZER
  if (!sanitizer_error.empty()) {
    // Only a sanitizer build's child sends it: a finding for the test or the fuzzer, which a
    // contained crash would hide. The child's report, then a summary, said through the
    // sanitizer's own printer.
    std::istringstream report(reports.drain());
    for (std::string line; std::getline(report, line);) __sanitizer_report_error_summary(line.c_str());
    const std::string summary =
        sanitizer_error + " in the " + reader + " reader's child process reading " + file.string();
    __sanitizer_report_error_summary(summary.c_str());
    std::abort();
  }
#endif
  if (cancelled) std::rethrow_exception(cancelled);
  if (too_big_here)
    throw IoError(file, "the " + reader + " reader's output is more than this process can hold in memory");
  if (timed_out)
    throw IoError(file, "the " + reader + " reader did not finish in " + std::to_string(static_cast<long>(limits.seconds)) +
                            " s (a corrupt file?); it was stopped");
  if (over_output)
    throw IoError(file, "the " + reader + " reader's output is over the limit of " + memory_size_text(limits.output_bytes));
  if (out_of_memory)
    throw IoError(file, "reading it needs more than " +
                            (limits.memory_limit_text.empty() ? memory_size_text(limits.memory_bytes)
                                                              : limits.memory_limit_text) +
                            "; a corrupt file, or a count in it that lies?");
  if (!error.empty()) throw IoError(file, problem_of(file, error));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGALRM || sig == SIGXCPU)
      throw IoError(file, "the " + reader + " reader did not finish in time (a corrupt file?); it was stopped");
    if (sig == SIGKILL)
      throw IoError(file, "the " + reader + " reader was killed (out of memory?) while reading it");
    throw IoError(file, "corrupt file: the " + reader + " reader crashed on it (" + signal_name(sig) + ")");
  }
  if (!have_result || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw IoError(file, "the " + reader + " reader ended without a result");
  return result;
}

}  // namespace cs::io
