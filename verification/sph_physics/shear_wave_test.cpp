// Decay of a periodic shear wave under the Morris viscosity (Nassauer, Liedke & Kuna 2016, Eqs. 18–19,
// doi 10.1007/s40571-015-0097-9; Morris, Fox & Zhu 1997, doi 10.1006/jcph.1997.5776, whose test this is).
//
// A fully periodic box, u_x = U sin(k z), no walls, PEG300 (ρ0 = 1130 kg/m³, η = 0.09 Pa s, B = 1e7 Pa, χ =
// 1, h = 1.5 l), U = 0.01 m/s (Mach 1e-4), wavelength λ = 20 µm, run until the continuum amplitude has
// decayed to e^-1. The continuum solution is U exp(−ν k² t). The box is thin in x and y (nothing varies
// there) but holds 3 cells of the cell list along every axis. The amplitude is the least-squares projection
// of v_x on sin(k z).
//
// Three statements:
//  * the solver does what the discrete method prescribes: on the lattice the Morris term maps sin(k z) onto
//    itself with the rate λ_d(k) of a plain lattice sum (sph_scenes.hpp), and the integrator multiplies the
//    mode by the two-step recursion of ViscousModeIntegrator; the measured amplitude equals that prediction;
//  * the method converges: the error against the continuum falls with resolution. At fixed h/l = 1.5 it falls
//    at second order (the kernel's smoothing error, O((kh)²)) down to a plateau e∞ that no resolution removes
//    (the lattice sum's k → 0 limit: the discrete second moment of the kernel at h = 1.5 l and Morris's
//    0.01 h²); the observed order of the raw error and of the error above the plateau are computed here;
//  * the target, error < 2 % at >= 20 particles per wavelength: the cubic spline meets it at 20
//    (1.6 %), Wendland C2 and the quintic spline only at 40 (2.5 %, 3.2 % at 20; 1.3 %, 1.2 % at 40, `slow`).
// Kernels: all three in double, the cubic spline and Wendland C2 also in float (the quintic in float in
// the suites *Slow, label `slow`, which also run 40 particles per wavelength). A run is made once per process
// and shared by the tests that read it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "kernels/registry.hpp"
#include "sph/fluid_solver.hpp"
#include "sph_physics/sph_scenes.hpp"
#include "sph_physics/sph_test_support.hpp"

namespace demsph::verification {
namespace {

/// Each run once per process (several tests read the same run).
template <class Kernel, class Real>
const ShearWaveResult& runShearWave(int perWavelength) {
  static std::map<int, ShearWaveResult> cache;
  auto it = cache.find(perWavelength);
  if (it == cache.end()) it = cache.emplace(perWavelength, shearWave<Kernel, Real>(perWavelength)).first;
  return it->second;
}

/// The resolution-independent part of the error (k → 0 of the lattice sum), as an amplitude error at e^-1.
template <class Kernel>
double latticePlateau() {
  const double l = 1e-6, nu = PaperFluid::eta / PaperFluid::rho0;
  const double k = 2.0 * std::numbers::pi / (1e4 * l);  // 10⁴ particles per wavelength
  const double ratio = morrisLatticeDecayRate<Kernel>(Eigen::Vector3d(0, 0, k), l, nu) / (nu * k * k);
  return std::exp(-ShearWaveScene::decay * (ratio - 1.0)) - 1.0;
}

template <class T>
class ShearWave : public ::testing::Test {};
TYPED_TEST_SUITE(ShearWave, KernelDoubleCubicFloatCases, KernelScalarNames);
template <class T>
class ShearWaveSlow : public ::testing::Test {};
TYPED_TEST_SUITE(ShearWaveSlow, KernelScalarCases, KernelScalarNames);

// The measured amplitude is the discrete method's: the lattice sum of the Morris term times the integrator's
// recursion. Tolerance: double 1e-6 — the layers slide by U t ≈ 1e-3 l during the run, which changes the
// lattice sum at second order (the rate is even in the shift), ~1e-6 (measured: below 2e-9); float 1e-5 — the
// positions carry ε_float · L ≈ 1e-6 l of rounding, the weights and the updates 6e-8 each over 16–37 steps
// (measured: below 4e-7).
DEMSPH_TYPED_TEST_AND_SLOW(ShearWave, AmplitudeFollowsTheLatticeSumOfTheMorrisOperator) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  const double tol = std::is_same_v<Real, double> ? 1e-6 : 1e-5;
  std::vector<int> resolutions = {10, 20};
  if (slowRun()) resolutions.push_back(40);
  for (int perWavelength : resolutions) {
    SCOPED_TRACE("particles per wavelength " + std::to_string(perWavelength));
    const ShearWaveResult r = runShearWave<Kernel, Real>(perWavelength);
    EXPECT_NEAR(r.measured / r.predicted - 1.0, 0.0, tol);
    // The wave stays a sine along x: other components (RMS, relative to the amplitude) below 1e-5, ten times
    // the sliding layers' second-order effect (measured: below 1.3e-6).
    EXPECT_NEAR(r.shapeResidual, 0.0, 1e-5);
    RecordProperty("error_vs_continuum_" + std::to_string(perWavelength), sci(r.error()));
    RecordProperty("vs_lattice_sum_" + std::to_string(perWavelength), sci(r.measured / r.predicted - 1.0));
    RecordProperty("shape_residual_" + std::to_string(perWavelength), sci(r.shapeResidual));
  }
}

// The error against exp(−ν k² t) falls with resolution, at second order above the lattice plateau e∞.
// Stated ranges: the raw order between 0.5 and 2.5 (positive; the plateau, of either sign, bends it: 2.1 for
// the cubic spline, 1.5 for Wendland C2, 1.8 for the quintic from 10 to 20 per wavelength); above the plateau
// 2 ± 0.3 (the (kh)⁴ term is up to 1/5 of the (kh)² term at 10 per wavelength, kh = 0.94).
template <class T>
class ShearWaveConvergence : public ::testing::Test {};
TYPED_TEST_SUITE(ShearWaveConvergence, KernelDoubleCases, KernelScalarNames);
template <class T>
class ShearWaveConvergenceSlow : public ::testing::Test {};
TYPED_TEST_SUITE(ShearWaveConvergenceSlow, KernelDoubleCases, KernelScalarNames);

DEMSPH_TYPED_TEST_AND_SLOW(ShearWaveConvergence, ErrorFallsAtSecondOrderToTheLatticePlateau) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  std::vector<int> resolutions = {10, 20};
  if (slowRun()) resolutions.push_back(40);
  std::vector<double> errors;
  for (int n : resolutions) errors.push_back(runShearWave<Kernel, Real>(n).error());
  const double plateau = latticePlateau<Kernel>();
  for (std::size_t i = 0; i + 1 < resolutions.size(); ++i) {
    SCOPED_TRACE("from " + std::to_string(resolutions[i]) + " to " + std::to_string(resolutions[i + 1]) +
                 " per wavelength: errors " + sci(errors[i]) + ", " + sci(errors[i + 1]) + ", plateau " +
                 sci(plateau));
    const double ratio = double(resolutions[i + 1]) / resolutions[i];
    const double order = std::log(errors[i] / errors[i + 1]) / std::log(ratio);
    const double orderAbove = std::log((errors[i] - plateau) / (errors[i + 1] - plateau)) / std::log(ratio);
    EXPECT_GT(order, 0.5);
    EXPECT_LT(order, 2.5);
    EXPECT_NEAR(orderAbove, 2.0, 0.3);
    RecordProperty("order_" + std::to_string(resolutions[i]) + "_" + std::to_string(resolutions[i + 1]),
                   sci(order));
    RecordProperty(
        "order_above_plateau_" + std::to_string(resolutions[i]) + "_" + std::to_string(resolutions[i + 1]),
        sci(orderAbove));
  }
}

