// io::read_isolated: what a reader does in its child process comes back as bytes or as one
// IoError naming the file, whatever the reader does (crash, hang, allocate without end,
// throw, print), and the caller hears its progress and warnings.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>
#include <vector>

#include <cs/core/sanitizers.h>
#include <cs/io/io_error.h>
#include <cs/io/isolated_read.h>
#include <cs/io/read_policy.h>

namespace cs::io {
namespace {

const std::filesystem::path kFile = "model.ply";

// The message of the IoError `read` ends in, or "no error".
std::string error_of(const std::function<std::string(ChildReport&)>& read, IsolationLimits limits = {}) {
  try {
    (void)read_isolated(kFile, "test", limits, read);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(IsolatedRead, ReturnsTheChildsBytesAndForwardsProgressAndWarnings) {
  std::vector<double> progress;
  std::vector<std::string> warnings;
  std::string big(5'000'000, 'x');  // more than a pipe holds: the parent reads while the child writes
  big[4'999'999] = 'y';
  const std::string got = read_isolated(
      kFile, "test", {},
      [&](ChildReport& r) {
        r.progress(0.25);
        r.warning("2 degenerate triangles skipped");
        r.warning("assimp: line 'v 1\n\x1b[2J' \xff");  // a library quoting the file: one line
        r.progress(1.0);
        std::cout << "a reader printing to stdout" << std::endl;  // goes nowhere
        return big;
      },
      {[&](double f) { progress.push_back(f); }, [&](const std::string& w) { warnings.push_back(w); }});
  EXPECT_EQ(got, big);
  EXPECT_EQ(progress, (std::vector<double>{0.25, 1.0}));
  EXPECT_EQ(warnings, (std::vector<std::string>{"2 degenerate triangles skipped", "assimp: line 'v 1 ?[2J' ?"}));
}

TEST(IsolatedRead, WarningsInTheProcessAreOneLineToo) {
  IsolationLimits limits;
  limits.in_process = true;
  std::vector<std::string> warnings;
  (void)read_isolated(
      kFile, "test", limits,
      [](ChildReport& r) {
        r.warning("a\r\nb");
        return std::string();
      },
      {nullptr, [&](const std::string& w) { warnings.push_back(w); }});
  EXPECT_EQ(warnings, (std::vector<std::string>{"a  b"}));
}

TEST(IsolatedRead, TheChildsExceptionIsOneLineNamingTheFileOnce) {
  const std::string e = error_of([](ChildReport&) -> std::string { throw IoError(kFile, "face 1 names vertex 9"); });
  EXPECT_EQ(e, "model.ply: face 1 names vertex 9");
  // A name that is not UTF-8 (Latin-1 "caf\xe9") is written with a '?', once.
  const std::filesystem::path latin1 = "caf\xe9.ply";
  try {
    (void)read_isolated(latin1, "test", {}, [&](ChildReport&) -> std::string { throw IoError(latin1, "bad"); });
    ADD_FAILURE() << "no error";
  } catch (const IoError& err) {
    EXPECT_STREQ(err.what(), "caf?.ply: bad");
  }
}

TEST(IsolatedRead, ACrashIsReportedAndThisProcessLivesOn) {
  // An abort: what a reader's failed assertion does, and what a segmentation fault becomes
  // under AddressSanitizer (which catches it and aborts), so both builds see the same.
  const std::string e = error_of([](ChildReport&) -> std::string { std::abort(); });
  EXPECT_EQ(e, "model.ply: corrupt file: the test reader crashed on it (an abort)");
}

TEST(IsolatedRead, AHangIsStoppedAtTheTimeLimit) {
  IsolationLimits limits;
  limits.seconds = 1;
  const std::string e = error_of(
      [](ChildReport&) -> std::string {
        for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      },
      limits);
  EXPECT_EQ(e, "model.ply: the test reader did not finish in 1 s (a corrupt file?); it was stopped");
}

TEST(IsolatedRead, AnAllocationPastTheLimitIsNamed) {
  // Under AddressSanitizer (the sanitizer job) the child has no address-space limit (its shadow
  // memory needs terabytes); the regular build runs this.
  if (!isolation_limits_memory()) GTEST_SKIP() << "no address-space limit under AddressSanitizer";
  IsolationLimits limits;
  limits.memory_bytes = std::size_t{64} << 20;
  limits.memory_limit_text = "the memory budget of 64.0 MiB (--memory-budget)";
  const std::string e = error_of(
      [](ChildReport&) {
        std::vector<char> v(std::size_t{1} << 30, 'a');  // 1 GiB: past the limit
        return std::string(v.data(), 1);
      },
      limits);
  EXPECT_EQ(e,
            "model.ply: reading it needs more than the memory budget of 64.0 MiB (--memory-budget); a corrupt file, or "
            "a count in it that lies?");
}

TEST(IsolatedRead, AnAllocationNoProcessCanHoldIsOutOfMemory) {
  // 4 TiB: past the child's address-space limit in the regular build (a bad_alloc there) and
  // past ASan's largest allocation in the sanitizer build (its report, told to the parent as
  // out of memory: what a hostile count does, not a bug): the same message in both.
  IsolationLimits limits;
  limits.memory_bytes = std::size_t{64} << 20;
  limits.memory_limit_text = "the memory budget of 64.0 MiB (--memory-budget)";
  const std::string e = error_of(
      [](ChildReport&) {
        volatile std::size_t n = std::size_t{1} << 42;
        std::vector<char> v(n);
        return std::string(v.data(), 1);
      },
      limits);
  EXPECT_EQ(e,
            "model.ply: reading it needs more than the memory budget of 64.0 MiB (--memory-budget); a corrupt file, or "
            "a count in it that lies?");
}

#ifdef CS_ADDRESS_SANITIZER
// Only the sanitizer build sees these: there a sanitizer's report in the child is a bug (of
// ours or a library's) that must not pass as a hostile file's contained crash, so the parent
// stops and says where, after the child's own report (its stderr here is gtest's file, which
// the child cannot write); the regular build has no sanitizer to report anything.
TEST(IsolatedRead, AMemoryErrorInTheChildStopsThisProcess) {
  const auto overflow = [](ChildReport&) {
    std::vector<int> v(2, 7);
    volatile std::size_t i = 6;
    return std::to_string(v.data()[i]);
  };
  EXPECT_DEATH((void)read_isolated(kFile, "test", {}, overflow),
               "READ of size 4 at .*heap-buffer-overflow in the test reader's child process reading model.ply");
}

TEST(IsolatedRead, UndefinedBehaviourInTheChildStopsThisProcess) {
  const auto overflow = [](ChildReport&) {
    volatile int big = 2147483647;
    return std::to_string(big + 1);
  };
  EXPECT_DEATH((void)read_isolated(kFile, "test", {}, overflow),
               "signed integer overflow: 2147483647 \\+ 1 .*undefined behaviour in the test reader's child process reading model.ply");
}

}  // namespace
}  // namespace cs::io
namespace __lsan {  // the sanitizer runtime's own (clang 14), which the reads' atfork handlers take
void LockAllocator() __attribute__((weak));
void UnlockAllocator() __attribute__((weak));
}  // namespace __lsan
namespace cs::io {
namespace {

TEST(IsolatedRead, AChildForkedWhileAnotherThreadHoldsTheAllocatorCanAllocate) {
  // Another thread inside malloc at the fork: here held there on purpose, for 200 ms. The
  // fork waits for it; without that the child inherits the held lock and never finishes.
  ASSERT_TRUE(__lsan::LockAllocator && __lsan::UnlockAllocator) << "this sanitizer runtime has no allocator lock";
  (void)read_isolated(kFile, "test", {}, [](ChildReport&) { return std::string(); });  // handlers installed first
  std::atomic<bool> held{false};
  std::thread holder([&held] {
    __lsan::LockAllocator();
    held = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    __lsan::UnlockAllocator();
  });
  while (!held) std::this_thread::yield();  // the fork comes while it is held
  IsolationLimits limits;
  limits.seconds = 20;
  std::string got;
  try {
    got = read_isolated(kFile, "test", limits, [](ChildReport&) {
      std::vector<std::string> blocks;  // small and large blocks: both of the allocator's parts
      for (std::size_t size = 16; size <= (std::size_t{4} << 20); size *= 2) blocks.emplace_back(size, 'x');
      return std::to_string(blocks.size());
    });
  } catch (const IoError& e) {
    got = e.what();
  }
  holder.join();
  EXPECT_EQ(got, "19");
}
#endif

TEST(IsolatedRead, OutputOverTheLimitIsRefused) {
  IsolationLimits limits;
  limits.output_bytes = 1000;
  const std::string e = error_of([](ChildReport&) { return std::string(1001, 'x'); }, limits);
  EXPECT_EQ(e, "model.ply: the test reader's output is over the limit of 1000 bytes");
}

TEST(IsolatedRead, TheChildWritesNoFiles) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "cycleshade-isolated-read-test.txt";
  std::filesystem::remove(out);
  const std::string got = read_isolated(kFile, "test", {}, [&](ChildReport&) {
    std::FILE* f = std::fopen(out.c_str(), "w");
    const bool wrote = f && std::fputs("written", f) >= 0 && std::fflush(f) == 0;
    if (f) std::fclose(f);
    return std::string(wrote ? "wrote" : "refused");
  });
  EXPECT_EQ(got, "refused");
  EXPECT_EQ(std::filesystem::exists(out) ? std::filesystem::file_size(out) : 0u, 0u);
  std::filesystem::remove(out);
}

TEST(IsolatedRead, AProgressCallbackThatThrowsCancelsTheChild) {
  struct Cancelled {};
  IsolationLimits limits;
  limits.seconds = 20;  // without the cancel: an IoError at the time limit, and the test fails
  EXPECT_THROW((void)read_isolated(
                   kFile, "test", limits,
                   [](ChildReport& r) -> std::string {
                     for (;;) {  // a long read that reports as it goes
                       r.progress(0.5);
                       std::this_thread::sleep_for(std::chrono::milliseconds(20));
                     }
                   },
                   {[](double) { throw Cancelled{}; }, nullptr}),
               Cancelled);
}

// The pipes this process holds open for writing, other than stdout and stderr.
int write_pipes() {
  int n = 0;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/self/fd")) {
    const int number = std::atoi(fd.path().filename().c_str());
    std::error_code ec;
    const std::string target = std::filesystem::read_symlink(fd.path(), ec).string();
    if (ec || number <= 2 || target.rfind("pipe:", 0) != 0) continue;
    std::ifstream info("/proc/self/fdinfo/" + std::to_string(number));
    for (std::string key, value; info >> key >> value;)
      if (key == "flags:" && (std::stoi(value, nullptr, 8) & 3) == 1) ++n;  // O_WRONLY
  }
  return n;
}

TEST(IsolatedRead, ReadsOnManyThreadsGiveNoChildAnotherReadsPipe) {
  // A child that held a copy of another read's pipe would keep that read from seeing its
  // end until the child ended. Each child counts the pipes it can write to: its own only.
  const auto count = [](ChildReport&) { return std::to_string(write_pipes()); };
  const std::string alone = read_isolated(kFile, "test", {}, count);
  std::vector<std::thread> threads;
  std::vector<std::vector<std::string>> seen(4);
  for (auto& s : seen)
    threads.emplace_back([&s, &count] {
      for (int i = 0; i < 60; ++i) s.push_back(read_isolated(kFile, "test", {}, count));
    });
  for (std::thread& t : threads) t.join();
  for (const auto& s : seen)
    for (const std::string& n : s) ASSERT_EQ(n, alone) << "a child held another read's pipe";
}

TEST(IsolatedRead, LimitsFollowTheBudgetAndASmallFilesSize) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "cycleshade-limits-test.off";
  { std::ofstream(file) << "OFF\n1000000000 1 0\n"; }
  ReadPolicy policy;
  policy.memory_budget = std::size_t{8} << 30;
  const IsolationLimits mesh = isolation_limits(file, policy, 100);
  EXPECT_EQ(mesh.memory_bytes, 2 * (std::size_t{512} << 20) + (std::size_t{256} << 20));  // the floor, twice, and the reader's
  EXPECT_EQ(mesh.memory_limit_text, "512.0 MiB, the most a file of 19 bytes can need");
  EXPECT_EQ(mesh.output_bytes, policy.memory_budget);
  EXPECT_DOUBLE_EQ(mesh.seconds, 30 + 19.0 / (1 << 20));
  const IsolationLimits grid = isolation_limits(file, policy);  // no cap by size
  EXPECT_EQ(grid.memory_limit_text, "the memory budget of 8.0 GiB (--memory-budget)");
  const std::size_t slack = std::size_t{256} << 20;
  policy.memory_budget = std::size_t{256} << 20;  // small: twice the budget
  EXPECT_EQ(isolation_limits(file, policy).memory_bytes, 2 * policy.memory_budget + slack);
  // The default budget, half the machine: twice that would be all of it; three quarters.
  const auto machine = static_cast<double>(physical_memory());
  EXPECT_NEAR(static_cast<double>(isolation_limits(file, ReadPolicy{}).memory_bytes), 0.75 * machine, 1.0);
  policy.memory_budget = physical_memory();  // a budget the user gave over three quarters: it and the slack
  EXPECT_EQ(isolation_limits(file, policy).memory_bytes, policy.memory_budget + slack);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace cs::io
