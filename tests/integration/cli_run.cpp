#include "integration/cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cs::test {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

CliResult run_cycleshade(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  static int counter = 0;
  const auto base = std::filesystem::path(CS_TEST_OUTPUT_DIR) /
                    ("cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::string cmd = "env";
  for (const auto& e : env) cmd += " " + quote(e);
  cmd += " " + quote(CS_CYCLESHADE_EXE);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " >" + quote(base.string() + ".out") + " 2>" + quote(base.string() + ".err") + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  std::filesystem::remove(base.string() + ".out");
  std::filesystem::remove(base.string() + ".err");
  return r;
}

void expect_one_line_error(const std::vector<std::string>& prefix, const std::vector<std::string>& args,
                           const std::vector<std::string>& suffix, const std::string& text, const std::string& output) {
  std::vector<std::string> all = prefix;
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), suffix.begin(), suffix.end());
  const CliResult e = run_cycleshade(all);
  SCOPED_TRACE(text + ": " + e.err);
  EXPECT_NE(e.exit_code, 0);
  EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1);
  EXPECT_NE(e.err.find(text), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(output));
}

}  // namespace cs::test
