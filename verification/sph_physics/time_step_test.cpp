// Time-step limits of FluidSolver::limits() (Morris, Fox & Zhu 1997, doi 10.1006/jcph.1997.5776, §3.3;
// method.md §3): acoustic 0.25 h/(c + max|v|), viscous 0.125 h²/ν, force 0.25 sqrt(h/max|a|), and what they
// are worth for the integrator of FluidSolver::step (LIGGGHTS fix nve/sph, Nassauer, Liedke & Kuna 2016, §3).
//
//  * The closed forms, and the numbers method.md §3 quotes for the paper's fluid (PEG300, h = 1.5 l) at
//    l = 1 µm and 2 µm: acoustic 3.99 ns and 7.97 ns (at v = 0), viscous 3.53 ns and 14.1 ns.
//  * The viscous limit against the integrator's real bound. The accelerations a step starts from are those of
//    the previous rate evaluation, made with v_est, so for a mode dv/dt = −λ v the step is the two-step
//    recursion of ViscousModeIntegrator, stable for λ dt < 1 (not the λ dt < 2 of Heun's method). The Morris
//    operator's largest eigenvalue on the lattice, λ_max, comes from a lattice sum; the threshold is
//    dt = 1/λ_max, i.e. 1.34 (cubic spline), 1.18 (Wendland C2), 2.0 (quintic spline) × 0.125 h²/ν: on the
//    safe side, by less than the 1.25 one might hope for with Wendland C2. A single shear mode follows the
//    recursion to round-off, below and above the threshold.
//  * The acoustic limit in a run: at 0.9 × the limit a jittered fluid stays stable, at 3 × it blows up
//    (density leaves [0.5, 2] ρ0, or NaN) within a few tens of steps. This integrator amplifies undamped
//    sound at every dt (growth ~0.3 (ω dt)² per step); it is the viscosity that damps it, so the acoustic
//    threshold depends on ν: the fluid here has η = 0.01 Pa s (viscous limit 8 × the acoustic one). The
//    `slow` suites (ViscousLimitRunSlow, AcousticLimitSlow) run 2000 steps, over every kernel, and bisect the
//    thresholds and record them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "kernels/registry.hpp"
#include "sph/fluid_solver.hpp"
#include "sph_physics/sph_scenes.hpp"
#include "sph_physics/sph_test_support.hpp"

namespace demsph::verification {
namespace {

template <class Kernel, class Real = double>
using Solver = sph::FluidSolver<Kernel, kernels::TaitEos, kernels::MorrisViscosity, Real>;

/// A jittered cube of fluid with random velocities and densities (PEG300 but for η) [SI].
template <class Kernel, class Real = double>
Solver<Kernel, Real> jitteredFluid(double spacing, double eta, double speed, double jitter, int sites = 0) {
  const int n = sites > 0 ? sites : minimumSites<Kernel>();
  sph::FluidState<Real> s = latticeState<Real>(n, n, n, spacing, PaperFluid::rho0, jitter, 7);
  Sampler rnd(17);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.v[i] = speed * sph::Vec3T<Real>(Real(rnd.symmetric()), Real(rnd.symmetric()), Real(rnd.symmetric()));
    s.rho[i] = Real(PaperFluid::rho0 * (1.0 + 1e-3 * rnd.symmetric()));
  }
  return Solver<Kernel, Real>(PaperFluid::params(spacing), {eta}, periodicBox(n, n, n, spacing), s);
}

/// Steps until the density leaves [0.5, 2] ρ0 or is NaN, or 0 if it stays inside for maxSteps.
template <class S>
int stepsUntilUnstable(S& solver, double dt, int maxSteps) {
  for (int n = 1; n <= maxSteps; ++n) {
    solver.step(dt);
    for (auto r : solver.state().rho)
      if (!(double(r) > 0.5 * PaperFluid::rho0 && double(r) < 2.0 * PaperFluid::rho0)) return n;
  }
  return 0;
}

template <class T>
class TimeStepLimits : public ::testing::Test {};
TYPED_TEST_SUITE(TimeStepLimits, KernelScalarCases, KernelScalarNames);

// limits() against the closed forms evaluated here from the state (max|v|, max|a| in double). Tolerance:
// double 1e-15 (the same formula, rounded once more or less); float 2e-7 (|v| and |a| are taken in float by
// the solver, 3 ε_float).
TYPED_TEST(TimeStepLimits, LimitsMatchTheirClosedForms) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  auto solver = jitteredFluid<Kernel, Real>(1e-6, PaperFluid::eta, 5.0, 0.1);
  const auto& s = solver.state();
  double vmax = 0, amax = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    vmax = std::max(vmax, s.v[i].template cast<double>().norm());
    amax = std::max(amax, s.a[i].template cast<double>().norm());
  }
  ASSERT_GT(amax, 0.0);
  const double h = 1.5e-6, c = std::sqrt(PaperFluid::chi * PaperFluid::B / PaperFluid::rho0);
  const sph::TimeStepLimits t = solver.limits();
  const double tol = std::is_same_v<Real, double> ? 1e-15 : 2e-7;
  EXPECT_NEAR(t.acoustic / (0.25 * h / (c + vmax)) - 1.0, 0.0, tol);
  // The viscous limit 0.125 h²/ν, ν = η/ρ0, by hand from PEG300's numbers (η = 0.09 Pa s, ρ0 = 1130 kg/m³,
  // h = 1.5 µm; method.md §5): 0.125 × 2.25e-12 × 1130 / 0.09 = 3.53125e-9 s, an exact decimal. No state in
  // it: the solver's rounding only (1e-15 relative).
  EXPECT_NEAR(t.viscous / 3.53125e-9 - 1.0, 0.0, 1e-15);
  EXPECT_NEAR(t.force / (0.25 * std::sqrt(h / amax)) - 1.0, 0.0, tol);
  EXPECT_EQ(t.min(), std::min({t.acoustic, t.viscous, t.force}));
}

