#pragma once
// Third-party readers (assimp, libnifti, teem, VTK, Open CASCADE) are not written for files
// that lie: some crash, loop or allocate without end on a file cut short or a header that
// claims a billion elements. read_isolated runs such a parse in a child process with limits
// on its time, address space and output, and takes back the bytes it returns through a
// pipe: a crash, a hang or an allocation past the budget in the child becomes one IoError
// naming the file, and this process never runs the reader on the file itself.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "cs/io/read_policy.h"

namespace cs::io {

struct IsolationLimits {
  std::size_t memory_bytes = std::size_t{4} << 30;  // address space beyond what the child inherits
  double seconds = 600;                             // wall clock, then the child is killed
  std::size_t output_bytes = std::size_t{16} << 30; // the most the child may send back
  // What the memory limit is, in the user's terms, for the message when the child runs out of
  // it ("the memory budget of 4.0 GiB (--memory-budget)"); empty: memory_bytes.
  std::string memory_limit_text;
  bool in_process = false;  // ReadPolicy::in_process: run `read` here, without a child or limits
};

// What the reader, running in the child, may tell the caller while it works.
class ChildReport {
 public:
  virtual ~ChildReport() = default;
  virtual void progress(double fraction) = 0;  // 0..1
  virtual void warning(const std::string& text) = 0;
};

// The caller's side of ChildReport; either may be empty.
struct ReportCallbacks {
  std::function<void(double)> progress;
  std::function<void(const std::string&)> warning;
};

// Runs `read` in a forked child under `limits` and returns what it returned. The child's
// stdout and stderr go nowhere (readers print), it can write no data to a file (RLIMIT_FSIZE 0;
// it could still create, truncate or remove one), and it is killed
// past the time limit. An exception in the child comes back as an IoError with its message
// (the file's name is not repeated); a crash, a timeout, running out of the budget or an
// output over the limit are IoErrors naming `reader` ("assimp") and the limit. A callback
// may throw to cancel: the child is killed and the exception comes out here. `read` must
// not use threads that the child lacks (TBB's workers are not forked).
[[nodiscard]] std::string read_isolated(const std::filesystem::path& file, const std::string& reader,
                                        const IsolationLimits& limits,
                                        const std::function<std::string(ChildReport&)>& read,
                                        const ReportCallbacks& callbacks = {});

// The limits for reading `file` under `policy`. Its data may take the memory budget, or, with
// `per_file_byte` > 0, no more than that many times the file's size (at least 512 MiB) where
// that is smaller: the most an honest file of its size can need. The child gets this twice
// over (the data, and its copy on the way back) and 256 MiB for the reader itself, but no
// more than three quarters of the machine's memory unless the budget alone needs it; it may
// send back the budget; it has reading_seconds(the file's size).
[[nodiscard]] IsolationLimits isolation_limits(const std::filesystem::path& file, const ReadPolicy& policy,
                                               double per_file_byte = 0);
// The time a reader has for `bytes` of files: 30 s and a second more a MiB (a loop on a small
// hostile file stops soon, a large ASCII file at a few MB/s gets its time), an hour at most.
[[nodiscard]] double reading_seconds(double bytes);

// Whether read_isolated limits the child's address space (not under AddressSanitizer, whose
// shadow memory needs terabytes of it; the budgets before allocation still hold there).
[[nodiscard]] bool isolation_limits_memory();

}  // namespace cs::io
