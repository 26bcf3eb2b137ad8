// Cycle-solver speed: one converged operating point of the shipped 5.4 L V8 case (aim: <= 50 ms,
// so that maps of 100+ points are quick), with the top and second rings in twist mode (area
// matrices computed once, outside the timing) and with every ring in no-twist mode; and with
// the ring-face oil film on or off.
//   build/bin/ringgas_bench
#include <benchmark/benchmark.h>

#include <string>

#include "bench/shipped_engine.hpp"
#include "ringgas/cycle_solver.hpp"

namespace {

using namespace ringtwist;

ringgas::EngineCase load(const std::string& name) {
  studies::AreaLibrary library;
  return io::load_engine_case(std::string(RINGTWIST_CASES_DIR) + "/" + name, library);
}

using bench::shipped;

// The timed loop: the case's converged cycle, from cold, once per iteration.
void time_converged_cycle(benchmark::State& st, const ringgas::EngineCase& e) {
  int cycles = 0;
  for (auto _ : st) {
    const ringgas::CycleResult r = ringgas::run_cycles(e);
    cycles = r.cycles;
    benchmark::DoNotOptimize(r.blowby_kg_per_cycle);
  }
  st.counters["cycles"] = cycles;
}

void BM_ConvergedOperatingPoint(benchmark::State& st) {
  ringgas::EngineCase e = shipped();
  if (st.range(0) == 0)
    for (ringgas::RingInPack& r : e.rings) r.mode = ringgas::RingMode::NoTwist;
  time_converged_cycle(st, e);
}
BENCHMARK(BM_ConvergedOperatingPoint)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("twist")
    ->Unit(benchmark::kMillisecond);

// The same point from a stored periodic state (the converged start of an earlier run of the
// same case, as a map's neighbouring point or a rerun provides): one cycle whose end matches its
// start within the tolerance.
void BM_WarmStartedOperatingPoint(benchmark::State& st) {
  const ringgas::EngineCase& e = shipped();
  const ringgas::CycleStart start = ringgas::run_cycles(e).periodic_start;
  int cycles = 0;
  for (auto _ : st) {
    const ringgas::CycleResult r = ringgas::run_cycles(e, &start);
    cycles = r.cycles;
    benchmark::DoNotOptimize(r.blowby_kg_per_cycle);
  }
  st.counters["cycles"] = cycles;
}
BENCHMARK(BM_WarmStartedOperatingPoint)->Unit(benchmark::kMillisecond);

// The same point with the ring-face oil film on all three rings (lubrication=1: the staggered
// film, the default; 2: the monolithic one; the budget: at most 2x the cycle with
// Eq. 12-13 friction, lubrication=0, from the same case).
void BM_LubricatedOperatingPoint(benchmark::State& st) {
  static const ringgas::EngineCase lubricated = load("engine_5p4_v8_2000rpm_lubricated.toml");
  ringgas::EngineCase e = lubricated;
  e.lubrication.enabled = st.range(0) != 0;
  e.lubrication.staggered_film = st.range(0) != 2;
  time_converged_cycle(st, e);
}
BENCHMARK(BM_LubricatedOperatingPoint)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("lubrication")
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
