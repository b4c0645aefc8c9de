// Elastic moduli of one relaxed, jammed state by the four DEM strain probes of `probe --moduli`
// (amplitude --amplitude, 1e-6 by default; reference already relaxed) and by linear response on
// the same reference and contacts, timed in the same run; after the runs it prints the median
// wall-clock and CPU times and their ratios to linear response's, linear response's time by stage
// (LinearResponse::profile), and the four moduli of both with the contacts each probe opened and
// closed (docs/performance.md, "Linear-response moduli", gives the commands that make the
// paper-sized state). Beside them, on the same pinned Hessian and right-hand sides: CHOLMOD's
// factorisation with other fill-reducing orderings (BM_CholmodOrdering), and the iterative
// solvers measured against linear response's supernodal Cholesky, conjugate gradients with an
// incomplete-Cholesky, a 3x3 block-Jacobi and a Jacobi preconditioner (the last the solver linear
// response used before), and, where hypre is installed (Debian libhypre-dev, optional, not
// installed by scripts/setup.sh), an algebraic-multigrid (BoomerAMG) preconditioner.
//   OMP_NUM_THREADS=1 bench_moduli --state relaxed.h5 [--amplitude 1e-6] [benchmark options]
#include <benchmark/benchmark.h>
#include <cholmod.h>

#include <Eigen/IterativeLinearSolvers>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#ifdef ANISOGRAN_HAVE_HYPRE
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>
#endif

#include "core/state_io.hpp"
#include "probes/cholmod.hpp"
#include "probes/linear_response.hpp"
#include "probes/strain_probe.hpp"
#include "scene/scene_of_state.hpp"

