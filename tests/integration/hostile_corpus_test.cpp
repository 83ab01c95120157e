// Every error case of the hostile corpus (tests/data/make-bad-inputs) through every entry
// point of the program that reads it: `render` (a model, or `render --field` a field),
// `continuity` (every model: a CAD part fails with its own message, any other model with
// one line too), `streamlines` (a field). Each must fail with an exit code (not a signal),
// in one line on stderr that names the file, write no output, leave the input as it was,
// finish in its time, and keep every process it starts within its memory limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "integration/cli_run.h"
#include "support/bad_input_corpus.h"
#include "support/temp_dir.h"

namespace cs::test {
namespace {
namespace fs = std::filesystem;

// The largest resident set of any process this test has waited for (the shells, cycleshade,
// and the reader children cycleshade forks and waits for), in bytes.
long long children_max_rss() {
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux gives KiB
}

// Why 1.5 GiB: assimp's reader child may take 2 x 512 MiB (the most a small mesh file may
// need, io::isolation_limits) + 256 MiB of address space beyond what it inherits (the
// program's own ~70 MiB), i.e. 1.3 GiB at most; the grid readers refuse a header before
// allocating what it claims, so nothing else comes near. The zip bomb (bomb.3mf, 700 MiB
// inflated) is the case that comes nearest: 716 MiB (measured).
constexpr long long kMaxRss = 3LL << 29;  // 1.5 GiB
// Under AddressSanitizer the reader child has no address-space limit (io::isolation_limits_memory)
// and the sanitizer's shadow memory adds to every process: the bound is not checked there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCheckRss = false;
#else
constexpr bool kCheckRss = true;
#endif

// Why 40 s: the reader child is killed after 30 s + 1 s per MiB of file (every file here is
// under 1 MiB); the slowest case (the zip bomb) takes about 5 s on 2 cores.
constexpr double kMaxSeconds = 40;

bool is_cad(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".step", ".stp", ".iges", ".igs", ".brep", ".brp"})
    if (ext == e) return true;
  return false;
}

// Runs cycleshade with `args` on one error case and checks everything the header promises.
// `output` is the file it would write (none: ""); `text` whether its message must hold TEXT.
void expect_clean_failure(const BadInput& c, const std::vector<std::string>& args, const fs::path& output, bool text) {
  const auto before = folder_mtimes(c.file);
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = run_cycleshade(args);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SCOPED_TRACE(args[0] + " " + c.file.string() + ": " + r.err);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128) << "killed by a signal";
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line on stderr";
  EXPECT_EQ(r.err.rfind("cycleshade: error: ", 0), 0u);
  EXPECT_NE(r.err.find(c.file.filename().string()), std::string::npos) << "the message must name the file";
  if (text) {
    EXPECT_NE(without_path(r.err, c.file).find(c.text), std::string::npos) << "expected: " << c.text;
  }
  if (!output.empty()) {
    EXPECT_FALSE(fs::exists(output)) << "an output was written";
  }
  EXPECT_EQ(r.out, "") << "nothing on stdout";
  EXPECT_TRUE(folder_mtimes(c.file) == before) << "the input, or a file beside it, was touched";
  EXPECT_LT(seconds, kMaxSeconds);
  if (kCheckRss) {
    EXPECT_LT(children_max_rss(), kMaxRss) << "a process took " << children_max_rss() / (1 << 20) << " MiB";
  }
  if (!output.empty()) fs::remove(output);
}

// The corpus's error cases given as models (field == false) or as fields.
std::vector<BadInput> error_cases(const fs::path& dir, bool field) {
  std::vector<BadInput> out;
  for (const BadInput& c : make_bad_inputs(dir))
    if (c.kind == "error" && c.field == field) out.push_back(c);
  return out;
}

TEST(HostileCorpus, RenderFailsInOneLine) {
  const fs::path dir = temp_dir();
  const fs::path out = dir / "out.png";
  int n = 0;
  for (const bool field : {false, true})
    for (const BadInput& c : error_cases(dir / "corpus", field)) {
      std::vector<std::string> args = {"render"};
      if (c.field) args.push_back("--field");
      args.insert(args.end(), {c.file.string(), "-o", out.string(), "--size", "24x24"});
      expect_clean_failure(c, args, out, true);
      ++n;
    }
  EXPECT_GE(n, 130);  // make-bad-inputs writes 138 error cases, 4 more from occt-misc
}

TEST(HostileCorpus, ContinuityFailsInOneLineForEveryModel) {
  const fs::path dir = temp_dir();
  int n = 0;
  for (const BadInput& c : error_cases(dir / "corpus", false)) {
    // A CAD part fails as render does; any other model is refused as not CAD, in one line.
    expect_clean_failure(c, {"continuity", c.file.string()}, "", is_cad(c.file));
    ++n;
  }
  EXPECT_GE(n, 100);
}

TEST(HostileCorpus, StreamlinesFailInOneLine) {
  const fs::path dir = temp_dir();
  const fs::path out = dir / "out.vtp";
  int n = 0;
  for (const BadInput& c : error_cases(dir / "corpus", true)) {
    expect_clean_failure(c, {"streamlines", c.file.string(), "-o", out.string()}, out, true);
    ++n;
  }
  EXPECT_GE(n, 20);
}

}  // namespace
}  // namespace cs::test
