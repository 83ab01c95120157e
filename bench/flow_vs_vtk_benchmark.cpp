// Streamlines on a 128^3 grid (the ABC flow sampled), 10,000 random seeds, forward to a
// length of 4 or the domain's edge, RK45: cycleshade's trace_all next to VTK's
// vtkStreamTracer on the same samples and seeds, in one run. Counters: lines/s and steps/s,
// and the accuracy of each against a reference traced by us at a tight tolerance: the mean
// distance of the end points of the lines that all three carry to the full length.
//   build/bench/flow_vs_vtk_benchmark --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamTracer.h>

#include <cs/flow/analytic_fields.h>
#include <cs/flow/integrate.h>
#include <cs/flow/seeding.h>
#include <tbb/global_control.h>

namespace {
using cs::flow::Vec3;

constexpr int kN = 128;
constexpr int kSeeds = 10'000;
constexpr double kLength = 4.0;

cs::flow::IntegrationOptions our_options(double tolerance) {
  cs::flow::IntegrationOptions o;
  o.integrator = cs::flow::Integrator::Rk45;
  o.direction = cs::flow::Direction::Forward;
  o.max_length = kLength;
  o.tolerance = tolerance;
  o.max_steps = 100000;
  return o;
}

struct Case {
  std::shared_ptr<cs::flow::GridField> grid;
  vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
  vtkSmartPointer<vtkPolyData> seed_points = vtkSmartPointer<vtkPolyData>::New();
  std::vector<Vec3> seeds;
  std::vector<Vec3> reference;  // end points; NaN where the reference stops short of kLength
};

const Case& the_case() {
  static const Case c = [] {
    Case k;
    const cs::flow::AbcFlow abc;
    const cs::geom::Bounds d = abc.domain();
    k.grid = std::make_shared<cs::flow::GridField>(cs::flow::GridField::sample(abc, d, {kN, kN, kN}));
    const Vec3 spacing = (d.hi - d.lo) / double(kN - 1);
    k.image->SetDimensions(kN, kN, kN);
    k.image->SetOrigin(d.lo.x, d.lo.y, d.lo.z);
    k.image->SetSpacing(spacing.x, spacing.y, spacing.z);
    vtkNew<vtkFloatArray> u;
    u->SetName("U");
    u->SetNumberOfComponents(3);
    u->SetNumberOfTuples(static_cast<vtkIdType>(kN) * kN * kN);
    vtkIdType i = 0;
    for (int z = 0; z < kN; ++z)
      for (int y = 0; y < kN; ++y)
        for (int x = 0; x < kN; ++x, ++i) {
          const Vec3 v = *k.grid->at(d.lo + Vec3(x, y, z) * spacing, 0);
          u->SetTuple3(i, v.x, v.y, v.z);
        }
    k.image->GetPointData()->SetVectors(u);
    k.seeds = cs::flow::random_in_box({d.lo + 0.1 * (d.hi - d.lo), d.hi - 0.1 * (d.hi - d.lo)}, kSeeds, 7);
    vtkNew<vtkPoints> pts;
    for (const Vec3& s : k.seeds) pts->InsertNextPoint(s.x, s.y, s.z);
    k.seed_points->SetPoints(pts);
    const auto lines = cs::flow::trace_all(*k.grid, k.seeds, our_options(1e-12 * 2 * d.radius()));
    for (const auto& l : lines)
      k.reference.push_back(l.forward_end == cs::flow::Termination::MaxLength ? l.points.back() : Vec3(NAN));
    return k;
  }();
  return c;
}

// Mean end-point error of lines that reached kLength, against the reference.
void accuracy(benchmark::State& state, const std::vector<Vec3>& ends) {
  const Case& c = the_case();
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < ends.size(); ++i)
    if (std::isfinite(ends[i].x) && std::isfinite(c.reference[i].x)) {
      sum += glm::length(ends[i] - c.reference[i]);
      ++n;
    }
  state.counters["mean_end_error"] = n > 0 ? sum / n : NAN;
  state.counters["compared_lines"] = n;
}

// Arg: threads (0: all). VTK's tracer runs on one thread, so one thread is the like-for-like row.
void BM_cycleshade_rk45(benchmark::State& state) {
  const Case& c = the_case();
  std::unique_ptr<tbb::global_control> limit;
  if (state.range(0) > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, state.range(0));
  const double tolerance = 1e-6 * 2 * c.grid->domain().radius();  // our default
  long long steps = 0;
  std::vector<Vec3> ends;
  for (auto _ : state) {
    const auto lines = cs::flow::trace_all(*c.grid, c.seeds, our_options(tolerance));
    steps = 0;
    ends.clear();
    for (const auto& l : lines) {
      steps += l.steps;
      ends.push_back(l.forward_end == cs::flow::Termination::MaxLength ? l.points.back() : Vec3(NAN));
    }
    benchmark::DoNotOptimize(lines.data());
  }
  state.counters["lines_per_s"] = benchmark::Counter(double(kSeeds), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_s"] = benchmark::Counter(double(steps), benchmark::Counter::kIsIterationInvariantRate);
  accuracy(state, ends);
}

// Arg: -log10 of VTK's MaximumError (6: 1e-6; tighter errors take it nearer the reference).
void BM_vtkStreamTracer_rk45(benchmark::State& state) {
  const Case& c = the_case();
  long long steps = 0;
  std::vector<Vec3> ends;
  for (auto _ : state) {
    vtkNew<vtkStreamTracer> t;
    t->SetInputData(c.image);
    t->SetSourceData(c.seed_points);
    t->SetIntegratorTypeToRungeKutta45();
    t->SetIntegrationDirectionToForward();
    t->SetIntegrationStepUnit(vtkStreamTracer::CELL_LENGTH_UNIT);
    t->SetInitialIntegrationStep(0.2);
    t->SetMinimumIntegrationStep(0.01);
    t->SetMaximumIntegrationStep(0.5);
    t->SetMaximumError(std::pow(10.0, -double(state.range(0))));
    t->SetMaximumNumberOfSteps(100000);
    t->SetMaximumPropagation(kLength);
    t->SetComputeVorticity(false);  // not asked of ours either
    t->Update();
    vtkPolyData* out = t->GetOutput();
    steps = out->GetNumberOfPoints() - out->GetNumberOfLines();
    // End points by seed: the SeedIds cell array says which seed each line came from.
    ends.assign(c.seeds.size(), Vec3(NAN));
    auto* seed_ids = out->GetCellData()->GetArray("SeedIds");
    auto* reason = out->GetCellData()->GetArray("ReasonForTermination");
    vtkCellArray* lines = out->GetLines();
    lines->InitTraversal();
    vtkIdType n;
    const vtkIdType* ids;
    for (vtkIdType cell = 0; lines->GetNextCell(n, ids); ++cell) {
      if (!seed_ids || !reason || n < 2) continue;
      if (static_cast<int>(reason->GetTuple1(cell)) != vtkStreamTracer::OUT_OF_LENGTH) continue;
      double p[3];
      out->GetPoint(ids[n - 1], p);
      ends[static_cast<std::size_t>(seed_ids->GetTuple1(cell))] = {p[0], p[1], p[2]};
    }
  }
  state.counters["lines_per_s"] = benchmark::Counter(double(kSeeds), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_s"] = benchmark::Counter(double(steps), benchmark::Counter::kIsIterationInvariantRate);
  accuracy(state, ends);
}

BENCHMARK(BM_cycleshade_rk45)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_vtkStreamTracer_rk45)->Arg(6)->Arg(9)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