namespace {

using namespace anisogran;

double amplitude = 1e-6;  // --amplitude; 1e-6 is probe --moduli's in the paper's workflow

struct Workload {
  Scene scene;
  std::unique_ptr<StrainProbe> probe;
  LinearResponse linear;                // the reference solution
  std::vector<double> radius;           // of the rigid network
  Eigen::SparseMatrix<double> hessian;  // of the rigid network, both triangles
  Eigen::MatrixXd affine_force;         // Xi, with its mean removed (exactly balanced)
  double volume = 0;
  ProbeModuli dem;                              // of the last DEM run
  std::vector<LinearResponseProfile> profiles;  // of every timed linear response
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
  for (auto _ : state) w.dem = probe_moduli(*w.probe, amplitude);
  std::int64_t steps = 0;
  for (const ProbeResult& p : w.dem.probes)
    steps += p.loading.strain_steps + p.loading.relaxation.steps;
  state.counters["steps"] = static_cast<double>(steps);
  std::int64_t changed = 0;
  for (const ProbeResult& p : w.dem.probes)
    changed += p.loading.response.contacts_opened + p.loading.response.contacts_closed;
  state.counters["contacts_changed"] = static_cast<double>(changed);
  state.counters["vs_linear"] = moduli_difference(w.dem.central, w.linear);
}

void BM_LinearResponse(benchmark::State& state) {
  Workload& w = workload();
  for (auto _ : state) {
    const LinearResponse r =
        linear_response(w.probe->reference(), w.probe->reference_contacts(), *w.scene.normal);
    w.profiles.push_back(r.profile);
  }
  state.counters["particles"] = static_cast<double>(w.linear.particles_kept);
  state.counters["contacts"] = static_cast<double>(w.linear.contacts_kept);
  state.counters["L_nonzeros"] = w.linear.profile.factor_nonzeros;
  state.counters["GFLOP"] = w.linear.profile.factor_flops * 1e-9;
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

// Supernodal Cholesky factorisation of the pinned Hessian with a chosen fill-reducing ordering,
// analysis and factorisation timed (no solve): range(0) is CHOLMOD's ordering (2 AMD, 3 METIS,
// 4 NESDIS) of the 3n-3 unknowns, or 10 + that ordering of the particles' graph (n-1 nodes),
// each particle's three unknowns then numbered together.
void BM_CholmodOrdering(benchmark::State& state) {
  const Workload& w = workload();
  const Eigen::Index free = w.hessian.rows() - 3;
  Eigen::SparseMatrix<double> lower =
      Eigen::SparseMatrix<double>(w.hessian.bottomRightCorner(free, free))
          .triangularView<Eigen::Lower>();
  lower.makeCompressed();
  cholmod_sparse matrix = cholmod_lower_view(lower, CHOLMOD_REAL);
  const int method = static_cast<int>(state.range(0));
  // The particles' graph: block (i, j) of H non-zero.
  std::vector<Eigen::Triplet<double>> pairs;
  for (Eigen::Index col = 0; col < lower.outerSize(); col += 3)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, col); it; ++it)
      pairs.emplace_back(static_cast<int>(it.row() / 3), static_cast<int>(col / 3), 1.0);
  Eigen::SparseMatrix<double> graph(free / 3, free / 3);
  graph.setFromTriplets(pairs.begin(), pairs.end());
  graph.makeCompressed();
  cholmod_sparse pattern = cholmod_lower_view(graph, CHOLMOD_PATTERN);
  double analysis = 0, factorization = 0, flops = 0, nonzeros = 0;
  for (auto _ : state) {
    Cholmod cholmod;
    cholmod_common& common = cholmod.common();
    cholmod_factor*& factor = cholmod.factor();
    const auto start = std::chrono::steady_clock::now();
    if (method < 10) {
      common.nmethods = 1;
      common.method[0].ordering = method;
      factor = cholmod_analyze(&matrix, &common);
    } else {
      std::vector<int> block(static_cast<std::size_t>(free / 3)),
          perm(static_cast<std::size_t>(free));
      if (method == 10 + CHOLMOD_AMD)
        cholmod_amd(&pattern, nullptr, 0, block.data(), &common);
      else if (method == 10 + CHOLMOD_METIS)
        cholmod_metis(&pattern, nullptr, 0, 1, block.data(), &common);
      else {
        std::vector<int> cparent(block.size()), cmember(block.size());
        cholmod_nested_dissection(&pattern, nullptr, 0, block.data(), cparent.data(),
                                  cmember.data(), &common);
      }
      for (std::size_t k = 0; k < block.size(); ++k)
        for (int a = 0; a < 3; ++a) perm[3 * k + static_cast<std::size_t>(a)] = 3 * block[k] + a;
      common.nmethods = 1;
      common.method[0].ordering = CHOLMOD_GIVEN;
      factor = cholmod_analyze_p(&matrix, perm.data(), nullptr, 0, &common);
    }
    const auto analysed = std::chrono::steady_clock::now();
    cholmod_factorize(&matrix, factor, &common);
    const auto factorized = std::chrono::steady_clock::now();
    analysis += std::chrono::duration<double>(analysed - start).count();
    factorization += std::chrono::duration<double>(factorized - analysed).count();
    flops = common.fl;
    nonzeros = common.lnz;
    if (common.status != CHOLMOD_OK) state.SkipWithError("CHOLMOD failed");
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["analysis_s"] = analysis / iterations;
  state.counters["factorize_s"] = factorization / iterations;
  state.counters["GFLOP"] = flops * 1e-9;
  state.counters["L_nonzeros"] = nonzeros;
}

// The inverses of the 3x3 diagonal blocks (one per particle) of a symmetric matrix, as a
// preconditioner of Eigen's ConjugateGradient.
class BlockJacobi {
 public:
  template <typename Matrix>
  BlockJacobi& analyzePattern(const Matrix&) {
    return *this;
  }
  template <typename Matrix>
  BlockJacobi& factorize(const Matrix& matrix) {
    const Eigen::Index blocks = matrix.rows() / 3;
    inverse_.assign(static_cast<std::size_t>(blocks), Mat3::Zero());
    std::vector<Mat3> diagonal(static_cast<std::size_t>(blocks), Mat3::Zero());
    for (Eigen::Index col = 0; col < matrix.outerSize(); ++col)
      for (typename Matrix::InnerIterator it(matrix, col); it; ++it)
        if (it.row() / 3 == col / 3)
          diagonal[static_cast<std::size_t>(col / 3)](it.row() % 3, col % 3) = it.value();
    for (std::size_t b = 0; b < diagonal.size(); ++b) inverse_[b] = diagonal[b].inverse();
    return *this;
  }
  template <typename Matrix>
  BlockJacobi& compute(const Matrix& matrix) {
    return factorize(matrix);
  }
  template <typename Rhs>
  Eigen::VectorXd solve(const Rhs& b) const {
    Eigen::VectorXd x(b.size());
    for (std::size_t k = 0; k < inverse_.size(); ++k) {
      const auto r = static_cast<Eigen::Index>(3 * k);
      x.segment<3>(r) = inverse_[k] * b.template segment<3>(r);
    }
    return x;
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }
  const std::vector<Mat3>& inverses() const { return inverse_; }

