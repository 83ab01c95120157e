// Streamlines on a 128^3 grid (the ABC flow sampled, rounded to float), random seeds,
// forward to a length of 4, RK45: cycleshade's trace_all next to VTK's vtkStreamTracer on
// the identical trilinear field and seeds, over a sweep of each one's accuracy settings, so
// that time can be compared against error (docs/benchmarks.md).
//
// Error: the distance of each line's end point (at length 4) from an independent reference
// (Boost.Odeint RKF78 at 1e-12 in arc length, bench/flow_reference.h) on the same field;
// median and 95th percentile over the lines the reference carries to length 4 without
// coming within a cell of the domain's edge (the same set for every row; `short_lines`
// counts those a row did not carry to the full length, which should be 0).
//   build/bench/flow_vs_vtk_benchmark --benchmark_out=docs/bench/flow-vs-vtk-2core.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include "bench_context.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStreamTracer.h>

#include <cs/flow/analytic_fields.h>
#include <cs/flow/integrate.h>
#include <cs/flow/seeding.h>

#include "flow_reference.h"

namespace {
using cs::flow::Vec3;

constexpr int kN = 128;
constexpr int kSeeds = 4'000;
constexpr double kLength = 4.0;

struct Case {
  std::shared_ptr<cs::flow::GridField> grid;
  vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
  vtkSmartPointer<vtkPolyData> seed_points = vtkSmartPointer<vtkPolyData>::New();
  std::vector<Vec3> seeds;
  std::vector<Vec3> reference;  // end points; NaN where a line is not compared
  double cell_diagonal = 0;     // VTK's CELL_LENGTH_UNIT on this grid
  double diagonal = 0;          // the domain's, D
};

// The ABC flow's samples rounded to float, for both: VTK's image holds floats, and our
// GridField (doubles) gets the same values, so both interpolate the identical field.
std::vector<Vec3> float_samples(const cs::flow::AbcFlow& abc, const cs::geom::Bounds& d, const Vec3& spacing) {
  std::vector<Vec3> values;
  values.reserve(static_cast<std::size_t>(kN) * kN * kN);
  for (int z = 0; z < kN; ++z)
    for (int y = 0; y < kN; ++y)
      for (int x = 0; x < kN; ++x) {
        const Vec3 v = *abc.at(d.lo + Vec3(x, y, z) * spacing, 0);
        values.emplace_back(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
      }
  return values;
}

vtkSmartPointer<vtkImageData> image_of(const std::vector<Vec3>& values, const cs::geom::Bounds& d, const Vec3& spacing) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(kN, kN, kN);
  image->SetOrigin(d.lo.x, d.lo.y, d.lo.z);
  image->SetSpacing(spacing.x, spacing.y, spacing.z);
  vtkNew<vtkFloatArray> u;
  u->SetName("U");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    u->SetTuple3(static_cast<vtkIdType>(i), values[i].x, values[i].y, values[i].z);  // exact: they are floats
  image->GetPointData()->SetVectors(u);
  return image;
}

const Case& the_case() {
  static const Case c = [] {
    Case k;
    const cs::flow::AbcFlow abc;
    const cs::geom::Bounds d = abc.domain();
    const Vec3 spacing = (d.hi - d.lo) / double(kN - 1);
    std::vector<Vec3> values = float_samples(abc, d, spacing);
    k.image = image_of(values, d, spacing);
    k.grid = std::make_shared<cs::flow::GridField>(d.lo, spacing, glm::ivec3(kN), std::move(values));
    k.cell_diagonal = glm::length(spacing);
    k.diagonal = 2 * d.radius();
    k.seeds = cs::flow::random_in_box({d.lo + 0.1 * (d.hi - d.lo), d.hi - 0.1 * (d.hi - d.lo)}, kSeeds, 7);
    vtkNew<vtkPoints> pts;
    for (const Vec3& s : k.seeds) pts->InsertNextPoint(s.x, s.y, s.z);
    k.seed_points->SetPoints(pts);
    k.reference.resize(k.seeds.size());
    for (std::size_t i = 0; i < k.seeds.size(); ++i)
      k.reference[i] = cs::bench::reference_end(*k.grid, k.seeds[i], kLength, spacing.x).value_or(Vec3(NAN));
    return k;
  }();
  return c;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

// End-point errors over the compared lines; `ends` is NaN where a line stopped short.
void report_accuracy(benchmark::State& state, const std::vector<Vec3>& ends) {
  const Case& c = the_case();
  std::vector<double> errors;
  int short_lines = 0;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    if (!std::isfinite(c.reference[i].x)) continue;
    if (std::isfinite(ends[i].x))
      errors.push_back(glm::length(ends[i] - c.reference[i]));
    else
      ++short_lines;
  }
  state.counters["median_end_error"] = quantile(errors, 0.5);
  state.counters["p95_end_error"] = quantile(errors, 0.95);
  state.counters["compared_lines"] = double(errors.size());
  state.counters["short_lines"] = short_lines;
}

void report_rates(benchmark::State& state, long long steps) {
  state.counters["lines_per_s"] = benchmark::Counter(double(kSeeds), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_s"] = benchmark::Counter(double(steps), benchmark::Counter::kIsIterationInvariantRate);
}

// Args: -log10 of the tolerance as a fraction of D; the longest segment in cell diagonals
// (0: our default D / 100, ~1.27 cells here); threads.
void BM_cycleshade_rk45(benchmark::State& state) {
  const Case& c = the_case();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(2)));
  cs::flow::IntegrationOptions o;
  o.integrator = cs::flow::Integrator::Rk45;
  o.direction = cs::flow::Direction::Forward;
  o.max_length = kLength;
  o.tolerance = std::pow(10.0, -double(state.range(0))) * c.diagonal;
  o.max_segment = double(state.range(1)) * c.cell_diagonal;
  o.max_steps = 100000;
  long long steps = 0;
  std::vector<Vec3> ends;
  for (auto _ : state) {
    const auto lines = cs::flow::trace_all(*c.grid, c.seeds, o);
    steps = 0;
    ends.clear();
    for (const auto& l : lines) {
      steps += l.steps;
      ends.push_back(l.forward_end == cs::flow::Termination::MaxLength ? l.points.back() : Vec3(NAN));
    }
    benchmark::DoNotOptimize(lines.data());
  }
  report_rates(state, steps);
  report_accuracy(state, ends);
}

