// The mesh curvature estimator (jet fits, geom/mesh_curvature.h) on tori of 10k, 100k and
// 1M triangles: its time, and its error against the closed form as counters (median and
// 95th percentile of max(|k1 - k1*|, |k2 - k2*|) r, relative to the largest curvature
// 1/r). docs/benchmarks.md quotes a run:
//   mesh_curvature_benchmark --benchmark_out=docs/bench/mesh-curvature-2core.json
#include <benchmark/benchmark.h>

#include "bench_context.h"

#include <algorithm>
#include <cmath>

#include <cs/geom/mesh_curvature.h>
#include <cs/geom/torus.h>

namespace {

using namespace cs;

void BM_TorusJetFit(benchmark::State& state) {
  const auto triangles = static_cast<double>(state.range(0));
  // Square cells: the tube's circumference is 0.4 of the ring's.
  const int rings = static_cast<int>(std::lround(std::sqrt(triangles / 0.8)));
  const int sides = static_cast<int>(std::lround(0.4 * rings));
  const geom::TriangleMesh mesh = geom::tessellate_torus(1.0, 0.4, rings, sides);
  std::vector<core::CurvatureTensor> tensors;
  for (auto _ : state) {
    tensors = geom::estimate_vertex_curvature(mesh);
    benchmark::DoNotOptimize(tensors.data());
  }
  const geom::Torus torus(1.0, 0.4);
  std::vector<double> err;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto est = core::curvature_from_tensor(tensors[v], geom::Vec3(mesh.normals[v]));
    const auto exact = torus.curvature(geom::Vec3(mesh.positions[v]));
    if (est) err.push_back(std::max(std::abs(est->k1 - exact->k1), std::abs(est->k2 - exact->k2)) * 0.4);
  }
  std::sort(err.begin(), err.end());
  state.counters["triangles"] = static_cast<double>(mesh.triangle_count());
  state.counters["error_median"] = err[err.size() / 2];
  state.counters["error_p95"] = err[err.size() * 95 / 100];
  state.counters["no_estimate"] = static_cast<double>(mesh.positions.size() - err.size());
}
BENCHMARK(BM_TorusJetFit)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
