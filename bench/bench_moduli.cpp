// Elastic moduli of one relaxed, jammed state by the four DEM strain probes of `probe --moduli`
// (amplitude 1e-6, reference already relaxed) and by linear response on the same reference and
// contacts, timed in the same run; after the runs it prints the median times, their ratio and the
// largest difference of the four moduli (docs/performance.md, "Linear-response moduli", gives the
// commands that make the paper-sized state). Beside them, the iterative solvers measured against
// linear response's supernodal Cholesky, on the same pinned Hessian and right-hand sides:
// conjugate gradients with an incomplete-Cholesky preconditioner, and with Jacobi (the solver
// linear response used before).
//   OMP_NUM_THREADS=1 bench_moduli --state relaxed.h5 [--benchmark_repetitions=3 ...]
#include <benchmark/benchmark.h>

#include <Eigen/IterativeLinearSolvers>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/state_io.hpp"
#include "probes/linear_response.hpp"
#include "probes/strain_probe.hpp"
#include "scene/scene_of_state.hpp"

namespace {

using namespace anisogran;

constexpr double kAmplitude = 1e-6;  // probe --moduli's amplitude in the paper's workflow

struct Workload {
  Scene scene;
  std::unique_ptr<StrainProbe> probe;
  LinearResponse linear;                // the reference solution
  std::vector<double> radius;           // of the rigid network
  Eigen::SparseMatrix<double> hessian;  // of the rigid network, both triangles
  Eigen::MatrixXd affine_force;         // Xi, with its mean removed (exactly balanced)
  double volume = 0;
  ProbeModuli dem;  // of the last DEM run
};

Workload& workload() {
  static Workload w;
  return w;
}

// The largest difference of the four relaxed moduli from those of the reference, over its B.
double moduli_difference(const ElasticModuli& m, const LinearResponse& reference) {
  const ElasticModuli& r = reference.path_projected;
  return std::max({std::abs(m.bulk_modulus - r.bulk_modulus),
                   std::abs(m.first_anisotropy_modulus - r.first_anisotropy_modulus),
                   std::abs(m.second_anisotropy_modulus - r.second_anisotropy_modulus),
                   std::abs(m.octahedral_shear_modulus - r.octahedral_shear_modulus)}) /
         r.bulk_modulus;
}

// The path-projected moduli of non-affine displacements u (H u = -Xi): the relaxed tangent is
// the affine one less Xi^T H^+ Xi / V (docs/linear_response.md, "Stress response").
ElasticModuli moduli_of_displacement(const Eigen::MatrixXd& u) {
  const Workload& w = workload();
  const Mat6 softening = -w.affine_force.transpose() * u / w.volume;
  return path_projected_moduli(w.linear.affine_stiffness - softening, w.linear.stiffness_scale);
}

void BM_DemProbes(benchmark::State& state) {
  Workload& w = workload();
  for (auto _ : state) w.dem = probe_moduli(*w.probe, kAmplitude);
  std::int64_t steps = 0;
  for (const ProbeResult& p : w.dem.probes)
    steps += p.loading.strain_steps + p.loading.relaxation.steps;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["contacts_changed"] = w.dem.contacts_changed() ? 1 : 0;
  state.counters["vs_linear"] = moduli_difference(w.dem.central, w.linear);
}

void BM_LinearResponse(benchmark::State& state) {
  Workload& w = workload();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        linear_response(w.probe->reference(), w.probe->reference_contacts(), *w.scene.normal));
  state.counters["particles"] = static_cast<double>(w.linear.particles_kept);
  state.counters["contacts"] = static_cast<double>(w.linear.contacts_kept);
}

