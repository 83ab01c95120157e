#pragma once
// The records of `cycleshade bench`, written as a JSON list that scripts read.
#include <filesystem>
#include <string>
#include <vector>

namespace cs::io {

struct BenchRecord {
  std::string scenario, mode, eval, backend, renderer;
  bool aa = false;
  int width = 0, height = 0;
  long long triangles = 0;
  int frames = 0;
  double ms_per_frame = 0, fps = 0, mpixel_per_s = 0, mtriangle_per_s = 0, peak_rss_mb = 0;
};

[[nodiscard]] std::string bench_json(const std::vector<BenchRecord>& records);
void write_bench_json(const std::filesystem::path& file, const std::vector<BenchRecord>& records);

}  // namespace cs::io
