// Every case of the hostile corpus (tests/data/make-bad-inputs) through every entry point of
// the program that reads it: `render` (a model, or `render --field` a field; every case),
// `continuity` (every CAD part, and one model of each other format: those are refused by
// format before they are read), `streamlines` (a field). Each error must fail with an exit
// code (not a signal), in one line on stderr that names the file, write no output, leave the
// input as it was, finish in its time, and keep every process it starts within its memory
// limit; each warning case renders, with the warning named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <cs/core/sanitizers.h>

#include "integration/cli_run.h"
#include "support/bad_input_corpus.h"
#include "support/require.h"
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
constexpr bool kCheckRss = !kAddressSanitizer;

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
  EXPECT_TRUE(std::none_of(r.err.begin(), r.err.end() - (r.err.empty() ? 0 : 1),
                           [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; }))
      << "a control character (a carriage return, a tab) in the line";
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
std::vector<BadInput> error_cases(const std::vector<BadInput>& corpus, bool field) {
  std::vector<BadInput> out;
  for (const BadInput& c : corpus)
    if (c.kind == "error" && c.field == field) out.push_back(c);
  return out;
}

// A warning case renders, and says the warning.
void expect_warning(const BadInput& c, const std::vector<std::string>& args, const fs::path& output) {
  const auto before = folder_mtimes(c.file);
  const CliResult r = run_cycleshade(args);
  SCOPED_TRACE(c.file.string() + ": " + r.err);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("cycleshade: warning: "), std::string::npos);
  EXPECT_NE(without_path(r.err, c.file).find(c.text), std::string::npos) << "expected: " << c.text;
  EXPECT_NE(r.err.find(c.file.filename().string()), std::string::npos) << "the message must name the file";
  EXPECT_TRUE(fs::exists(output));
  EXPECT_TRUE(folder_mtimes(c.file) == before) << "the input, or a file beside it, was touched";
  fs::remove(output);
}

TEST(HostileCorpus, RenderFailsInOneLineOrWarns) {
  const fs::path dir = temp_dir();
  const fs::path out = dir / "out.png";
  int cases = 0;
  for (const BadInput& c : make_bad_inputs(dir / "corpus")) {
    std::vector<std::string> args = {"render"};
    if (c.field) args.push_back("--field");
    args.insert(args.end(), {c.file.string(), "-o", out.string(), "--size", "24x24"});
    if (c.kind == "error") {
      expect_clean_failure(c, args, out, true);
    } else {
      EXPECT_EQ(c.kind, "warning");
      expect_warning(c, args, out);
    }
    ++cases;
  }
  // tests/data/make-bad-inputs writes 149 cases, and 5 more from occt-misc's parts.
  const bool occt_data = fs::is_directory("/usr/share/opencascade/data");
  EXPECT_EQ(cases, (occt_data ? 154 : 149) - kCasesLeftOut);
  if (!occt_data) CS_SKIP_OR_FAIL_IN_CI("occt-misc missing: 5 cases left out");
}

TEST(HostileCorpus, ContinuityFailsInOneLineForEachCadPartAndEachFormat) {
  const fs::path dir = temp_dir();
  int cad = 0, other = 0;
  std::set<std::string> other_formats;
  for (const BadInput& c : error_cases(make_bad_inputs(dir / "corpus"), false)) {
    // A CAD part fails as render does. Any other model is refused by its format before it
    // is read (the empty ones as empty), in one line: one file of each format (and each
    // empty one) shows it, the rest would repeat the same check.
    const std::string format = c.file.extension().string() + (fs::file_size(c.file) == 0 ? " empty" : "");
    if (!is_cad(c.file) && !other_formats.insert(format).second) continue;
    expect_clean_failure(c, {"continuity", c.file.string()}, "", is_cad(c.file));
    ++(is_cad(c.file) ? cad : other);
  }
  EXPECT_GE(cad, 9);     // make-bad-inputs writes 9 broken CAD parts, occt-misc gives 1 more
  EXPECT_GE(other, 25);  // 28 other formats, empty or not
}

TEST(HostileCorpus, StreamlinesFailInOneLine) {
  const fs::path dir = temp_dir();
  const fs::path out = dir / "out.vtp";
  int n = 0;
  for (const BadInput& c : error_cases(make_bad_inputs(dir / "corpus"), true)) {
    expect_clean_failure(c, {"streamlines", c.file.string(), "-o", out.string()}, out, true);
    ++n;
  }
  EXPECT_GE(n, 20);
}

}  // namespace
}  // namespace cs::test
