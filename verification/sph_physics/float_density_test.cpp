// The density of a float run keeps the slow changes of a weakly compressible flow (FluidSolver::addDensity,
// reference/sph/fluid_solver.hpp). A standing sound wave u_x = U sin(2π x/L) in a periodic box of PEG300 at
// Mach ~1e-5: the half-step increments ½ dt dρ/dt (~4e-4 kg/m³) are a few half-ulps of ρ ≈ 1130 kg/m³
// (half-ulp 6.1e-5) in float, so a plain float sum rounds every one of them. The density deviation δρ = ρ −
// ρ0 of the float run must follow the double run's: relative L2 difference below 2 % after 60 steps (what
// float leaves after compensation: ρ is still stored to 1 ulp = 1.2e-4 kg/m³ of a δρ of ~7e-3, ≤ 1.8 %, and
// the pressure is computed from that). Measured: 0.42 %; 13.6 % with the plain sum.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernels/registry.hpp"
#include "sph/fluid_solver.hpp"
#include "sph_physics/sph_scenes.hpp"

namespace demsph::verification {
namespace {

constexpr int kSteps =
    60;  // t ≈ 1e-7 s: a third of a sound period, before the viscosity (ν k² t ≈ 0.3) damps it

template <class Real>
std::vector<double> densityDeviation(int steps, double U) {
  using Solver = sph::FluidSolver<kernels::CubicSpline, kernels::TaitEos, kernels::MorrisViscosity, Real>;
  const double l = 1e-6;
  const int nx = 32, n = minimumSites<kernels::CubicSpline>();
  sph::FluidState<Real> s = latticeState<Real>(nx, n, n, l, PaperFluid::rho0);
  const double L = nx * l;
  for (std::size_t i = 0; i < s.size(); ++i)
    s.v[i] = sph::Vec3T<Real>(Real(U * std::sin(2 * std::numbers::pi * double(s.x[i].x()) / L)), 0, 0);
  Solver solver(PaperFluid::params(l), {PaperFluid::eta}, periodicBox(nx, n, n, l), s);
  const double dt = 0.5 * solver.limits().min();
  for (int k = 0; k < steps; ++k) solver.step(dt);
  std::vector<double> d;
  for (Real r : solver.state().rho) d.push_back(double(r) - PaperFluid::rho0);
  return d;
}

TEST(FloatDensity, SlowCompressionIsNotLostToRounding) {
  const double U = 1e-3;  // m/s: Mach 1e-5
  const std::vector<double> dd = densityDeviation<double>(kSteps, U), df = densityDeviation<float>(kSteps, U);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < dd.size(); ++i) {
    num += (df[i] - dd[i]) * (df[i] - dd[i]);
    den += dd[i] * dd[i];
  }
  const double rel = std::sqrt(num / den);
  std::cout << "float vs double density deviation: relative L2 difference " << rel << ", rms δρ "
            << std::sqrt(den / double(dd.size())) << " kg/m³\n";
  EXPECT_GT(std::sqrt(den / double(dd.size())),
            1e-3);  // the wave compresses the fluid by far more than an ulp
  EXPECT_LT(rel, 0.02);
}

}  // namespace
}  // namespace demsph::verification
