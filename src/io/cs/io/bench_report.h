#pragma once
// The records of `cycleshade bench`, written as a JSON list that scripts read
// (scripts/bench-report makes docs/benchmarks.md's tables from them).
#include <filesystem>
#include <string>
#include <vector>

namespace cs::io {

// One scenario in one mode. Records written before the provenance and the per-frame
// statistics were kept have only the fields down to peak_rss_mb; readers treat the others
// as not recorded.
struct BenchRecord {
  std::string scenario, mode, eval, backend, renderer;
  bool aa = false;
  int width = 0, height = 0;
  long long triangles = 0;
  int frames = 0;
  double ms_per_frame = 0, fps = 0, mpixel_per_s = 0, mtriangle_per_s = 0, peak_rss_mb = 0;  // ms_per_frame: the mean

  // The timed frames' own times (ms): the fastest, the median and the slowest.
  double ms_min = 0, ms_median = 0, ms_max = 0;
  // Where and how it ran, the same for every record of one run: the source's commit
  // (`git describe` at build time, "unknown" outside a checkout), the run's start (UTC,
  // ISO 8601), the CPU's model name, the worker threads of the cpu backend (TBB), the
  // build type, Embree's and TBB's versions and the command line.
  std::string commit, date, cpu;
  int threads = 0;
  std::string build_type, embree_version, tbb_version, command_line;
};

[[nodiscard]] std::string bench_json(const std::vector<BenchRecord>& records);
void write_bench_json(const std::filesystem::path& file, const std::vector<BenchRecord>& records);

}  // namespace cs::io
