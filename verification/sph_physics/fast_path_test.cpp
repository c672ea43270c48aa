// The fast pair path of FluidSolver (PairSearch::verletList: a half Verlet list with a skin over cell-sorted
// private copies of the particles, the fused Morris loop) against the reference paths (PairSearch::cellList,
// the straightforward loop over CellList::forEachPair, and PairSearch::bruteForce over the O(N²) oracle
// forEachPairBruteForce). Every fast algorithm against a brute-force oracle (docs: STYLE.md habit 7):
//  * the Verlet list holds, after moves of less than skin/2 and across periodic faces, exactly the pairs the
//    brute-force oracle finds, each once, with the same separation;
//  * the rates after construction and after one step agree to 1e-12 of their largest magnitude in double
//    (1e-5 in float): only the order of the sums differs;
//  * over a run with list rebuilds and particles crossing faces the states agree, particle for particle (the
//    public order of the state is kept: the sorting is internal; the reference there is the cellList loop);
//  * a run is deterministic: repeated, it gives the same state bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "kernels/registry.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/neighbour_search.hpp"
#include "sph_physics/sph_scenes.hpp"
#include "sph_physics/sph_test_support.hpp"

namespace demsph::verification {
namespace {

constexpr double kSpacing = 1e-6;

// --- The Verlet list against the oracle
// ------------------------------------------------------------------------

template <class T>
class VerletListOracle : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(VerletListOracle, Scalars);

/// Positions of a jittered 11³ lattice, moved afterwards by `move` in random directions.
template <class Real>
void checkListAgainstOracle(const sph::Domain& domain, double move) {
  const Real cutoff = Real(3e-6), skin = Real(0.6e-6);
  // The lattice shifted by −0.35 l: the first layer sits 0.15 ± 0.3 l from the low faces (some outside).
  sph::FluidState<Real> s = latticeState<Real>(11, 11, 11, kSpacing, 1.0, 0.3, 5);
  for (auto& xi : s.x) xi -= sph::Vec3T<Real>::Constant(Real(0.35 * kSpacing));
  sph::VerletList<Real> list;
  list.build(s.x, domain, cutoff, skin);
  ASSERT_NEAR(double(list.skin()), double(skin), 1e-12);  // the box is long enough for the whole skin

  // Move every particle by less than skin/2 (0.45 skin, random directions), then wrap as the solver does.
  Sampler rnd(9);
  int crossed = 0;
  std::vector<sph::Vec3T<Real>> x = s.x;
  for (auto& xi : x) {
    sph::Vec3T<Real> d(Real(rnd.symmetric()), Real(rnd.symmetric()), Real(rnd.symmetric()));
    xi += Real(move) * d.normalized();
    const sph::Vec3T<Real> before = xi;
    domain.wrap<Real>(xi);
    crossed += (xi != before);
  }
  // Slot positions: the images near the build positions.
  std::vector<sph::Vec3T<Real>> xs(x.size());
  for (std::size_t a = 0; a < x.size(); ++a) {
    xs[a] = list.image(a, x[list.order()[a]]);
    ASSERT_TRUE(list.fresh(a, xs[a])) << "slot " << a;
  }
  // Pairs as (i, j, d) with i < j, sorted.
  struct Pair {
    std::size_t i, j;
    sph::Vec3T<Real> d;
    bool operator<(const Pair& o) const { return i != o.i ? i < o.i : j < o.j; }
  };
  std::vector<Pair> oracle, found;
  sph::forEachPairBruteForce(x, domain, cutoff,
                             [&](std::size_t i, std::size_t j, const sph::Vec3T<Real>& d, Real) {
                               oracle.push_back({i, j, d});
                             });
  list.forEachPair(xs, [&](std::size_t a, std::size_t b, const sph::Vec3T<Real>& d, Real) {
    const std::size_t i = list.order()[a], j = list.order()[b];
    found.push_back(i < j ? Pair{i, j, d} : Pair{j, i, sph::Vec3T<Real>(-d)});
  });
  std::sort(oracle.begin(), oracle.end());
  std::sort(found.begin(), found.end());
  int duplicates = 0;
  for (std::size_t k = 1; k < found.size(); ++k) duplicates += !(found[k - 1] < found[k]);
  EXPECT_EQ(duplicates, 0);
  ASSERT_EQ(found.size(), oracle.size());
  // The sample is what it claims: tens of thousands of pairs, some particles across a periodic face.
  EXPECT_GT(oracle.size(), 20000u);
  if (domain.periodic[0]) {
    EXPECT_GT(crossed, 10);
  }
  // Separations: bit for bit unless a particle crossed a face (then the image is off by the rounding of ±L:
  // a few ε L).
  const double tol = 4.0 * double(std::numeric_limits<Real>::epsilon()) * domain.length().maxCoeff();
  for (std::size_t k = 0; k < oracle.size(); ++k) {
    ASSERT_TRUE(oracle[k].i == found[k].i && oracle[k].j == found[k].j)
        << "pair " << oracle[k].i << ", " << oracle[k].j << " missing";
    EXPECT_NEAR((found[k].d - oracle[k].d).template cast<double>().norm(), 0.0, tol);
  }
}

TYPED_TEST(VerletListOracle, HoldsEveryPairOfTheBruteForceOracleInAPeriodicBox) {
  checkListAgainstOracle<TypeParam>(periodicBox(11, 11, 11, kSpacing), 0.45 * 0.6e-6);
}

TYPED_TEST(VerletListOracle, HoldsEveryPairOfTheBruteForceOracleWithAnOpenAxis) {
  sph::Domain d = periodicBox(11, 11, 11, kSpacing);
  d.periodic[2] = false;  // open along z: particles may leave the box there
  d.hi[2] = 9e-6;         // and some start outside it
  checkListAgainstOracle<TypeParam>(d, 0.45 * 0.6e-6);
}

TEST(VerletListOracleFreshness, AParticleMovedBeyondHalfTheSkinIsNotFresh) {
  const sph::Domain d = periodicBox(12, 12, 12, kSpacing);
  sph::FluidState<double> s = latticeState<double>(12, 12, 12, kSpacing, 1.0, 0.3, 5);
  sph::VerletList<double> list;
  list.build(s.x, d, 3e-6, 0.6e-6);
  const std::size_t a = 100;
  const Eigen::Vector3d x0 = s.x[list.order()[a]];
  EXPECT_TRUE(list.fresh(a, list.image(a, x0 + Eigen::Vector3d(0.29e-6, 0, 0))));
  EXPECT_FALSE(list.fresh(a, list.image(a, x0 + Eigen::Vector3d(0.31e-6, 0, 0))));
  // A whole box length is the same particle: fresh.
  EXPECT_TRUE(list.fresh(a, list.image(a, x0 + Eigen::Vector3d(12e-6, 0, -12e-6))));
}

// --- The solver's fast path against the reference paths
// --------------------------------------------------------

/// The Morris viscosity under another type: FluidSolver's column form does not know it, so its fast path
/// runs the generic loop (Viscosity::acceleration per pair), which no registered viscosity uses any more.
struct MorrisThroughTheGenericLoop : kernels::MorrisViscosity {
  static constexpr std::string_view name = "morris_generic_loop";
};

template <class K, class V, class R>
struct SolverCase {
  using Kernel = K;
  using Viscosity = V;
  using Real = R;
};
// FastPathSlow and FastPathRunSlow (label `slow`): every kernel × viscosity × scalar. Default: the cubic
// spline and Wendland C2 with the Morris viscosity (the fused loop) and the cubic spline with the artificial
// viscosity (the generic loop), in both scalars; the runs over many steps with the cubic spline only (the
// reference loop is slow in a Debug build).
using AllSolverCases = mp::mp_rename<
    mp::mp_product<SolverCase, kernels::SmoothingKernels, kernels::Viscosities, kernels::Scalars>,
    ::testing::Types>;
using SolverCases = mp::mp_rename<
    mp::mp_append<mp::mp_product<SolverCase, mp::mp_list<kernels::CubicSpline, kernels::WendlandC2>,
                                 mp::mp_list<kernels::MorrisViscosity>, kernels::Scalars>,
                  mp::mp_product<SolverCase, mp::mp_list<kernels::CubicSpline>,
                                 mp::mp_list<kernels::ArtificialViscosityLiggghts>, kernels::Scalars>,
                  mp::mp_list<SolverCase<kernels::CubicSpline, MorrisThroughTheGenericLoop, double>>>,
    ::testing::Types>;
using RunCases =
    ::testing::Types<SolverCase<kernels::CubicSpline, kernels::MorrisViscosity, double>,
                     SolverCase<kernels::CubicSpline, kernels::MorrisViscosity, float>,
                     SolverCase<kernels::CubicSpline, kernels::ArtificialViscosityLiggghts, double>>;
struct SolverCaseNames {
  template <class T>
  static std::string GetName(int) {
    return std::string(kernels::nameOf<typename T::Kernel>()) + "_" +
           std::string(kernels::nameOf<typename T::Viscosity>()) + "_" +
           std::string(kernels::nameOf<typename T::Real>());
  }
};

/// A jittered lattice with random velocities of `speed` per component on top of a uniform drift (which
/// viscosity does not damp: it carries particles across the faces).
template <class Case>
auto makeSolver(double speed, sph::PairSearch search,
                const Eigen::Vector3d& drift = Eigen::Vector3d::Zero()) {
  using Solver = sph::FluidSolver<typename Case::Kernel, kernels::TaitEos, typename Case::Viscosity,
                                  typename Case::Real>;
  using Real = typename Case::Real;
  const int n = minimumSites<typename Case::Kernel>();
  sph::FluidState<Real> s = latticeState<Real>(n, n, n, kSpacing, PaperFluid::rho0, 0.15, 21);
  // Shifted by +0.4 l: the last layer sits 0.1 ± 0.15 l below the high faces (some beyond, wrapped by the
  // constructor), so that the drift carries particles across within a few steps.
  for (auto& xi : s.x) xi += sph::Vec3T<Real>::Constant(Real(0.4 * kSpacing));
  Sampler rnd(22);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.v[i] =
        Real(speed) * sph::Vec3T<Real>(Real(rnd.symmetric()), Real(rnd.symmetric()), Real(rnd.symmetric())) +
        drift.cast<Real>();
    s.rho[i] = Real(PaperFluid::rho0 * (1.0 + 2e-3 * rnd.symmetric()));
  }
  sph::FluidParams p = PaperFluid::params(kSpacing);
  p.gravity = Eigen::Vector3d(0, 0, -9.81);
  typename Case::Viscosity::Params visc{};
  if constexpr (std::is_base_of_v<kernels::MorrisViscosity, typename Case::Viscosity>)
    visc.eta = PaperFluid::eta;
  Solver solver(p, visc, periodicBox(n, n, n, kSpacing), s);
  solver.setPairSearch(search);
  solver.computeRates();
  return solver;
}

template <class Real>
double largestNorm(const std::vector<sph::Vec3T<Real>>& v) {
  double m = 0;
  for (const auto& x : v) m = std::max(m, x.template cast<double>().norm());
  return m;
}
template <class Real>
double largestAbs(const std::vector<Real>& v) {
  double m = 0;
  for (Real x : v) m = std::max(m, std::abs(double(x)));
  return m;
}

/// max_i |a_i − b_i| / max_i |b_i|, for vectors and scalars.
template <class Real>
double relativeDifference(const std::vector<sph::Vec3T<Real>>& a, const std::vector<sph::Vec3T<Real>>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).template cast<double>().norm());
  return d / largestNorm(b);
}
template <class Real>
double relativeDifference(const std::vector<Real>& a, const std::vector<Real>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(double(a[i]) - double(b[i])));
  return d / largestAbs(b);
}

