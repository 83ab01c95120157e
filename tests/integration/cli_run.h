#pragma once
// Running the cycleshade program from a test.
#include <string>
#include <vector>

namespace cs::test {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs the built cycleshade with `args` (no shell quoting needed for plain words), with
// the environment variables `env` ("NAME=value") set for it.
CliResult run_cycleshade(const std::vector<std::string>& args, const std::vector<std::string>& env = {});

// Runs `prefix` + `args` + `suffix` and checks (gtest) that it failed with one line that
// contains `text`, and that `output` was not written.
void expect_one_line_error(const std::vector<std::string>& prefix, const std::vector<std::string>& args,
                           const std::vector<std::string>& suffix, const std::string& text, const std::string& output);

}  // namespace cs::test
