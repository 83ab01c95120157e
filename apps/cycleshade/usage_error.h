#pragma once
// A command-line error of any of our programs, as one line in the user's order:
// "PROGRAM: error: MESSAGE" and exit code 2 (docs/cli.md); --help prints as CLI11 prints it.
#include <string>

#include <CLI/App.hpp>

namespace cs::app {

[[nodiscard]] int report_parse_error(const CLI::App& app, const CLI::ParseError& e, const std::string& program);

}  // namespace cs::app