// The numbers of method.md §3 for the paper's fluid at rest: each to half a unit of its last quoted digit.
TEST(TimeStepLimitsPaper, AcousticAndViscousLimitsAreTheQuotedOnes) {
  struct Quoted {
    double spacing, acoustic, viscous, tolAcoustic, tolViscous;  // [m], [s], [s], [s], [s]
  };
  for (const Quoted& q : {Quoted{1e-6, 3.99e-9, 3.53e-9, 0.005e-9, 0.005e-9},
                          Quoted{2e-6, 7.97e-9, 14.1e-9, 0.005e-9, 0.05e-9}}) {
    SCOPED_TRACE("l = " + sci(q.spacing) + " m");
    const int n = minimumSites<kernels::CubicSpline>();
    auto s = latticeState<double>(n, n, n, q.spacing, PaperFluid::rho0);
    Solver<kernels::CubicSpline> solver(PaperFluid::params(q.spacing), {PaperFluid::eta},
                                        periodicBox(n, n, n, q.spacing), s);
    const sph::TimeStepLimits t = solver.limits();
    EXPECT_NEAR(t.acoustic, q.acoustic, q.tolAcoustic);
    EXPECT_NEAR(t.viscous, q.viscous, q.tolViscous);
    ::testing::Test::RecordProperty("acoustic_ns_l" + sci(q.spacing), sci(t.acoustic * 1e9));
    ::testing::Test::RecordProperty("viscous_ns_l" + sci(q.spacing), sci(t.viscous * 1e9));
  }
}

// --- The viscous limit ---

constexpr double kStiffEta = 1.0;  // [Pa s]: the viscous limit is 1/12 of the acoustic one at l = 1 µm

/// Of the box modes k = 2π n / (M l), 0 <= n_k <= M/2, the one with the largest Morris decay rate
/// (inPlane: only k_z = 0).
template <class Kernel>
std::pair<Eigen::Vector3d, double> fastestMode(int sites, double spacing, double nu, bool inPlane) {
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double lambda = 0;
  const double unit = 2.0 * std::numbers::pi / (sites * spacing);
  for (int a = 0; a <= sites / 2; ++a)
    for (int b = 0; b <= a; ++b)
      for (int c = 0; c <= (inPlane ? 0 : b); ++c) {
        const Eigen::Vector3d k = unit * Eigen::Vector3d(a, b, c);
        const double l = morrisLatticeDecayRate<Kernel>(k, spacing, nu);
        if (l > lambda) {
          lambda = l;
          best = k;
        }
      }
  return {best, lambda};
}

template <class T>
class ViscousLimit : public ::testing::Test {};
TYPED_TEST_SUITE(ViscousLimit, KernelDoubleCases, KernelScalarNames);

