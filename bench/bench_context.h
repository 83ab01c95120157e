#pragma once
// What a Google Benchmark program adds to its record's context, so that scripts/bench-report
// can name where and from what it ran: the commit it was built from (build_info.h, written by
// src/scene/build_info.cmake), the CPU's model name and the command line. Then its main:
//   int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "cs/scene/build_info.h"

namespace cs::bench {

inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      const std::size_t start = line.find_first_not_of(" \t", line.find(':') + 1);
      return start == std::string::npos ? "" : line.substr(start);
    }
  return "";
}

// Single-quoted where a word holds anything but [A-Za-z0-9_./=:,+-], so it can be pasted.
inline std::string command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    const std::string word = argv[i];
    const bool plain = !word.empty() && word.find_first_not_of(
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./=:,+-") == std::string::npos;
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (i ? " " : "") + (plain ? word : quoted + "'");
  }
  return line;
}

// benchmark_main's work, with the context above (taken before Initialize removes its flags).
inline int run(int argc, char** argv) {
  benchmark::AddCustomContext("commit", CS_GIT_COMMIT);
  if (const std::string cpu = cpu_model(); !cpu.empty()) benchmark::AddCustomContext("cpu", cpu);
  benchmark::AddCustomContext("command_line", command_line(argc, argv));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace cs::bench
