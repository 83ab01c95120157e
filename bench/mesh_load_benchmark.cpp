// Loading a big binary STL, and the memory it takes: a plain assimp import of the file,
// cycleshade's import (io::import_meshes: the streaming binary STL reader, welding, smooth
// normals with creases), and `cycleshade render FILE` on each backend (the scene loader and
// one 800x600 frame). Each counter max_rss_MiB is the process's peak, so run each benchmark
// in its own process (--benchmark_filter); scripts/bench-records does:
//   CS_BENCH_STL=/tmp/big.stl CS_BENCH_TRIANGLES=10000000 build/bench/mesh_load_benchmark
//       --benchmark_filter=cycleshade_import
// The file is written first if it does not exist (a finely tessellated torus: a welded,
// closed mesh like a scanned or exported part).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cs/io/mesh_import.h>
#include <cs/render/renderer.h>
#include <cs/scene/scene_request.h>

#include "bench_context.h"

namespace {
namespace fs = std::filesystem;

fs::path stl_path() {
  const char* p = std::getenv("CS_BENCH_STL");
  return p ? fs::path(p) : fs::temp_directory_path() / "cycleshade-bench.stl";
}

long long wanted_triangles() {
  const char* n = std::getenv("CS_BENCH_TRIANGLES");
  return n ? std::atoll(n) : 1'000'000;
}

// A torus of `triangles` (rounded to 2 rows x cols) as binary STL.
void write_torus_stl(const fs::path& file, long long triangles) {
  const int rows = static_cast<int>(std::sqrt(static_cast<double>(triangles) / 2 / 4));  // cols = 4 rows
  const int cols = 4 * rows;
  const auto point = [&](int i, int j, float out[3]) {
    const double u = 2 * std::numbers::pi * (i % cols) / cols, v = 2 * std::numbers::pi * (j % rows) / rows;
    out[0] = static_cast<float>((3 + std::cos(v)) * std::cos(u));
    out[1] = static_cast<float>((3 + std::cos(v)) * std::sin(u));
    out[2] = static_cast<float>(std::sin(v));
  };
  std::ofstream out(file, std::ios::binary);
  char header[80] = "cycleshade benchmark torus";
  out.write(header, 80);
  const std::uint32_t count = static_cast<std::uint32_t>(2LL * rows * cols);
  out.write(reinterpret_cast<const char*>(&count), 4);
  const auto facet = [&](const float* a, const float* b, const float* c) {
    const float zero[3] = {0, 0, 0};  // readers recompute normals
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(zero), 12);
    out.write(reinterpret_cast<const char*>(a), 12);
    out.write(reinterpret_cast<const char*>(b), 12);
    out.write(reinterpret_cast<const char*>(c), 12);
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  };
  for (int i = 0; i < cols; ++i)
    for (int j = 0; j < rows; ++j) {
      float p00[3], p10[3], p01[3], p11[3];
      point(i, j, p00);
      point(i + 1, j, p10);
      point(i, j + 1, p01);
      point(i + 1, j + 1, p11);
      facet(p00, p10, p11);
      facet(p00, p11, p01);
    }
}

const fs::path& bench_file() {
  static const fs::path file = [] {
    const fs::path f = stl_path();
    if (!fs::exists(f)) write_torus_stl(f, wanted_triangles());
    return f;
  }();
  return file;
}

double max_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

// The process before it reads anything (its libraries): what every other row includes.
void process_baseline(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(max_rss_mib());
  state.counters["max_rss_MiB"] = max_rss_mib();
}

// The peak RSS, and what it comes to a triangle (process_baseline's included).
void count_memory(benchmark::State& state, double triangles) {
  state.counters["triangles"] = triangles;
  state.counters["max_rss_MiB"] = max_rss_mib();
  state.counters["peak_rss_bytes_per_triangle"] = max_rss_mib() * 1024 * 1024 / triangles;
}

void assimp_plain(benchmark::State& state) {
  const fs::path& f = bench_file();
  double triangles = 0;
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(f.string(), 0);  // no post-processing at all
    if (!scene) {
      state.SkipWithError(importer.GetErrorString());
      return;
    }
    triangles = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) triangles += scene->mMeshes[m]->mNumFaces;
    benchmark::DoNotOptimize(scene);
  }
  count_memory(state, triangles);
}

void cycleshade_import(benchmark::State& state) {
  const fs::path& f = bench_file();
  double triangles = 0, bytes = 0;
  for (auto _ : state) {
    const auto meshes = cs::io::import_meshes(f);
    triangles = bytes = 0;
    for (const auto& m : meshes) {
      triangles += static_cast<double>(m.triangle_count());
      bytes += static_cast<double>(m.positions.capacity() * sizeof(m.positions[0]) +
                                   m.normals.capacity() * sizeof(m.normals[0]) +
                                   m.indices.capacity() * sizeof(m.indices[0]));
    }
    benchmark::DoNotOptimize(meshes);
  }
  count_memory(state, triangles);
  state.counters["mesh_bytes_per_triangle"] = bytes / triangles;
}

// `cycleshade render FILE --backend B --size 800x600`: the scene loader, then one frame.
void cycleshade_render(benchmark::State& state, const std::string& backend) {
  const fs::path& f = bench_file();
  std::unique_ptr<cs::render::Renderer> renderer = cs::render::make_renderer(backend);
  double triangles = 0;
  for (auto _ : state) {
    cs::scene::SceneRequest request;
    request.model = f.string();
    const cs::geom::Scene scene = cs::scene::load_scene(request);
    triangles = 0;
    for (const auto& m : scene.meshes) triangles += static_cast<double>(m.triangle_count());
    benchmark::DoNotOptimize(renderer->render(scene, cs::scene::render_settings(request, scene)));
  }
  count_memory(state, triangles);
}

BENCHMARK(process_baseline)->Iterations(1);
BENCHMARK(assimp_plain)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(cycleshade_import)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(cycleshade_render, cpu, std::string("cpu"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(cycleshade_render, gl, std::string("gl"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
