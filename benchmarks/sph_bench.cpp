// Benchmarks of the SPH fluid solver (reference/sph; Nassauer, Liedke & Kuna, Comp. Part. Mech. 2016,
// doi 10.1007/s40571-015-0097-9, §3): FluidSolver::step on a periodic box of PEG300 (ρ0 = 1130 kg/m³,
// η = 0.09 Pa s, B = 1e7 Pa, χ = 1) at h = 1.5 l, for every smoothing kernel of the registry and both scalar
// types, from 10³ to ~10⁵ particles. The scene (verification/sph_physics/sph_scenes.hpp, shared with the
// tests): a lattice jittered by ±0.05 l, random velocities of ±1 m/s on a uniform drift of 5 m/s (Mach 0.05)
// along x, so that particles keep moving relative to the Verlet list (which is rebuilt when one has moved by
// skin/2; the drift sets how often) while the random part decays.
//
// Counters: particle_steps/s and pairs/s (rates over CPU time: the pairs closer than the cutoff, each
// evaluated once per step), pairs/particle, list_builds/step, solver_bytes/particle (the capacities of the
// solver's arrays) and peak_rss_bytes/particle (the growth of the process's peak resident set, VmHWM of
// /proc/self/status, reset through /proc/self/clear_refs before each scene, over the particles). Measure with
// --benchmark_min_time=2: even the largest scene (~70 ms a step) then takes ~30 steps, so that the list
// rebuilds (one per ~14 steps at this drift) are in the average. What is measured, and how to read it:
// docs/sph-validation.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>

#include "kernels/registry.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/parallel.hpp"
#include "sph_physics/sph_scenes.hpp"

namespace demsph::benchmarks {
namespace {

namespace v = demsph::verification;

constexpr double kSpacing = 1e-6;  // lattice spacing l [m]
constexpr double kJitter = 0.05;   // lattice jitter [l]
constexpr double kRandom = 1.0;    // random velocity per component [m/s]
constexpr double kDrift = 5.0;     // uniform drift along x [m/s]
constexpr double kDtFactor = 0.9;  // dt = 0.9 × the smallest limit

/// A value of /proc/self/status in kB (VmHWM, VmRSS), or −1 where unavailable.
long statusKiB(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':')
      return std::stol(line.substr(n + 1));
  return -1;
}
/// Reset the peak resident set to the current one (Linux >= 4.0: "5" to /proc/self/clear_refs).
void resetPeakRss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
}

template <class Kernel, class Viscosity, class Real>
using Solver = sph::FluidSolver<Kernel, kernels::TaitEos, Viscosity, Real>;

template <class Kernel, class Real>
sph::FluidState<Real> scene(int sites) {
  sph::FluidState<Real> s =
      v::latticeState<Real>(sites, sites, sites, kSpacing, v::PaperFluid::rho0, kJitter, 1);
  v::Sampler rnd(2);
  for (auto& vi : s.v)
    vi = sph::Vec3T<Real>(Real(kDrift + kRandom * rnd.symmetric()), Real(kRandom * rnd.symmetric()),
                          Real(kRandom * rnd.symmetric()));
  return s;
}

