// Conservation in a fully periodic box (Nassauer, Liedke & Kuna 2016, Eqs. 15, 16, 18, 19,
// doi 10.1007/s40571-015-0097-9):
//  * mass: the particle count stays, and N m is ρ0 times the box's volume (the exact geometry);
//  * momentum: the pressure term (Eq. 15) and the Morris term (Eq. 18) are antisymmetric pair by pair,
//    so without a body force Σ m v stays constant to round-off; with gravity it grows exactly as M g t;
//  * the density sum: Eq. 16 gives both particles of a pair the same m v_ab·∇_a W_ab, so
//        Σ_a dρ_a/dt = 2 m Σ_a v_a · G_a,   G_a = Σ_b ∇_a W_ab,
//    which vanishes (and Σ ρ is conserved) only where the kernel-gradient sum G_a does: on a perfect lattice
//    by symmetry, not for a disordered configuration. (The issue expected Σ dρ/dt = 0 to round-off in any
//    periodic box; it is not an invariant of the continuity density. What is checked is the sum rule above,
//    against G_a from the brute-force pair oracle.)
// The scene: a jittered lattice (±0.1 l) of PEG300 with random velocities of 1 m/s (Mach 0.01) and densities
// ρ0 (1 ± 0.001): the cubic spline and Wendland C2 in both scalar types; ConservationSlow (label `slow`) runs
// 400 steps instead of 10 and adds the quintic spline.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "kernels/registry.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/neighbour_search.hpp"
#include "sph_physics/sph_scenes.hpp"
#include "sph_physics/sph_test_support.hpp"

namespace demsph::verification {
namespace {

constexpr double kSpacing = 1e-6;  // [m]
/// The steps of the runs: 10, 400 in the slow tests.
int steps() {
  return slowRun() ? 400 : 10;
}

template <class Kernel, class Real>
using Solver = sph::FluidSolver<Kernel, kernels::TaitEos, kernels::MorrisViscosity, Real>;

template <class Kernel, class Real>
Solver<Kernel, Real> randomFluid(const Eigen::Vector3d& gravity, double jitter = 0.1,
                                 std::uint64_t seed = 3) {
  const int n = minimumSites<Kernel>();
  sph::FluidState<Real> s = latticeState<Real>(n, n, n, kSpacing, PaperFluid::rho0, jitter, seed);
  Sampler rnd(seed + 100);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.v[i] = sph::Vec3T<Real>(Real(rnd.symmetric()), Real(rnd.symmetric()), Real(rnd.symmetric()));
    s.rho[i] = Real(PaperFluid::rho0 * (1.0 + 1e-3 * rnd.symmetric()));
  }
  sph::FluidParams p = PaperFluid::params(kSpacing);
  p.gravity = gravity;
  return Solver<Kernel, Real>(p, {PaperFluid::eta}, periodicBox(n, n, n, kSpacing), s);
}

template <class Real>
Eigen::Vector3d momentum(const sph::FluidState<Real>& s) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const auto& v : s.v) p += double(s.mass) * v.template cast<double>();
  return p;
}
template <class Real>
double momentumScale(const sph::FluidState<Real>& s) {
  double q = 0;
  for (const auto& v : s.v) q += double(s.mass) * double(v.norm());
  return q;
}

template <class T>
class Conservation : public ::testing::Test {};
TYPED_TEST_SUITE(Conservation, DefaultKernelScalarCases, KernelScalarNames);
template <class T>
class ConservationSlow : public ::testing::Test {};
TYPED_TEST_SUITE(ConservationSlow, KernelScalarCases, KernelScalarNames);