// End points by seed of the lines VTK carried to the full length (NaN for the others).
std::vector<Vec3> vtk_ends(vtkPolyData* out, std::size_t seeds) {
  std::vector<Vec3> ends(seeds, Vec3(NAN));
  auto* seed_ids = out->GetCellData()->GetArray("SeedIds");
  auto* reason = out->GetCellData()->GetArray("ReasonForTermination");
  if (!seed_ids || !reason) return ends;
  vtkCellArray* lines = out->GetLines();
  lines->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  for (vtkIdType cell = 0; lines->GetNextCell(n, ids); ++cell) {
    if (n < 2 || static_cast<int>(reason->GetTuple1(cell)) != vtkStreamTracer::OUT_OF_LENGTH) continue;
    double p[3];
    out->GetPoint(ids[n - 1], p);
    ends[static_cast<std::size_t>(seed_ids->GetTuple1(cell))] = {p[0], p[1], p[2]};
  }
  return ends;
}

// Args: -log10 of VTK's MaximumError; its largest step in half cells (1: 0.5 cell, VTK's
// default); threads, on vtkSMPTools' STDThread backend (this VTK's default is Sequential),
// or 0: the Sequential backend (one thread, without STDThread's pool).
void BM_vtkStreamTracer_rk45(benchmark::State& state) {
  const Case& c = the_case();
  const int threads = static_cast<int>(state.range(2));
  const vtkSMPTools::Config smp(std::max(threads, 1), threads > 0 ? "STDThread" : "Sequential", false);
  const double max_step = 0.5 * double(state.range(1));
  long long steps = 0;
  std::vector<Vec3> ends;
  std::string backend;
  for (auto _ : state) {
    vtkNew<vtkStreamTracer> t;
    t->SetInputData(c.image);
    t->SetSourceData(c.seed_points);
    t->SetIntegratorTypeToRungeKutta45();
    t->SetIntegrationDirectionToForward();
    t->SetIntegrationStepUnit(vtkStreamTracer::CELL_LENGTH_UNIT);
    t->SetInitialIntegrationStep(std::min(0.2, max_step));
    t->SetMinimumIntegrationStep(0.01);
    t->SetMaximumIntegrationStep(max_step);
    t->SetMaximumError(std::pow(10.0, -double(state.range(0))));
    t->SetMaximumNumberOfSteps(100000);
    t->SetMaximumPropagation(kLength);
    t->SetComputeVorticity(false);  // not asked of ours either
    vtkSMPTools::LocalScope(smp, [&] {
      backend = vtkSMPTools::GetBackend();
      t->Update();
    });
    vtkPolyData* out = t->GetOutput();
    steps = out->GetNumberOfPoints() - out->GetNumberOfLines();
    ends = vtk_ends(out, c.seeds.size());
  }
  state.SetLabel(backend);  // that the backend took effect
  report_rates(state, steps);
  report_accuracy(state, ends);
}

void our_sweep(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int segment : {0, 1, 2, 4})
      for (int tolerance = 4; tolerance <= 11; ++tolerance) b->Args({tolerance, segment, threads});
}

void vtk_sweep(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2})
    for (int half_cells : {1, 2, 4})
      for (int error = 3; error <= 9; ++error) b->Args({error, half_cells, threads});
  for (int error = 3; error <= 9; ++error) b->Args({error, 1, 0});
}

BENCHMARK(BM_cycleshade_rk45)
    ->Apply(our_sweep)
    ->ArgNames({"tol_exp", "seg_cells", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_vtkStreamTracer_rk45)
    ->Apply(vtk_sweep)
    ->ArgNames({"err_exp", "max_step_half_cells", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) { return cs::bench::run(argc, argv); }
