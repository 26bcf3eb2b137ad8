// FE solver speed: assembly + factorisation + solve of 3D lattice frames of about 5,000 and
// 50,000 DOF, and re-solves after changing 1 and 20 contact springs, by CHOLMOD rank
// update/downdate against numeric refactorisation.
//   build/bin/fea_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <Eigen/Sparse>

#include "fea/assembly.hpp"
#include "fea/cholmod_factor.hpp"
#include "fea/dof_map.hpp"
#include "fea/static_solver.hpp"

namespace {

using namespace ringtwist::fea;

// nx x ny x nz lattice of steel tubes 0.1 m apart; bottom layer clamped; every top node
// carries a compression-only spring against a plate just above, and the top is pushed up.
Model lattice(int nx, int ny, int nz) {
  Model m;
  const double h = 0.1;
  auto id = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.add_node({h * i, h * j, h * k});
  SectionProperties s{3e-4, 4e-8, 4e-8, 8e-8, 1.5e-4, 1.5e-4};
  const Material steel{2.1e11, 0.3, 7850.0};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (i + 1 < nx) m.add_beam(id(i, j, k), id(i + 1, j, k), s, steel, {0, 0, 1});
        if (j + 1 < ny) m.add_beam(id(i, j, k), id(i, j + 1, k), s, steel, {0, 0, 1});
        if (k + 1 < nz) m.add_beam(id(i, j, k), id(i, j, k + 1), s, steel, {1, 0, 0});
      }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.clamp(id(i, j, 0));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Spring sp;
      sp.node = id(i, j, nz - 1);
      sp.direction = {0, 0, 1};
      sp.stiffness_N_per_m = 1e8;
      sp.kind = SpringKind::CompressionOnly;
      m.add_spring(sp);
      m.add_load(sp.node, {0, 0, 100.0 * (1 + i + j)});
    }
  return m;
}

// {5k, 50k} DOF lattices.
Model lattice_for(int size) {
  return size == 0 ? lattice(9, 9, 10) : lattice(20, 20, 21);
}

void BM_AssembleFactorSolve(benchmark::State& st) {
  const Model m = lattice_for(static_cast<int>(st.range(0)));
  ContactOptions o;
  o.factor_kind = st.range(1) ? CholmodFactor::Kind::Auto : CholmodFactor::Kind::Simplicial;
  std::vector<char> all_closed(m.springs().size(), 1);
  for (auto _ : st) {
    StaticSolver solver(m, o);                                // assembly + symbolic analysis
    Solution s = solver.solve(m.load_vector(), &all_closed);  // factorisation(s) + solve(s)
    benchmark::DoNotOptimize(s.displacement.data());
  }
  st.counters["dof"] = m.dof_count();
}
BENCHMARK(BM_AssembleFactorSolve)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"50k", "auto"})
    ->Unit(benchmark::kMillisecond);

// Low-level: a factor of K + sum of all spring terms, then a change of `r` springs
// (alternately opened and closed) followed by one solve.
struct SpringSystem {
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> upper_closed, upper_changed;
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> change;  // sqrt(k) b columns
  Eigen::VectorXd rhs;
};

SpringSystem spring_system(const Model& m, int r) {
  DofMap dofs(m);
  const SparseMatrix K = dofs.T().transpose() * assemble_beam_stiffness(m) * dofs.T();
  const int n = dofs.reduced_size();
  SparseMatrix S(n, n), C(n, r);
  std::vector<Eigen::Triplet<double, int>> all, ch;
  for (std::size_t i = 0; i < m.springs().size(); ++i) {
    const int d = dofs.reduced_index(6 * m.springs()[i].node + 2);
    all.emplace_back(d, d, m.springs()[i].stiffness_N_per_m);
    if (static_cast<int>(i) < r)
      ch.emplace_back(d, static_cast<int>(i), std::sqrt(m.springs()[i].stiffness_N_per_m));
  }
  S.setFromTriplets(all.begin(), all.end());
  C.setFromTriplets(ch.begin(), ch.end());
  SpringSystem sys;
  const SparseMatrix closed = K + S;
  const SparseMatrix changed = closed - SparseMatrix(C * C.transpose());
  sys.upper_closed = closed.triangularView<Eigen::Upper>();
  sys.upper_changed = changed.triangularView<Eigen::Upper>();
  sys.upper_closed.makeCompressed();
  sys.upper_changed.makeCompressed();
  C.makeCompressed();
  sys.change = C;
  sys.rhs = Eigen::VectorXd::Ones(n);
  return sys;
}

void BM_ResolveByRankUpdate(benchmark::State& st) {
  const Model m = lattice_for(static_cast<int>(st.range(0)));
  const SpringSystem sys = spring_system(m, static_cast<int>(st.range(1)));
  CholmodFactor f(CholmodFactor::Kind::Simplicial);
  f.analyze(sys.upper_closed);
  f.factorize(sys.upper_closed);
  bool closed = true;
  for (auto _ : st) {
    f.update(sys.change, !closed);  // open (downdate) or close (update) r springs
    closed = !closed;
    Eigen::VectorXd x = f.solve(sys.rhs);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_ResolveByRankUpdate)
    ->ArgsProduct({{0, 1}, {1, 20}})
    ->ArgNames({"50k", "springs"})
    ->Unit(benchmark::kMillisecond);

void BM_ResolveByRefactorisation(benchmark::State& st) {
  const Model m = lattice_for(static_cast<int>(st.range(0)));
  const SpringSystem sys = spring_system(m, static_cast<int>(st.range(1)));
  CholmodFactor f(st.range(2) ? CholmodFactor::Kind::Supernodal : CholmodFactor::Kind::Simplicial);
  f.analyze(sys.upper_closed);
  bool closed = true;
  for (auto _ : st) {
    f.factorize(closed ? sys.upper_changed : sys.upper_closed);
    closed = !closed;
    Eigen::VectorXd x = f.solve(sys.rhs);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_ResolveByRefactorisation)
    ->ArgsProduct({{0, 1}, {1, 20}, {0, 1}})
    ->ArgNames({"50k", "springs", "supernodal"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
