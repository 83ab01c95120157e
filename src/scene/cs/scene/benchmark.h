#pragma once
// `cycleshade bench`'s work: the paper's timing scenarios (spec section 5) rendered on one
// backend in each shading mode, as records (io::BenchRecord; docs/benchmarks.md).
#include <string>
#include <vector>

#include <cs/io/bench_report.h>
#include <cs/render/renderer.h>

#include "cs/scene/reporter.h"
#include "cs/scene/scene_request.h"

namespace cs::scene {

struct BenchRequest {
  std::vector<std::string> scenarios{"quad", "car"};  // of benchmark_scenarios()
  // A model file to time (`bench --model FILE`), loaded as `render` loads it (its first view
  // fitted to the size; its options, e.g. --memory-budget, from `model_request`): the
  // scenario "model", recorded as "model:FILE's name". Timed after `scenarios`.
  std::string model;
  SceneRequest model_request;
  int width = 1400, height = 1100;
  int frames = 0;  // timed frames a row; 0: about two seconds' worth, at least 3
  int warmup = 2;  // untimed frames first
  long long big_triangles = 10'000'000;
  int volume_samples = 256;  // the iso and dvr scenarios' samples an axis
  // Recorded as given (io::BenchRecord::command_line); empty: this process's own
  // (/proc/self/cmdline, shell-quoted), "unknown" where that cannot be read.
  std::string command_line;
};

// floor (the quad's formulas in a minimal program: Renderer::floor_frame_seconds), quad,
// car, big, iso, dvr (and "model", given by BenchRequest::model).
[[nodiscard]] const std::vector<std::string>& benchmark_scenarios();

// One record a scenario and mode, in order; each row's line and what is being built go to
// `reporter` as status lines. Throws std::invalid_argument naming a bad value.
// Each frame is timed to its completion (Renderer::frame_seconds, on the scene kept uploaded
// for the scenario), so that records carry the fastest, median and slowest frame beside the
// mean; every record carries where and how it ran (commit, date, CPU, threads, build type,
// library versions, command line; see io::BenchRecord).
[[nodiscard]] std::vector<io::BenchRecord> run_benchmark(const BenchRequest& request, render::Renderer& renderer,
                                                         Reporter& reporter);

}  // namespace cs::scene
