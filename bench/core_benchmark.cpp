// The per-sample cost of the shading model in core: mapping functions summed or looked up,
// and a whole shade() in each mode. Run: build/bench/core_benchmark.
#include <benchmark/benchmark.h>

#include "bench_context.h"

#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include <cs/core/presets.h>
#include <cs/core/shading_model.h>

namespace {

using namespace cs::core;

std::vector<SurfacePoint> random_points(std::size_t n) {
  std::mt19937 rng(1);
  std::normal_distribution<double> d;
  std::vector<SurfacePoint> points;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 normal = glm::normalize(Vec3{d(rng), d(rng), d(rng)});
    if (normal.z < 0) normal = -normal;
    points.push_back({normal, glm::normalize(Vec3{0.5, 0.7, 1.0}), Vec3{0, 0, 1}, Vec3{0, 1, 0}});
  }
  return points;
}

void shade(benchmark::State& state, const char* preset, Pattern pattern, Eval eval, bool all_terms) {
  ShadingParams p = *cs::core::preset(preset);
  p.pattern = pattern;
  const ShadingModel model(p, eval);
  const auto points = random_points(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.shade(points[i++ & 4095], {}, all_terms));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void evaluate_mapping(benchmark::State& state, bool lut) {
  const MappingFunction g = cs::core::preset("default")->cycle.g;
  const MappingTable1D table(g, recommended_samples(g));
  double alpha = 0;
  for (auto _ : state) {
    alpha = std::fmod(alpha + 0.001, kPi);
    benchmark::DoNotOptimize(lut ? table.lookup(alpha) : evaluate(g, alpha));
  }
}

BENCHMARK_CAPTURE(evaluate_mapping, direct, false);
BENCHMARK_CAPTURE(evaluate_mapping, lut, true);
BENCHMARK_CAPTURE(shade, phong, "phong", Pattern::None, Eval::Lut, false);
BENCHMARK_CAPTURE(shade, cycle_lut, "default", Pattern::Cycle, Eval::Lut, false);
BENCHMARK_CAPTURE(shade, cycle_direct, "default", Pattern::Cycle, Eval::Direct, false);
BENCHMARK_CAPTURE(shade, hatched_lut, "default", Pattern::Hatched, Eval::Lut, false);
BENCHMARK_CAPTURE(shade, all_terms_lut, "default", Pattern::Hatched, Eval::Lut, true);

}  // namespace

int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