// A shear mode v_z = V cos(k·r), k in the xy plane (an exact eigenmode of the Morris term on the lattice,
// with zero density rate by symmetry), at the fastest in-plane box mode, for dt = f × 0.125 h²/ν below and
// above the threshold: the amplitude after 12 steps is the recursion's, to 1e-12 relative to the larger of 1
// and the predicted amplitude (V = 1e-9 m/s: even after the growth by 2e5 at 3 × the particles move by < 1e-6
// l, whose effect on the rate is of second order, 1e-12; the rest is round-off of ~10² terms per particle
// over 12 steps, ~10³ ε = 2e-13; measured 4e-14).
TYPED_TEST(ViscousLimit, ShearModeFollowsTheIntegratorRecursion) {
  using Kernel = typename TypeParam::Kernel;
  const double l = 1e-6, nu = kStiffEta / PaperFluid::rho0, V = 1e-9;
  const int n = 2 * ((minimumSites<Kernel>() + 1) / 2);  // even: the mode k = π/l fits
  const auto [k, lambda] = fastestMode<Kernel>(n, l, nu, /*inPlane=*/true);
  double worst = 0;
  for (double f : {0.9, 1.5, 3.0}) {
    SCOPED_TRACE("dt = " + sci(f) + " × the viscous limit");
    auto s = latticeState<double>(n, n, n, l, PaperFluid::rho0);
    for (std::size_t i = 0; i < s.size(); ++i) s.v[i] = Eigen::Vector3d(0, 0, V * std::cos(k.dot(s.x[i])));
    Solver<Kernel> solver(PaperFluid::params(l), {kStiffEta}, periodicBox(n, n, n, l), s);
    const double dt = f * solver.limits().viscous;
    const int steps = 12;
    for (int m = 0; m < steps; ++m) solver.step(dt);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double cs = std::cos(k.dot(s.x[i]));
      num += solver.state().v[i][2] * cs;
      den += cs * cs;
    }
    const double measured = num / den / V;
    const double predicted = ViscousModeIntegrator{lambda * dt}.amplitude(steps);
    const double residual = (measured - predicted) / std::max(1.0, std::abs(predicted));
    worst = std::max(worst, std::abs(residual));
    EXPECT_NEAR(residual, 0.0, 1e-12);
  }
  this->RecordProperty("largest_residual", sci(worst));
}

// The threshold dt = 1/λ_max (λ_max over every box mode) is above the viscous limit: the limit is on the safe
// side. Its value, recorded, is 1.34 × (cubic), 1.18 × (Wendland C2), 2.02 × (quintic, σ_3 = 1/(120π)) the
// limit: bands of ±0.05 around the values of a separate lattice sum (an independent script over the kernels'
// formulas, k on a grid of π/8 l⁻¹); they are properties of the kernels at h = 1.5 l and of the integrator,
// not of the solver's loops.
TYPED_TEST(ViscousLimit, ThresholdFromTheLatticeSpectrumIsAboveTheLimit) {
  using Kernel = typename TypeParam::Kernel;
  const double l = 1e-6, nu = kStiffEta / PaperFluid::rho0, h = 1.5 * l;
  const int n = 16;  // box modes in steps of π/8 per axis
  const double lambdaMax = fastestMode<Kernel>(n, l, nu, /*inPlane=*/false).second;
  const double threshold = 1.0 / (lambdaMax * 0.125 * h * h / nu);
  this->RecordProperty("threshold_over_viscous_limit", sci(threshold));
  EXPECT_GT(threshold, 1.0);
  const double expected = std::is_same_v<Kernel, kernels::CubicSpline>  ? 1.335
                          : std::is_same_v<Kernel, kernels::WendlandC2> ? 1.18
                                                                        : 2.02;
  EXPECT_NEAR(threshold, expected, 0.05);
}

// A jittered fluid with random velocities at 0.9 × the viscous limit stays stable; at 3 × (above every
// kernel's threshold) it blows up within 60 steps (measured: 10–22). The cubic spline in the default set,
// every kernel in `slow` (2000 steps).
template <class T>
class ViscousLimitRun : public ::testing::Test {};
TYPED_TEST_SUITE(ViscousLimitRun, DefaultCubicSlowAllCases, KernelScalarNames);
template <class T>
class ViscousLimitRunSlow : public ::testing::Test {};
TYPED_TEST_SUITE(ViscousLimitRunSlow, KernelDoubleCases, KernelScalarNames);