// Conjugate gradients (Solver) on the six modes to the relative residual 10^-range(0), from
// u = 0, preconditioner included; Hessian and right sides as linear response's (their assembly
// is not timed). Rows of u above those of rhs stay 0 (the pinned particle).
template <typename Solver>
void solve_iteratively(benchmark::State& state, const Eigen::SparseMatrix<double>& matrix,
                       const Eigen::MatrixXd& rhs) {
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(workload().affine_force.rows(), 6);
  std::int64_t iterations = 0;
  for (auto _ : state) {
    Solver solver;
    solver.setTolerance(std::pow(10.0, -static_cast<double>(state.range(0))));
    solver.compute(matrix);
    for (Eigen::Index m = 0; m < 6; ++m) {
      u.col(m).tail(rhs.rows()) = solver.solve(rhs.col(m));
      iterations = std::max<std::int64_t>(iterations, solver.iterations());
    }
  }
  state.counters["iterations"] = static_cast<double>(iterations);
  state.counters["vs_cholesky"] = moduli_difference(moduli_of_displacement(u), workload().linear);
}

void BM_IncompleteCholeskyCG(benchmark::State& state) {
  const Workload& w = workload();
  const Eigen::Index free = w.hessian.rows() - 3;  // particle 0 pinned: positive definite
  const Eigen::SparseMatrix<double> pinned = w.hessian.bottomRightCorner(free, free);
  using Solver = Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                          Eigen::IncompleteCholesky<double>>;
  solve_iteratively<Solver>(state, pinned, -w.affine_force.bottomRows(free));
}

void BM_JacobiCG(benchmark::State& state) {
  const Workload& w = workload();
  using Solver = Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper>;
  solve_iteratively<Solver>(state, w.hessian, -w.affine_force);
}

BENCHMARK(BM_DemProbes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LinearResponse)->Unit(benchmark::kMillisecond)->UseRealTime();
// Argument: -log10 of the relative residual.
BENCHMARK(BM_IncompleteCholeskyCG)
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_JacobiCG)->Arg(12)->Unit(benchmark::kMillisecond)->UseRealTime();

// The console table, then the median time of each benchmark and its ratio to linear response's.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration && !run.error_occurred)
        seconds_[run.benchmark_name()].push_back(run.real_accumulated_time /
                                                 static_cast<double>(run.iterations));
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t h = v.size() / 2;
      return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
    };
    const auto linear = seconds_.find("BM_LinearResponse/real_time");
    for (const auto& [name, times] : seconds_) {
      std::printf("%-36s median %9.4f s over %zu", name.c_str(), median(times), times.size());
      if (linear != seconds_.end())
        std::printf("   %8.2f x linear response", median(times) / median(linear->second));
      std::printf("\n");
    }
    const Workload& w = workload();
    if (w.dem.central.bulk_modulus != 0)
      std::printf(
          "DEM (a = %g) vs linear response: largest moduli difference %.3g B, contacts %s\n",
          kAmplitude, moduli_difference(w.dem.central, w.linear),
          w.dem.contacts_changed() ? "changed" : "unchanged");
  }

 private:
  std::map<std::string, std::vector<double>> seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::string path;
  for (int a = 1; a + 1 < argc; ++a)
    if (std::string(argv[a]) == "--state") path = argv[a + 1];
  if (path.empty()) {
    std::cerr << "usage: bench_moduli --state relaxed.h5 [benchmark options]\n";
    return 2;
  }
  try {
    Workload& w = workload();
    const PackingState state = read_state(path);
    w.scene = scene_of_state("", state, path);
    w.probe = std::make_unique<StrainProbe>(state, w.scene);  // relaxes the reference (not timed)
    const PackingState& reference = w.probe->reference();
    w.linear = linear_response(reference, w.probe->reference_contacts(), *w.scene.normal);
    const RigidNetwork network =
        rigid_network(reference.particles.size(), w.probe->reference_contacts());
    for (const std::int32_t p : network.particles)
      w.radius.push_back(reference.particles.radius[static_cast<std::size_t>(p)]);
    w.hessian = stiffness_matrix(w.radius, network.contacts, *w.scene.normal);
    w.affine_force = affine_forces(w.radius, network.contacts, *w.scene.normal);
    for (Eigen::Index m = 0; m < 6; ++m) {
      auto components = w.affine_force.col(m).reshaped(3, w.affine_force.rows() / 3);
      components.colwise() -= components.rowwise().mean();
    }
    w.volume = reference.box.volume();
  } catch (const std::exception& e) {
    std::cerr << "bench_moduli: " << path << ": " << e.what() << "\n";
    return 1;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
