// What reading a mesh in a child process costs (io::read_isolated: fork, the reader under
// limits, the arrays back through a pipe): cycleshade's import of the same binary PLY with
// the reader isolated (as always) and in this process (ReadPolicy::in_process), for a small
// part and for 10 million triangles. The binary STL reader is our own and runs in process,
// so a 10M-triangle STL pays nothing; the PLY goes through assimp. scripts/bench-records:
//   build/bench/isolation_benchmark --benchmark_out=docs/bench/isolation-2core.json
// The files are written first if they do not exist (a welded torus, as mesh_load_benchmark's).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <cs/io/isolated_read.h>
#include <cs/io/mesh_import.h>

#include "bench_context.h"

namespace {
namespace fs = std::filesystem;

// A torus of about `triangles` triangles as a welded binary PLY (rows x 4 rows quads).
void write_torus_ply(const fs::path& file, long long triangles) {
  const int rows = std::max(3, static_cast<int>(std::sqrt(static_cast<double>(triangles) / 8)));
  const int cols = 4 * rows;
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << rows * cols
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << 2LL * rows * cols
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < cols; ++i)
    for (int j = 0; j < rows; ++j) {
      const double u = 2 * std::numbers::pi * i / cols, v = 2 * std::numbers::pi * j / rows;
      const float p[3] = {static_cast<float>((3 + std::cos(v)) * std::cos(u)),
                          static_cast<float>((3 + std::cos(v)) * std::sin(u)), static_cast<float>(std::sin(v))};
      out.write(reinterpret_cast<const char*>(p), sizeof p);
    }
  const auto at = [&](int i, int j) { return static_cast<std::int32_t>((i % cols) * rows + (j % rows)); };
  for (int i = 0; i < cols; ++i)
    for (int j = 0; j < rows; ++j) {
      const std::uint8_t three = 3;
      for (const auto& f : {std::vector<std::int32_t>{at(i, j), at(i + 1, j), at(i + 1, j + 1)},
                            std::vector<std::int32_t>{at(i, j), at(i + 1, j + 1), at(i, j + 1)}}) {
        out.write(reinterpret_cast<const char*>(&three), 1);
        out.write(reinterpret_cast<const char*>(f.data()), 12);
      }
    }
}

const fs::path& ply(long long triangles) {
  static std::map<long long, fs::path> files;
  auto& f = files[triangles];
  if (f.empty()) {
    f = fs::temp_directory_path() / ("cycleshade-bench-" + std::to_string(triangles) + ".ply");
    if (!fs::exists(f)) write_torus_ply(f, triangles);
  }
  return f;
}

void import_ply(benchmark::State& state, bool in_process) {
  const fs::path& file = ply(state.range(0));
  cs::io::MeshImportOptions options;
  options.policy.in_process = in_process;
  double triangles = 0;
  for (auto _ : state) {
    const auto meshes = cs::io::import_meshes(file, options);
    triangles = 0;
    for (const auto& m : meshes) triangles += static_cast<double>(m.triangle_count());
    benchmark::DoNotOptimize(meshes);
  }
  state.counters["triangles"] = triangles;
  state.counters["file_MiB"] = static_cast<double>(fs::file_size(file)) / (1 << 20);
}

// The fixed cost alone: a child that reads nothing and sends back nothing.
void empty_child(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(cs::io::read_isolated("nothing", "none", {}, [](cs::io::ChildReport&) { return std::string(); }));
}

void isolated(benchmark::State& state) { import_ply(state, false); }
void in_process(benchmark::State& state) { import_ply(state, true); }

}  // namespace

BENCHMARK(empty_child)->Unit(benchmark::kMillisecond)->MinTime(2);
// The small part first, many times; the big one three times each way, alternating.
BENCHMARK(isolated)->Arg(2000)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(in_process)->Arg(2000)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(isolated)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK(in_process)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
