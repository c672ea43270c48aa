// The equation of state inside the solver, without hydrostatics: a uniformly compressed periodic lattice
// (ρ = 1.01 ρ0 everywhere, every particle moving with the same velocity) has
//  * p = p_EOS(ρ) at every particle: Tait p = B((ρ/ρ0)^χ − 1) (Nassauer, Liedke & Kuna 2016, Eq. 17),
//    χ = 7 and χ = 1, and the linear p = c² (ρ − ρ0), against the closed forms evaluated here;
//  * zero acceleration: the pressure terms (Eq. 15) of the pairs b and −b of the symmetric lattice cancel, to
//    round-off relative to the sum of their magnitudes m (2p/ρ²) Σ_b |∇W_ab| (a lattice sum done here);
//  * zero density rate: v_ab = 0 exactly (Eq. 16), and so is the viscous term.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kernels/registry.hpp"
#include "sph/fluid_solver.hpp"
#include "sph_physics/sph_scenes.hpp"
#include "sph_physics/sph_test_support.hpp"

namespace demsph::verification {
namespace {

constexpr double kSpacing = 1e-6;
constexpr double kCompression = 1.01;  // ρ / ρ0

/// Σ_b |∇_a W_ab| over the lattice neighbours of a site [1/m⁴].
template <class Kernel>
double gradientMagnitudeSum(double spacing, double h) {
  const int reach = static_cast<int>(std::ceil(Kernel::support * h / spacing)) + 1;
  double sum = 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k) {
        const double r = spacing * std::sqrt(double(i * i + j * j + k * k));
        if (r > 0 && r < Kernel::support * h) sum += std::abs(kernels::kernelDWdr<Kernel>(r, h));
      }
  return sum;
}

template <class T>
class CompressedLattice : public ::testing::Test {};
TYPED_TEST_SUITE(CompressedLattice, KernelScalarCases, KernelScalarNames);

template <class Kernel, class Real, class Eos>
void checkCompressedLattice(double chi, const std::string& label) {
  SCOPED_TRACE(label);
  const int n = minimumSites<Kernel>();
  sph::FluidState<Real> s = latticeState<Real>(n, n, n, kSpacing, kCompression * PaperFluid::rho0);
  for (auto& v : s.v) v = sph::Vec3T<Real>(Real(0.3), Real(-0.2), Real(0.1));
  sph::FluidParams p = PaperFluid::params(kSpacing);
  p.eos.chi = chi;
  sph::FluidSolver<Kernel, Eos, kernels::MorrisViscosity, Real> solver(p, {PaperFluid::eta},
                                                                       periodicBox(n, n, n, kSpacing), s);
  const auto& st = solver.state();
  const double rho = double(Real(kCompression * PaperFluid::rho0));  // the density as stored
  const double expected = std::is_same_v<Eos, kernels::LinearEos>
                              ? chi * p.eos.B / p.eos.rho0 * (rho - p.eos.rho0)
                              : p.eos.B * (std::pow(rho / p.eos.rho0, chi) - 1.0);
  // Pressure: double 1e-14 relative (a power and a subtraction, p is 1–7 % of B: the cancellation costs 10²;
  // measured 0); float 2e-5 (ε_float = 6e-8 on ρ/ρ0, times χ for the power, over p/B ≈ 0.01–0.07: 6e-6;
  // measured 5e-6).
  const double tolP = std::is_same_v<Real, double> ? 1e-14 : 2e-5;
  // Acceleration: zero to round-off relative to the pair terms' magnitude sum, a random walk of ~10²
  // roundings, √(10²) ε of it: 2e-15 in double, 6e-7 in float; tolerances 1e-14 and 3e-6 (measured 8e-16,
  // 4e-7).
  const double scaleA =
      double(st.mass) * 2.0 * expected / (rho * rho) * gradientMagnitudeSum<Kernel>(kSpacing, solver.h());
  const double tolA = std::is_same_v<Real, double> ? 1e-14 : 3e-6;
  double worstP = 0, worstA = 0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    worstP = std::max(worstP, std::abs(double(st.p[i]) / expected - 1.0));
    worstA = std::max(worstA, st.a[i].template cast<double>().norm() / scaleA);
    ASSERT_EQ(st.drho[i], Real(0)) << "particle " << i;  // v_ab = 0 bit for bit
  }
  EXPECT_NEAR(worstP, 0.0, tolP);
  EXPECT_NEAR(worstA, 0.0, tolA);
  ::testing::Test::RecordProperty(label + "_pressure_rel_error", sci(worstP));
  ::testing::Test::RecordProperty(label + "_acceleration_over_scale", sci(worstA));
}

TYPED_TEST(CompressedLattice, HasTheEquationOfStatePressureAndNoForce) {
  using Kernel = typename TypeParam::Kernel;
  using Real = typename TypeParam::Real;
  checkCompressedLattice<Kernel, Real, kernels::TaitEos>(7.0, "tait_chi7");
  checkCompressedLattice<Kernel, Real, kernels::TaitEos>(1.0, "tait_chi1");
  checkCompressedLattice<Kernel, Real, kernels::LinearEos>(1.0, "linear");
}

}  // namespace
}  // namespace demsph::verification