 private:
  std::vector<Mat3> inverse_;
};

void BM_BlockJacobiCG(benchmark::State& state) {
  const Workload& w = workload();
  const Eigen::Index free = w.hessian.rows() - 3;
  const Eigen::SparseMatrix<double> pinned = w.hessian.bottomRightCorner(free, free);
  using Solver = Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                          BlockJacobi>;
  solve_iteratively<Solver>(state, pinned, -w.affine_force.bottomRows(free));
}

// The same block-Jacobi conjugate gradients with the six modes in lockstep: one pass over the
// matrix per iteration serves all six (each non-zero read once for six products), rows of the six
// vectors stored together. Every mode iterates until all six reach the relative residual
// 10^-range(0).
void BM_LockstepBlockJacobiCG(benchmark::State& state) {
  const Workload& w = workload();
  const Eigen::Index free = w.hessian.rows() - 3;
  Eigen::SparseMatrix<double> pinned = w.hessian.bottomRightCorner(free, free);
  pinned.makeCompressed();
  using Block = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
  using Six = Eigen::Matrix<double, 1, 6>;
  const Block rhs = -w.affine_force.bottomRows(free);
  const double tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  const Six rhs_norm = rhs.colwise().norm();
  // H p: the matrix is symmetric, so its column j holds row j.
  const int* start = pinned.outerIndexPtr();
  const int* row = pinned.innerIndexPtr();
  const double* value = pinned.valuePtr();
  const auto product = [&](const Block& p, Block& q) {
    for (Eigen::Index j = 0; j < free; ++j) {
      Six sum = Six::Zero();
      for (int k = start[j]; k < start[j + 1]; ++k) sum += value[k] * p.row(row[k]);
      q.row(j) = sum;
    }
  };
  Block x(free, 6);
  std::int64_t iterations = 0;
  for (auto _ : state) {
    BlockJacobi preconditioner;
    preconditioner.compute(pinned);
    const std::vector<Mat3>& inverse = preconditioner.inverses();
    const auto precondition = [&](const Block& r, Block& z) {
      for (std::size_t b = 0; b < inverse.size(); ++b) {
        const auto at = static_cast<Eigen::Index>(3 * b);
        z.middleRows<3>(at) = inverse[b] * r.middleRows<3>(at);
      }
    };
    x.setZero();
    Block r = rhs, z(free, 6), p(free, 6), q(free, 6);
    precondition(r, z);
    p = z;
    Six rz = r.cwiseProduct(z).colwise().sum();
    iterations = 0;
    while (iterations < 10 * free) {
      ++iterations;
      product(p, q);
      const Six alpha = rz.cwiseQuotient(p.cwiseProduct(q).colwise().sum());
      x += p * alpha.asDiagonal();
      r -= q * alpha.asDiagonal();
      if ((r.colwise().norm().array() <= tolerance * rhs_norm.array()).all()) break;
      precondition(r, z);
      const Six rz_next = r.cwiseProduct(z).colwise().sum();
      p = z + p * rz_next.cwiseQuotient(rz).asDiagonal();
      rz = rz_next;
    }
  }
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(w.affine_force.rows(), 6);
  u.bottomRows(free) = x;
  state.counters["iterations"] = static_cast<double>(iterations);
  state.counters["vs_cholesky"] = moduli_difference(moduli_of_displacement(u), w.linear);
}

void BM_JacobiCG(benchmark::State& state) {
  const Workload& w = workload();
  using Solver = Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper>;
  solve_iteratively<Solver>(state, w.hessian, -w.affine_force);
}

#ifdef ANISOGRAN_HAVE_HYPRE
// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG (the systems form: each
// particle's three unknowns one node, HMIS coarsening, extended+i interpolation, symmetric l1
// Gauss-Seidel smoothing), on the pinned Hessian, to the relative residual 10^-range(0); the
// strength threshold is range(1) / 100. AMG setup and the six solves timed.
void BM_BoomerAmgCG(benchmark::State& state) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  const Workload& w = workload();
  const Eigen::Index free = w.hessian.rows() - 3;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> pinned =
      w.hessian.bottomRightCorner(free, free);
  const HYPRE_BigInt last = static_cast<HYPRE_BigInt>(free - 1);
  HYPRE_IJMatrix matrix;
  HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, last, 0, last, &matrix);
  HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR);
  HYPRE_IJMatrixInitialize(matrix);
  for (Eigen::Index r = 0; r < free; ++r) {
    HYPRE_Int count = pinned.outerIndexPtr()[r + 1] - pinned.outerIndexPtr()[r];
    HYPRE_BigInt row = static_cast<HYPRE_BigInt>(r);
    std::vector<HYPRE_BigInt> columns(pinned.innerIndexPtr() + pinned.outerIndexPtr()[r],
                                      pinned.innerIndexPtr() + pinned.outerIndexPtr()[r + 1]);
    HYPRE_IJMatrixSetValues(matrix, 1, &count, &row, columns.data(),
                            pinned.valuePtr() + pinned.outerIndexPtr()[r]);
  }
  HYPRE_IJMatrixAssemble(matrix);
  HYPRE_ParCSRMatrix parcsr;
  HYPRE_IJMatrixGetObject(matrix, reinterpret_cast<void**>(&parcsr));
  std::vector<HYPRE_BigInt> rows(static_cast<std::size_t>(free));
  for (Eigen::Index r = 0; r < free; ++r)
    rows[static_cast<std::size_t>(r)] = static_cast<HYPRE_BigInt>(r);
  const auto vector = [&](const double* values) {
    HYPRE_IJVector v;
    HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, last, &v);
    HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v);
    HYPRE_IJVectorSetValues(v, static_cast<HYPRE_Int>(free), rows.data(), values);
    HYPRE_IJVectorAssemble(v);
    return v;
  };
  const Eigen::MatrixXd rhs = -w.affine_force.bottomRows(free);
  const std::vector<double> zeros(static_cast<std::size_t>(free), 0.0);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(w.affine_force.rows(), 6);
  std::int64_t iterations = 0;
  for (auto _ : state) {
    HYPRE_Solver amg, pcg;
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetNumFunctions(amg, 3);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
    HYPRE_BoomerAMGSetRelaxType(amg, 8);  // symmetric l1 Gauss-Seidel
    HYPRE_BoomerAMGSetStrongThreshold(amg, static_cast<double>(state.range(1)) / 100.0);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &pcg);
    HYPRE_PCGSetTol(pcg, std::pow(10.0, -static_cast<double>(state.range(0))));
    HYPRE_PCGSetTwoNorm(pcg, 1);
    HYPRE_PCGSetMaxIter(pcg, 10000);
    HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
    iterations = 0;
    for (Eigen::Index m = 0; m < 6; ++m) {
      HYPRE_IJVector b = vector(rhs.col(m).data()), x = vector(zeros.data());
      HYPRE_ParVector bp, xp;
      HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&bp));
      HYPRE_IJVectorGetObject(x, reinterpret_cast<void**>(&xp));
      if (m == 0) HYPRE_ParCSRPCGSetup(pcg, parcsr, bp, xp);
      HYPRE_ParCSRPCGSolve(pcg, parcsr, bp, xp);
      HYPRE_Int done = 0;
      HYPRE_PCGGetNumIterations(pcg, &done);
      iterations = std::max<std::int64_t>(iterations, done);
      std::vector<double> solution(static_cast<std::size_t>(free));
      HYPRE_IJVectorGetValues(x, static_cast<HYPRE_Int>(free), rows.data(), solution.data());
      u.col(m).tail(free) = Eigen::Map<const Eigen::VectorXd>(solution.data(), free);
      HYPRE_IJVectorDestroy(b);
      HYPRE_IJVectorDestroy(x);
    }
    HYPRE_ParCSRPCGDestroy(pcg);
    HYPRE_BoomerAMGDestroy(amg);
  }
  HYPRE_IJMatrixDestroy(matrix);
  state.counters["iterations"] = static_cast<double>(iterations);
  state.counters["vs_cholesky"] = moduli_difference(moduli_of_displacement(u), w.linear);
}
#endif