DEMSPH_TYPED_TEST_AND_SLOW(Conservation, MassIsExact) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  auto solver = randomFluid<Kernel, Real>(Eigen::Vector3d::Zero());
  const std::size_t n0 = solver.state().size();
  const double dt = 0.5 * solver.limits().min();
  for (int n = 0; n < steps(); ++n) solver.step(dt);
  EXPECT_EQ(solver.state().size(), n0);
  // The fluid's mass against the exact geometry: the particles fill the periodic box (lo … hi, the domain the
  // solver was given) at density ρ0, so N m = ρ0 (hi − lo)_x (hi − lo)_y (hi − lo)_z. This holds only if the
  // solver's particle mass is one lattice cell's (ρ0 l³, not e.g. ρ0 h³) and no particle is lost or doubled
  // across the periodic faces. Tolerance: the rounding of m to Real (half an ulp: 1.1e-16 double, 6e-8 float)
  // and of the box's product (3 ε in double), relative.
  const Eigen::Vector3d extent = solver.domain().hi - solver.domain().lo;
  const double exact = PaperFluid::rho0 * extent.prod();
  const double total = double(solver.state().size()) * double(solver.state().mass);
  const double tol =
      (std::is_same_v<Real, double> ? 5.0 * std::numeric_limits<double>::epsilon() : 6e-8) * exact;
  EXPECT_NEAR(total, exact, tol);
}

// Without a body force, Σ m v is constant to round-off. Scale: S = Σ m |v|. Each step adds dt Σ_a a_a,
// exactly zero but for the rounding of the ~10² pair terms A of each of the N ≈ 10³ particles: a random walk
// of ~√(10² N) ε m A dt per step, and dt A ≲ |v| here (viscous terms 0.3 |v|, pressure terms 0.02 |v| at Mach
// 0.01 with density noise 1e-3), so ≲ 0.33 ε S per step. Bound: one ε S per step, added coherently: for runs
// of up to 40 steps (10 by default, 400 in `slow`, where it scales) 40 ε = 9e-15, tolerance 1e-14 (measured:
// 2e-17 after 40 steps). In float the velocities are themselves rounded each step, by 6e-8 |v| of random
// sign, a drift of 6e-8 S/√N per step: 40 × 2e-9, tolerance 1e-7 (measured: 2e-9 after 40 steps).
DEMSPH_TYPED_TEST_AND_SLOW(Conservation, MomentumIsConservedToRoundOffWithoutBodyForce) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  auto solver = randomFluid<Kernel, Real>(Eigen::Vector3d::Zero());
  const Eigen::Vector3d p0 = momentum(solver.state());
  const double scale = momentumScale(solver.state());
  const double dt = 0.5 * solver.limits().min();
  for (int n = 0; n < steps(); ++n) solver.step(dt);
  const double drift = (momentum(solver.state()) - p0).norm() / scale;
  RecordProperty("relative_momentum_drift", sci(drift));
  const double tol = (std::is_same_v<Real, double> ? 1e-14 : 1e-7) * std::max(1.0, steps() / 40.0);
  EXPECT_NEAR(drift, 0.0, tol);
}

// With gravity g, every step adds M g dt to the momentum (Σ_a a_a = N g, the pair terms cancel): P(t) − P(0)
// = M g t. Tolerance: the same round-off budget as above, relative to S + |M g t| (measured: the gain equals
// M g t to 2e-15 in double, 3e-8 in float).
DEMSPH_TYPED_TEST_AND_SLOW(Conservation, MomentumGrowsAsTotalMassTimesGravityTimesTime) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  // A large g, so that M g t is not negligible beside S: 1e6 m/s² (t ≈ 1e-7 s, g t ≈ 0.1 m/s).
  const Eigen::Vector3d g(0.0, 0.0, -1e6);
  auto solver = randomFluid<Kernel, Real>(g);
  const Eigen::Vector3d p0 = momentum(solver.state());
  const double scale = momentumScale(solver.state());
  const double dt = 0.5 * solver.limits().min();
  for (int n = 0; n < steps(); ++n) solver.step(dt);
  const double totalMass = double(solver.state().mass) * double(solver.state().size());
  const Eigen::Vector3d expected = totalMass * g * (steps() * dt);
  const Eigen::Vector3d gained = momentum(solver.state()) - p0;
  RecordProperty("gained_over_expected_minus_1", sci(gained[2] / expected[2] - 1.0));
  const double tol = (std::is_same_v<Real, double> ? 1e-14 : 1e-7) * std::max(1.0, steps() / 40.0);
  EXPECT_NEAR((gained - expected).norm() / (scale + expected.norm()), 0.0, tol);
  // The gain is along g: M g t to 1 % (a two-sided check that it is there at all).
  EXPECT_NEAR(gained[2] / expected[2], 1.0, 0.01);
}

