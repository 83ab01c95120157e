#pragma once
#include <CLI/App.hpp>

namespace cs::app {

// `cycleshade bench`: the paper's timing scenarios on a backend, as a table and JSON.
void add_bench_command(CLI::App& parent);

}  // namespace cs::app