// The target, error < 2 % at 20 particles per wavelength: met by the cubic spline (1.6 %); not by
// Wendland C2 (2.5 %) and the quintic spline (3.2 %), and that is the discrete method's error, not the
// code's: the prediction of the lattice sum through the integrator (independent of the solver's loops) is
// above 2 % there. Asserted for every kernel, two-sided:
//   - the measured error against the continuum equals the lattice prediction's, within 1e-6 of the
//     amplitude (AmplitudeFollowsTheLatticeSum...'s tolerance in double): a solver that did better or worse
//     than the discrete method fails;
//   - the lattice prediction's error is where it was measured (stated per kernel below: 1.6066 %, 3.2057 %,
//     2.4943 %), within 0.05 % of the amplitude (a tenth of the gap between the 2 % target and Wendland's
//     2.49 %; the measured values are deterministic): a kernel or integrator change that moves it either way
//     fails, and the number is re-measured and restated;
//   - and the cubic spline meets the 2 % target.
template <class Kernel>
constexpr double latticeErrorAt20() {
  if constexpr (std::is_same_v<Kernel, kernels::CubicSpline>) {
    return 0.016066;
  } else if constexpr (std::is_same_v<Kernel, kernels::WendlandC2>) {
    return 0.024943;
  } else if constexpr (std::is_same_v<Kernel, kernels::QuinticSpline>) {
    return 0.032057;
  } else {
    static_assert(sizeof(Kernel) == 0, "a new kernel: measure its lattice error at 20 per wavelength");
    return 0.0;
  }
}

TYPED_TEST(ShearWaveConvergence, TwentyPerWavelengthAgainstTheTwoPercentTarget) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  const ShearWaveResult& r = runShearWave<Kernel, Real>(20);
  this->RecordProperty("error_20", sci(r.error()));
  const double lattice = r.predicted / r.continuum - 1.0;
  std::printf("[shear wave 20/λ] %s: error %.6e, lattice prediction %.6e\n", kernels::nameOf<Kernel>().data(),
              r.error(), lattice);
  EXPECT_NEAR(r.error(), lattice, 1e-6);
  EXPECT_NEAR(lattice, latticeErrorAt20<Kernel>(), 5e-4);
  if constexpr (std::is_same_v<Kernel, kernels::CubicSpline>) {
    EXPECT_NEAR(r.error(), 0.0, 0.02);  // the target
  }
}

// At 40 particles per wavelength every kernel meets the target.
TYPED_TEST(ShearWaveConvergenceSlow, ErrorBelowTwoPercentAtFortyPerWavelength) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  const double e = runShearWave<Kernel, Real>(40).error();
  this->RecordProperty("error_40", sci(e));
  EXPECT_NEAR(e, 0.0, 0.02);  // the target
}

}  // namespace
}  // namespace demsph::verification