// Σ_a dρ_a/dt = 2 m Σ_a v_a·G_a with G_a = Σ_b ∇_a W_ab from the brute-force pair oracle: to round-off
// relative to Σ_a |dρ_a/dt| + 2 m Σ_a |v_a·G_a|. Both sides sum N ≈ 10³ particles of ~10² terms, each rounded
// to ε: a random walk of √(10⁵) ε ≈ 300 ε relative to the sum of magnitudes: 1e-13 in double, 2e-5 in float
// (tolerances 1e-13, 1e-5; measured 1e-16, 3e-8: the terms of a row largely cancel, so the rounding is
// smaller than the bound).
DEMSPH_TYPED_TEST_AND_SLOW(Conservation, DensitySumRateEqualsTwiceVelocityDotKernelGradientSum) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  auto solver = randomFluid<Kernel, Real>(Eigen::Vector3d::Zero());
  const auto& s = solver.state();
  std::vector<Eigen::Vector3d> G(s.size(), Eigen::Vector3d::Zero());
  const double h = solver.h();
  sph::forEachPairBruteForce(s.x, solver.domain(), Real(solver.cutoff()),
                             [&](std::size_t i, std::size_t j, const sph::Vec3T<Real>& d, Real r2) {
                               if (!(r2 > Real(0))) return;
                               const double r = std::sqrt(double(r2));
                               const Eigen::Vector3d grad =
                                   kernels::kernelDWdr<Kernel>(r, h) / r * d.template cast<double>();
                               G[i] += grad;
                               G[j] -= grad;
                             });
  double sum = 0, sumAbs = 0, rule = 0, ruleAbs = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    sum += double(s.drho[i]);
    sumAbs += std::abs(double(s.drho[i]));
    const double t = 2.0 * double(s.mass) * s.v[i].template cast<double>().dot(G[i]);
    rule += t;
    ruleAbs += std::abs(t);
  }
  RecordProperty("sum_rate_over_sum_abs", sci(sum / sumAbs));
  RecordProperty("sum_rule_residual", sci((sum - rule) / (sumAbs + ruleAbs)));
  const double tol = std::is_same_v<Real, double> ? 1e-13 : 1e-5;
  EXPECT_NEAR((sum - rule) / (sumAbs + ruleAbs), 0.0, tol);
  // Off the lattice the sum is not zero: G_a ≠ 0 for a disordered configuration (measured 5e-3 of Σ|dρ/dt|
  // for the cubic spline; any value above 1e-4, 10⁸ round-offs, shows it).
  EXPECT_GT(std::abs(sum) / sumAbs, 1e-4);
}

// On a perfect lattice G_a = 0 by symmetry, so Σ dρ/dt = 0 with any velocities: to round-off relative to
// Σ|dρ/dt| (the same budget as above; measured 2e-16 in double, 1e-7 in float).
DEMSPH_TYPED_TEST_AND_SLOW(Conservation, DensitySumRateVanishesOnAPerfectLattice) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  auto solver = randomFluid<Kernel, Real>(Eigen::Vector3d::Zero(), /*jitter=*/0.0);
  double sum = 0, sumAbs = 0;
  for (Real r : solver.state().drho) {
    sum += double(r);
    sumAbs += std::abs(double(r));
  }
  RecordProperty("sum_rate_over_sum_abs", sci(sum / sumAbs));
  const double tol = std::is_same_v<Real, double> ? 1e-13 : 1e-5;
  EXPECT_NEAR(sum / sumAbs, 0.0, tol);
}

}  // namespace
}  // namespace demsph::verification