DEMSPH_TYPED_TEST_AND_SLOW(ViscousLimitRun, RunBelowTheLimitIsStableAndFarAboveIsNot) {
  using Kernel = typename TypeParam::Kernel;
  const int steps = slowRun() ? 2000 : 60;
  {
    auto solver = jitteredFluid<Kernel>(1e-6, kStiffEta, 0.1, 0.05);
    EXPECT_EQ(stepsUntilUnstable(solver, 0.9 * solver.limits().viscous, steps), 0);
  }
  {
    auto solver = jitteredFluid<Kernel>(1e-6, kStiffEta, 0.1, 0.05);
    const int unstable = stepsUntilUnstable(solver, 3.0 * solver.limits().viscous, steps);
    RecordProperty("steps_to_instability_at_3x", std::to_string(unstable));
    EXPECT_GT(unstable, 0);
  }
}

// --- The acoustic limit ---

constexpr double kLightEta = 0.01;  // [Pa s]: the viscous limit is 8 × the acoustic one at l = 1 µm

template <class T>
class AcousticLimit : public ::testing::Test {};
TYPED_TEST_SUITE(AcousticLimit, DefaultCubicSlowAllCases, KernelScalarNames);
template <class T>
class AcousticLimitSlow : public ::testing::Test {};
TYPED_TEST_SUITE(AcousticLimitSlow, KernelDoubleCases, KernelScalarNames);

// 0.9 × the acoustic limit: stable (200 steps; 2000 in `slow`); 3 ×: unstable within them (measured: 30–60
// steps).
DEMSPH_TYPED_TEST_AND_SLOW(AcousticLimit, RunBelowTheLimitIsStableAndFarAboveIsNot) {
  using Kernel = typename TypeParam::Kernel;
  const int steps = slowRun() ? 2000 : 200;
  {
    auto solver = jitteredFluid<Kernel>(1e-6, kLightEta, 0.1, 0.05);
    ASSERT_LT(solver.limits().acoustic, solver.limits().viscous / 3.0);  // the viscous limit stays far
    EXPECT_EQ(stepsUntilUnstable(solver, 0.9 * solver.limits().acoustic, steps), 0);
  }
  {
    auto solver = jitteredFluid<Kernel>(1e-6, kLightEta, 0.1, 0.05);
    const int unstable = stepsUntilUnstable(solver, 3.0 * solver.limits().acoustic, steps);
    RecordProperty("steps_to_instability_at_3x", std::to_string(unstable));
    EXPECT_GT(unstable, 0);
  }
}

/// The smallest factor f (to 0.02) of the given limit at which the jittered fluid blows up within `steps`.
template <class Kernel>
double measuredThreshold(double eta, bool viscous, int steps) {
  double lo = 0.9, hi = 3.0;
  while (hi - lo > 0.02) {
    const double f = 0.5 * (lo + hi);
    auto solver = jitteredFluid<Kernel>(1e-6, eta, 0.1, 0.05);
    const sph::TimeStepLimits t = solver.limits();
    (stepsUntilUnstable(solver, f * (viscous ? t.viscous : t.acoustic), steps) > 0 ? hi : lo) = f;
  }
  return 0.5 * (lo + hi);
}

// The thresholds measured in runs (2000 steps), recorded; asserted above the limit and, for the viscous one,
// within 0.1 of the lattice-spectrum prediction of the infinite lattice (the run's box holds fewer modes, and
// disorder shifts the spectrum a little).
TYPED_TEST(ViscousLimitRunSlow, MeasuredThresholdMatchesTheLatticeSpectrum) {
  using Kernel = typename TypeParam::Kernel;
  const double f = measuredThreshold<Kernel>(kStiffEta, true, 2000);
  this->RecordProperty("measured_viscous_threshold", sci(f));
  const double expected = std::is_same_v<Kernel, kernels::CubicSpline>  ? 1.335
                          : std::is_same_v<Kernel, kernels::WendlandC2> ? 1.18
                                                                        : 2.02;
  EXPECT_GT(f, 1.0);
  EXPECT_NEAR(f, expected, 0.1);
}

TYPED_TEST(AcousticLimitSlow, MeasuredThresholdIsAboveTheLimit) {
  using Kernel = typename TypeParam::Kernel;
  const double f = measuredThreshold<Kernel>(kLightEta, false, 2000);
  this->RecordProperty("measured_acoustic_threshold", sci(f));
  EXPECT_GT(f, 1.0);
  EXPECT_LT(f, 3.0);
}

}  // namespace
}  // namespace demsph::verification