template <class T>
class FastPath : public ::testing::Test {};
TYPED_TEST_SUITE(FastPath, SolverCases, SolverCaseNames);
template <class T>
class FastPathSlow : public ::testing::Test {};
TYPED_TEST_SUITE(FastPathSlow, AllSolverCases, SolverCaseNames);

// After construction and after one step: the same accelerations and density rates to 1e-12 (double) of their
// largest magnitude — the criterion; the sums are the same terms in another order, each rounded to ε,
// ~10² terms per particle: 1e-14 expected — and 1e-5 in float (10² × ε_float = 6e-6). Equal pair counts.
DEMSPH_TYPED_TEST_AND_SLOW(FastPath, RatesEqualTheReferencePathsAfterOneStep) {
  using Real = typename TypeParam::Real;
  const double tol = std::is_same_v<Real, double> ? 1e-12 : 1e-5;
  auto fast = makeSolver<TypeParam>(1.0, sph::PairSearch::verletList);
  auto cells = makeSolver<TypeParam>(1.0, sph::PairSearch::cellList);
  auto brute = makeSolver<TypeParam>(1.0, sph::PairSearch::bruteForce);
  const double dt = 0.5 * brute.limits().min();
  double worst = 0;
  for (int step = 0; step < 2; ++step) {
    SCOPED_TRACE(step == 0 ? "after construction" : "after one step");
    for (auto* ref : {&cells, &brute}) {
      EXPECT_EQ(fast.pairCount(), ref->pairCount());
      const double da = relativeDifference(fast.state().a, ref->state().a);
      const double dr = relativeDifference(fast.state().drho, ref->state().drho);
      EXPECT_NEAR(da, 0.0, tol);
      EXPECT_NEAR(dr, 0.0, tol);
      EXPECT_NEAR(relativeDifference(fast.state().rho, ref->state().rho), 0.0, tol);
      // p = B (ρ/ρ0 − 1) with |ρ/ρ0 − 1| ≈ 2e-3 here: the rounding of ρ (ε) becomes ε / 2e-3 of p.
      EXPECT_NEAR(relativeDifference(fast.state().p, ref->state().p), 0.0, 1e3 * tol);
      worst = std::max({worst, da, dr});
    }
    fast.step(dt);
    cells.step(dt);
    brute.step(dt);
  }
  RecordProperty("largest_relative_difference", sci(worst));
  EXPECT_GT(fast.pairCount(),
            50 * fast.state().size() / 2);  // the sample holds the pairs it should (h = 1.5 l)
}