BENCHMARK(BM_DemProbes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LinearResponse)->Unit(benchmark::kMillisecond)->UseRealTime();
// Argument: -log10 of the relative residual.
BENCHMARK(BM_IncompleteCholeskyCG)
    ->Arg(4)
    ->Arg(5)
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CholmodOrdering)
    ->Arg(CHOLMOD_AMD)
    ->Arg(CHOLMOD_METIS)
    ->Arg(CHOLMOD_NESDIS)
    ->Arg(10 + CHOLMOD_AMD)
    ->Arg(10 + CHOLMOD_METIS)
    ->Arg(10 + CHOLMOD_NESDIS)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_BlockJacobiCG)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LockstepBlockJacobiCG)->Arg(4)->Arg(6)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_JacobiCG)->Arg(12)->Unit(benchmark::kMillisecond)->UseRealTime();
#ifdef ANISOGRAN_HAVE_HYPRE
BENCHMARK(BM_BoomerAmgCG)
    ->ArgsProduct({{4, 6}, {25, 50, 80}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
#endif

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

// The console table, then the median wall-clock and CPU time of each benchmark and its ratio to
// linear response's (on a shared machine the CPU time is the steadier of the two).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration && !run.error_occurred) {
        const auto iterations = static_cast<double>(run.iterations);
        seconds_[run.benchmark_name()].push_back(run.real_accumulated_time / iterations);
        cpu_seconds_[run.benchmark_name()].push_back(run.cpu_accumulated_time / iterations);
      }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const std::string linear = "BM_LinearResponse/real_time";
    const bool has_linear = seconds_.count(linear) > 0;
    std::printf("%-38s %10s %10s %5s", "median over the repetitions", "wall [s]", "CPU [s]",
                "runs");
    if (has_linear) std::printf(" %12s %12s", "wall / LR", "CPU / LR");
    std::printf("\n");
    for (const auto& [name, times] : seconds_) {
      const double cpu = median(cpu_seconds_[name]);
      std::printf("%-38s %10.4f %10.4f %5zu", name.c_str(), median(times), cpu, times.size());
      if (has_linear)
        std::printf(" %12.2f %12.2f", median(times) / median(seconds_[linear]),
                    cpu / median(cpu_seconds_[linear]));
      std::printf("\n");
    }
    const Workload& w = workload();
    if (!w.profiles.empty()) {
      // Median of each stage over the timed linear responses.
      const auto stage = [&](double LinearResponseProfile::*field) {
        std::vector<double> v;
        for (const LinearResponseProfile& p : w.profiles) v.push_back(p.*field);
        return median(v);
      };
      const std::vector<std::pair<const char*, double LinearResponseProfile::*>> stages{
          {"rigid network", &LinearResponseProfile::network_s},
          {"contact forces, K, Xi", &LinearResponseProfile::contacts_s},
          {"assembly (lower triangle)", &LinearResponseProfile::assembly_s},
          {"symbolic analysis (ordering)", &LinearResponseProfile::analysis_s},
          {"numeric factorisation", &LinearResponseProfile::factorization_s},
          {"six solves", &LinearResponseProfile::solve_s},
          {"stress responses, moduli", &LinearResponseProfile::response_s}};
      double total = 0;
      for (const auto& [name, field] : stages) total += stage(field);
      std::printf("linear response by stage (median of %zu, wall clock):\n", w.profiles.size());
      for (const auto& [name, field] : stages)
        std::printf("  %-30s %9.4f s  %5.1f %%\n", name, stage(field),
                    100.0 * stage(field) / total);
      const LinearResponseProfile& p = w.linear.profile;
      std::printf(
          "  pinned Hessian: %.0f unknowns, %.4g non-zeros (lower); L: %.4g non-zeros, "
          "%.3g GFLOP\n",
          static_cast<double>(3 * w.linear.particles_kept - 3), p.matrix_nonzeros,
          p.factor_nonzeros, p.factor_flops * 1e-9);
    }
    if (w.dem.central.bulk_modulus != 0) {
      const ElasticModuli& d = w.dem.central;
      const ElasticModuli& l = w.linear.path_projected;
      const double b = l.bulk_modulus;
      std::printf("moduli        %14s %14s %12s\n", "DEM (central)", "linear resp.", "diff / B");
      const auto row = [&](const char* name, double dem, double lr) {
        std::printf("  %-11s %14.7g %14.7g %12.3g\n", name, dem, lr, (dem - lr) / b);
      };
      row("B", d.bulk_modulus, l.bulk_modulus);
      row("A1", d.first_anisotropy_modulus, l.first_anisotropy_modulus);
      row("A2", d.second_anisotropy_modulus, l.second_anisotropy_modulus);
      row("G^oct", d.octahedral_shear_modulus, l.octahedral_shear_modulus);
      for (const ProbeResult& p : w.dem.probes)
        std::printf("  probe %-10s %+g: %lld contacts opened, %lld closed\n",
                    to_string(p.mode).c_str(), p.applied_strain,
                    static_cast<long long>(p.loading.response.contacts_opened),
                    static_cast<long long>(p.loading.response.contacts_closed));
    }
    if (w.dem.central.bulk_modulus != 0)
      std::printf(
          "DEM (a = %g) vs linear response: largest moduli difference %.3g B, contacts %s\n",
          amplitude, moduli_difference(w.dem.central, w.linear),
          w.dem.contacts_changed() ? "changed" : "unchanged");
  }

 private:
  std::map<std::string, std::vector<double>> seconds_, cpu_seconds_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::string path;
  for (int a = 1; a + 1 < argc; ++a) {
    if (std::string(argv[a]) == "--state") path = argv[a + 1];
    if (std::string(argv[a]) == "--amplitude") amplitude = std::stod(argv[a + 1]);
  }
  if (path.empty()) {
    std::cerr << "usage: bench_moduli --state relaxed.h5 [--amplitude 1e-6] [benchmark options]\n";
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