/// FluidSolver::step with the Morris viscosity (the paper's) on sites³ particles; search: the pair path.
template <class Kernel, class Real>
void stepBenchmark(benchmark::State& state, sph::PairSearch search) {
  const int sites = static_cast<int>(state.range(0));
  resetPeakRss();
  const long rss0 = statusKiB("VmRSS");
  auto solver = Solver<Kernel, kernels::MorrisViscosity, Real>(
      v::PaperFluid::params(kSpacing), {v::PaperFluid::eta}, v::periodicBox(sites, sites, sites, kSpacing),
      scene<Kernel, Real>(sites));
  solver.setPairSearch(search);
  solver.computeRates();
  const double dt = kDtFactor * solver.limits().min();
  const std::size_t n = solver.state().size();
  const std::size_t builds0 = solver.listBuilds();
  double pairs = 0;
  for (auto _ : state) {
    solver.step(dt);
    pairs += double(solver.pairCount());
    benchmark::DoNotOptimize(solver.state().a.data());
  }
  const double steps = double(state.iterations());
  state.counters["particles"] = double(n);
  state.counters["particle_steps/s"] = benchmark::Counter(double(n) * steps, benchmark::Counter::kIsRate);
  state.counters["pairs/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["pairs/particle"] = pairs / steps / double(n);
  state.counters["list_builds/step"] = double(solver.listBuilds() - builds0) / steps;
  state.counters["solver_bytes/particle"] = double(solver.memoryBytes()) / double(n);
  const long hwm = statusKiB("VmHWM");
  if (hwm >= 0 && rss0 >= 0)
    state.counters["peak_rss_bytes/particle"] = 1024.0 * double(hwm - rss0) / double(n);
  state.SetLabel(std::string(kernels::nameOf<Kernel>()) + "/" + std::string(kernels::nameOf<Real>()));
}

template <class Kernel, class Real>
void BM_FluidStep(benchmark::State& state) {
  stepBenchmark<Kernel, Real>(state, sph::PairSearch::verletList);
}
/// The reference path (the straightforward loop over CellList::forEachPair), for the speed-up.
template <class Kernel, class Real>
void BM_FluidStepReference(benchmark::State& state) {
  stepBenchmark<Kernel, Real>(state, sph::PairSearch::cellList);
}

/// Accuracy against cost on the tests' shear wave (verification/sph_physics/shear_wave_test.cpp): one
/// iteration is a whole run, from the initial state to ν k² t = 1, at `perWavelength` particles per
/// wavelength; counter `error` is the amplitude error against the continuum exp(−ν k² t).
template <class Kernel, class Real>
void BM_ShearWaveDecay(benchmark::State& state) {
  const int perWavelength = static_cast<int>(state.range(0));
  v::ShearWaveResult r;
  double particleSteps = 0;
  for (auto _ : state) {
    r = v::shearWave<Kernel, Real>(perWavelength);
    particleSteps += double(r.particles) * r.steps;
  }
  state.counters["error"] = r.error();
  state.counters["particles"] = double(r.particles);
  state.counters["steps"] = r.steps;
  state.counters["particle_steps/s"] = benchmark::Counter(particleSteps, benchmark::Counter::kIsRate);
  state.SetLabel(std::string(kernels::nameOf<Kernel>()) + "/" + std::string(kernels::nameOf<Real>()));
}

/// sites³ for ~10³ … ~10⁵ particles, from the smallest box that holds three cutoffs across (sites ≥ 3 q_s h/l
/// = 4.5 q_s: 10 for a support of 2h, 14 for the quintic spline's 3h).
template <class Kernel>
void sizes(benchmark::internal::Benchmark* b) {
  const int smallest = int(std::ceil(4.5 * Kernel::support));
  b->Arg(std::max(smallest, 10));
  for (int sites : {16, 22, 32, 47})
    if (sites > std::max(smallest, 10)) b->Arg(sites);
  b->Unit(benchmark::kMillisecond);
}

/// CPU time of the process, all threads [s].
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// The scale of one run (issue 17): the cubic spline, double, Morris, on sites³ particles (10⁴ … 10⁶) and
/// `threads` threads, 30 steps (two list rebuilds at this drift), timed on the wall. Counters
/// ns/particle_step (wall; and cpu_ns/particle_step over the CPU time of all threads),
/// peak_rss_bytes/particle (what the solver, its scene included, added to the process's peak resident set)
/// and solver_bytes/particle.
void BM_FluidScale(benchmark::State& state) {
  const int sites = static_cast<int>(state.range(0));
  const sph::ScopedThreads use(static_cast<int>(state.range(1)));
  resetPeakRss();
  const long rss0 = statusKiB("VmRSS");
  auto solver = Solver<kernels::CubicSpline, kernels::MorrisViscosity, double>(
      v::PaperFluid::params(kSpacing), {v::PaperFluid::eta}, v::periodicBox(sites, sites, sites, kSpacing),
      scene<kernels::CubicSpline, double>(sites));
  const double dt = kDtFactor * solver.limits().min();
  const std::size_t n = solver.state().size();
  const std::size_t builds0 = solver.listBuilds();
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    solver.step(dt);
    benchmark::DoNotOptimize(solver.state().a.data());
  }
  const double cpu = processCpuSeconds() - cpu0;
  const double particleSteps = double(n) * double(state.iterations());
  state.counters["particles"] = double(n);
  state.counters["ns/particle_step"] =
      benchmark::Counter(particleSteps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cpu_ns/particle_step"] = 1e9 * cpu / particleSteps;
  state.counters["list_builds/step"] = double(solver.listBuilds() - builds0) / double(state.iterations());
  state.counters["solver_bytes/particle"] = double(solver.memoryBytes()) / double(n);
  const long hwm = statusKiB("VmHWM");
  if (hwm >= 0 && rss0 >= 0)
    state.counters["peak_rss_bytes/particle"] = 1024.0 * double(hwm - rss0) / double(n);
}
// 10⁴, 3·10⁴, 10⁵, 3·10⁵ and 10⁶ particles (the last ~250 MB and ~1 min): run them by name,
// --benchmark_filter=BM_FluidScale (docs/benchmarks.md).
BENCHMARK(BM_FluidScale)
    ->ArgsProduct({{22, 32, 47, 68, 100}, {1, 2}})
    ->ArgNames({"sites", "threads"})
    ->Iterations(30)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

/// "<cubic_spline, double>": a row's template arguments by their registry (JSON) names.
template <class... T>
std::string registryArgs() {
  std::string out;
  ((out += (out.empty() ? "<" : ", ") + std::string(kernels::nameOf<T>())), ...);
  return out + ">";
}

// The rows of every registry member, from the lists (kernels/registry.hpp), registered before main runs:
// BM_FluidStep over SmoothingKernels × Scalars, BM_ShearWaveDecay over SmoothingKernels (double); the
// reference path once, for the speed-up.
const bool kRegistered = [] {
  namespace mp = boost::mp11;
  mp::mp_for_each<kernels::Combinations<kernels::SmoothingKernels, kernels::Scalars>>([](auto combination) {
    [&]<class Kernel, class Real>(mp::mp_list<Kernel, Real>) {
      benchmark::RegisterBenchmark(("BM_FluidStep" + registryArgs<Kernel, Real>()).c_str(),
                                   &BM_FluidStep<Kernel, Real>)
          ->Apply(sizes<Kernel>);
    }(combination);
  });
  mp::mp_for_each<mp::mp_transform<mp::mp_identity, kernels::SmoothingKernels>>([](auto tag) {
    using Kernel = typename decltype(tag)::type;
    benchmark::RegisterBenchmark(("BM_ShearWaveDecay" + registryArgs<Kernel, double>()).c_str(),
                                 &BM_ShearWaveDecay<Kernel, double>)
        ->Arg(10)
        ->Arg(20)
        ->Arg(40)
        ->Unit(benchmark::kMillisecond);
  });
  using First = mp::mp_first<kernels::SmoothingKernels>;
  benchmark::RegisterBenchmark(("BM_FluidStepReference" + registryArgs<First, double>()).c_str(),
                               &BM_FluidStepReference<First, double>)
      ->Arg(10)
      ->Arg(22)
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace demsph::benchmarks

BENCHMARK_MAIN();