// A run of 8 steps with random velocities of 10 m/s on a drift of (30, 20, 10) m/s (Mach 0.4): particles
// cross the periodic faces and the fast path rebuilds its list; the states stay those of the reference loop
// (the cellList path, itself equal to the oracle's after one step above), particle for particle. The
// difference grows from round-off through the dynamics; tolerance 1e-9 of the largest magnitude in double,
// 1e-4 in float (measured: 5e-15 and 2e-6).
template <class T>
class FastPathRun : public ::testing::Test {};
TYPED_TEST_SUITE(FastPathRun, RunCases, SolverCaseNames);
template <class T>
class FastPathRunSlow : public ::testing::Test {};
TYPED_TEST_SUITE(FastPathRunSlow, AllSolverCases, SolverCaseNames);

DEMSPH_TYPED_TEST_AND_SLOW(FastPathRun, RunWithRebuildsAndFaceCrossingsMatchesTheReferenceLoop) {
  using Real = typename TypeParam::Real;
  const double tol = std::is_same_v<Real, double> ? 1e-9 : 1e-4;
  const Eigen::Vector3d drift(30.0, 20.0, 10.0);
  auto fast = makeSolver<TypeParam>(10.0, sph::PairSearch::verletList, drift);
  auto brute = makeSolver<TypeParam>(10.0, sph::PairSearch::cellList, drift);
  const double dt = 0.5 * brute.limits().min();
  const std::size_t buildsBefore = fast.listBuilds();
  const auto x0 = fast.state().x;
  for (int n = 0; n < 8; ++n) {
    fast.step(dt);
    brute.step(dt);
  }
  // The run is what it claims: rebuilds, and particles that crossed a face (moved by more than half the box).
  EXPECT_GT(fast.listBuilds(), buildsBefore + 1);
  int crossed = 0;
  for (std::size_t i = 0; i < x0.size(); ++i)
    crossed += ((fast.state().x[i] - x0[i]).template cast<double>().cwiseAbs().maxCoeff() > 5e-6);
  EXPECT_GT(crossed, 10);
  // Positions compared as separations from the oracle's, through the minimum image.
  double dx = 0;
  for (std::size_t i = 0; i < x0.size(); ++i)
    dx = std::max(
        dx, double(fast.domain().template minimumImage<Real>(fast.state().x[i] - brute.state().x[i]).norm()));
  EXPECT_NEAR(dx / kSpacing, 0.0, tol);
  EXPECT_NEAR(relativeDifference(fast.state().v, brute.state().v), 0.0, tol);
  EXPECT_NEAR(relativeDifference(fast.state().rho, brute.state().rho), 0.0, tol);
  EXPECT_NEAR(relativeDifference(fast.state().a, brute.state().a), 0.0, tol);
  RecordProperty("position_difference_over_l", sci(dx / kSpacing));
  RecordProperty("velocity_difference", sci(relativeDifference(fast.state().v, brute.state().v)));
}

// Determinism: the same run twice gives the same state, bit for bit.
DEMSPH_TYPED_TEST_AND_SLOW(FastPath, RunIsDeterministic) {
  const Eigen::Vector3d drift(30.0, 20.0, 10.0);
  auto first = makeSolver<TypeParam>(10.0, sph::PairSearch::verletList, drift);
  auto second = makeSolver<TypeParam>(10.0, sph::PairSearch::verletList, drift);
  const double dt = 0.5 * first.limits().min();
  for (int n = 0; n < 4; ++n) {
    first.step(dt);
    second.step(dt);
  }
  EXPECT_EQ(first.state().x, second.state().x);
  EXPECT_EQ(first.state().v, second.state().v);
  EXPECT_EQ(first.state().rho, second.state().rho);
}

// Threads: the same run on one and on two threads gives the same state bit for bit, on the fast path and on
// the cell-list reference path (both sum their pairs in chunks, in chunk order: fluid_solver.hpp). The scene
// has more than one chunk, so that two threads do share the work.
TYPED_TEST(FastPath, RunIsTheSameOnOneAndTwoThreads) {
  const Eigen::Vector3d drift(30.0, 20.0, 10.0);
  for (sph::PairSearch search : {sph::PairSearch::verletList, sph::PairSearch::cellList}) {
    SCOPED_TRACE(search == sph::PairSearch::verletList ? "verletList" : "cellList");
    auto runOn = [&](int threads) {
      const sph::ScopedThreads use(threads);
      auto solver = makeSolver<TypeParam>(10.0, search, drift);
      const double dt = 0.5 * solver.limits().min();
      for (int n = 0; n < 4; ++n) solver.step(dt);
      if (search == sph::PairSearch::verletList) {
        EXPECT_GT(solver.verletList().chunks().size(), 1u);
      }
      return solver;
    };
    const auto one = runOn(1);
    const auto two = runOn(2);
    EXPECT_EQ(one.state().x, two.state().x);
    EXPECT_EQ(one.state().v, two.state().v);
    EXPECT_EQ(one.state().rho, two.state().rho);
    EXPECT_EQ(one.state().a, two.state().a);
    EXPECT_EQ(one.state().drho, two.state().drho);
  }
}

}  // namespace
}  // namespace demsph::verification
