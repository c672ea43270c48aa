// The analytic references of verification/analytic (couette.hpp, stokes.hpp) against independent values: a
// Crank–Nicolson finite-difference solution of the start-up Couette problem, Boost.Math quadrature, the two
// equivalent series forms against each other, the geometry library's icosahedron, Ewald's lattice sum, the
// published forms of Stokes' and Hasimoto's laws, bounds by inclusion, and numbers computed by hand from the
// cases' data (docs/method.md §5).
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "analytic/couette.hpp"
#include "analytic/stokes.hpp"
#include "geometry/shapes.hpp"

namespace demsph::analytic {
namespace {

// ---- an independent solver: Crank–Nicolson for u_t = u_ηη on η ∈ [0, 1], u(0) = 0, u(1) = 1, u(η, 0) = 0
// -------

/// Dimensionless (η = y/s, τ = νt/s², u/V) finite-difference solution on `cells` cells, time step dτ = dη/4.
/// The first step is taken as four backward-Euler quarter steps (Rannacher 1984 start-up): plain
/// Crank–Nicolson does not damp the high-wavenumber content of the step at η = 1 and would ring for the whole
/// run; the implicit start keeps the scheme second order in dτ. Returns the node values at each requested
/// time (multiples of dτ).
struct FdSolution {
  double dx = 0.0;
  std::vector<std::vector<double>> u;  ///< u[time index][node 0..cells]
};

FdSolution crankNicolsonCouette(int cells, const std::vector<double>& times) {
  const double dx = 1.0 / cells, dt = dx / 4.0;
  std::vector<double> u(static_cast<std::size_t>(cells) + 1, 0.0);
  u.back() = 1.0;  // the moving plate from τ = 0+
  // One θ-step of length h: (1 − θ h D) u_new = (1 + (1 − θ) h D) u_old, D the 3-point Laplacian; Thomas
  // algorithm.
  const int m = cells - 1;  // interior unknowns
  std::vector<double> rhs(static_cast<std::size_t>(m)), c(static_cast<std::size_t>(m));
  auto step = [&](double h, double theta) {
    const double r = h / (dx * dx);
    for (int i = 1; i <= m; ++i) rhs[i - 1] = u[i] + (1.0 - theta) * r * (u[i - 1] - 2.0 * u[i] + u[i + 1]);
    rhs[m - 1] += theta * r * u[cells];  // Dirichlet values at the new time (u[0] = 0)
    const double diag = 1.0 + 2.0 * theta * r, off = -theta * r;
    c[0] = off / diag;
    rhs[0] /= diag;
    for (int i = 1; i < m; ++i) {
      const double denom = diag - off * c[i - 1];
      c[i] = off / denom;
      rhs[i] = (rhs[i] - off * rhs[i - 1]) / denom;
    }
    for (int i = m - 2; i >= 0; --i) rhs[i] -= c[i] * rhs[i + 1];
    for (int i = 1; i <= m; ++i) u[i] = rhs[i - 1];
  };
  FdSolution out{dx, {}};
  long done = 0;
  for (double t : times) {
    const long target = std::lround(t / dt);
    for (; done < target; ++done) {
      if (done == 0) {
        for (int q = 0; q < 4; ++q) step(dt / 4.0, 1.0);
      } else {
        step(dt, 0.5);
      }
    }
    out.u.push_back(u);
  }
  return out;
}

/// F/F∞ from an FD solution: the one-sided second-order wall gradient (−3u₀ + 4u₁ − u₂)/(2dη), u₀ = 0.
double wallGradient(const std::vector<double>& u, double dx) {
  return (4.0 * u[1] - u[2]) / (2.0 * dx);
}

// Output times τ = νt/s²: from a boundary layer 0.07 s thick to within 0.3 % of steady; multiples of dτ at
// both resolutions. τ99 = ln(200)/π² = 0.537.
const std::vector<double> kTimes = {0.005, 0.02, 0.1, 0.3, 0.6};

// s = 10 µm, ν = η/ρ of PEG300 (method.md §5), V = 5 m/s (v/s = 0.5 µs⁻¹).
const StartupCouette kCouette{10e-6, 5.0, 0.09 / 1130.0};

TEST(StartupCouette, VelocityMatchesCrankNicolsonToItsTruncationError) {
  const FdSolution coarse = crankNicolsonCouette(400, kTimes), fine = crankNicolsonCouette(800, kTimes);
  for (std::size_t it = 0; it < kTimes.size(); ++it) {
    const double t = kTimes[it] * kCouette.diffusionTime();
    double errCoarse = 0.0, errFine = 0.0, richardson = 0.0;
    for (int j = 0; j <= 400; ++j) {
      const double exact = kCouette.velocity(j * coarse.dx * kCouette.gap, t) / kCouette.plateSpeed;
      const double uc = coarse.u[it][static_cast<std::size_t>(j)],
                   uf = fine.u[it][static_cast<std::size_t>(2 * j)];
      errCoarse = std::max(errCoarse, std::abs(exact - uc));
      errFine = std::max(errFine, std::abs(exact - uf));
      // Richardson: for a second-order scheme the coarse error is (4/3)(u_coarse − u_fine) + O(dη⁴).
      richardson = std::max(richardson, 4.0 / 3.0 * std::abs(uc - uf));
    }
    SCOPED_TRACE(testing::Message() << "tau = " << kTimes[it] << ": |series - FD400| = " << errCoarse
                                    << ", |series - FD800| = " << errFine << ", Richardson estimate "
                                    << richardson);
    // The FD truncation error at 400 cells is the estimate from halving the grid; the series matches the FD
    // solution to that estimate, within 25 % (the O(dη⁴) remainder of the estimate), and the error falls 4×
    // per halving (second order: the series is the FD solution's limit, not just close to it).
    EXPECT_LE(errCoarse, 1.25 * richardson);
    EXPECT_GE(errCoarse, 0.75 * richardson);
    EXPECT_NEAR(errCoarse / errFine, 4.0, 0.5);
    // And the FD solution is an accurate one (a bound on the claim's strength): 2.8e-4 at τ = 0.005, where
    // the layer next to the moving plate is 28 cells thick, below 1e-5 from τ = 0.02 on.
    EXPECT_LE(richardson, 5e-4);
  }
}

TEST(StartupCouette, FixedPlateForceMatchesFiniteDifferenceWallGradient) {
  const FdSolution coarse = crankNicolsonCouette(400, kTimes), fine = crankNicolsonCouette(800, kTimes);
  for (std::size_t it = 0; it < kTimes.size(); ++it) {
    const double exact = kCouette.forceRatio(kTimes[it] * kCouette.diffusionTime());
    const double gc = wallGradient(coarse.u[it], coarse.dx), gf = wallGradient(fine.u[it], fine.dx);
    const double richardson = 4.0 / 3.0 * std::abs(gc - gf);
    SCOPED_TRACE(testing::Message() << "tau = " << kTimes[it] << ": F/Finf = " << exact << ", FD400 " << gc
                                    << ", FD800 " << gf);
    // Tolerance: the wall gradient is second order in dη (one-sided 3-point formula on a second-order
    // solution), so its error at 400 cells is the Richardson estimate; 25 % slack, and a floor of 1e-12 for
    // τ = 0.005, where F/F∞ = 3e-20 and both FD gradients are rounding-level.
    EXPECT_LE(std::abs(exact - gc), 1.25 * richardson + 1e-12);
    EXPECT_LE(std::abs(exact - gf), 0.25 * 1.25 * richardson + 1e-12);
    EXPECT_LE(richardson, 1e-4);
  }
}

TEST(StartupCouette, ShortAndLongTimeFormsAgree) {
  // The Fourier and image series are the same function (Jacobi's imaginary transformation); each is summed to
  // a tail below 1e-13, so they agree to 1e-12 up to rounding (alternating sums of O(1) terms: ~1e-15 √N).
  for (double tau : {1e-4, 1e-3, 0.01, 0.05, 0.1, 1.0 / std::numbers::pi, 0.5, 1.0, 3.0}) {
    SCOPED_TRACE(testing::Message() << "tau = " << tau);
    EXPECT_NEAR(couette::forceRatioFourier(tau), couette::forceRatioImages(tau), 1e-12);
    for (double eta : {0.0, 0.1, 0.37, 0.5, 0.9, 0.999, 1.0}) {
      EXPECT_NEAR(couette::velocityFourier(eta, tau), couette::velocityImages(eta, tau), 1e-12);
    }
    for (auto [e0, e1] : {std::pair{0.0, 0.05}, {0.3, 0.4}, {0.9, 1.0}, {0.0, 1.0}, {0.5, 0.5001}}) {
      // 1e-11: the image form's bin mean divides a difference of G by η1 − η0, losing ε√τ/(η1 − η0) — 2e-12
      // for the 1e-4 wide bin at τ = 3, far past the switch (largest difference measured: 2.4e-12).
      EXPECT_NEAR(couette::binMeanFourier(e0, e1, tau), couette::binMeanImages(e0, e1, tau), 1e-11);
    }
  }
  // The term counts stay small where the automatic forms use each series.
  EXPECT_LE(couette::fourierTerms(couette::kSwitchTau), 5);
  EXPECT_LE(couette::imageTerms(couette::kSwitchTau), 5);
}

TEST(StartupCouette, BinMeanMatchesGaussKronrodQuadrature) {
  using boost::math::quadrature::gauss_kronrod;
  const double s = kCouette.gap;
  for (double tau : {0.002, 0.03, 0.2, 0.8}) {
    const double t = tau * kCouette.diffusionTime();
    // Bins of a 10-bin monitor, one narrow bin, and bins that reach past the plates (the plates' velocities).
    for (auto [y0, y1] : {std::pair{0.0, 0.1 * s},
                          {0.4 * s, 0.5 * s},
                          {0.9 * s, s},
                          {0.0, s},
                          {0.73 * s, 0.7301 * s},
                          {-0.05 * s, 0.05 * s},
                          {0.95 * s, 1.05 * s}}) {
      // Integrate piecewise between the plates' positions: u has a kink there (the wall values outside).
      std::vector<double> cuts = {y0};
      for (double c : {0.0, s})
        if (c > y0 && c < y1) cuts.push_back(c);
      cuts.push_back(y1);
      double integral = 0.0, error = 0.0;
      for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        double e = 0.0;
        integral += gauss_kronrod<double, 61>::integrate([&](double y) { return kCouette.velocity(y, t); },
                                                         cuts[i], cuts[i + 1], 10, 1e-13, &e);
        error += e;
      }
      const double quadrature = integral / (y1 - y0);
      SCOPED_TRACE(testing::Message() << "tau = " << tau << ", bin [" << y0 / s << ", " << y1 / s << "] s");
      // Tolerance: the series' 1e-12 V plus the quadrature's own error estimate (per unit length).
      EXPECT_NEAR(kCouette.binMeanVelocity(y0, y1, t), quadrature,
                  1e-12 * kCouette.plateSpeed + 10.0 * error / (y1 - y0));
    }
  }
}

TEST(StartupCouette, SteadyLimitIsLinearAndInitialStateIsRest) {
  const double s = kCouette.gap, V = kCouette.plateSpeed, late = 50.0 * kCouette.diffusionTime();
  for (double eta : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    // exp(−π² 50) underflows: the Fourier sum is exactly 0, leaving y/s up to one rounding of V y/s.
    EXPECT_NEAR(kCouette.velocity(eta * s, late), V * eta, 1e-15 * V);
    EXPECT_EQ(kCouette.velocity(eta * s, 0.0), eta < 1.0 ? 0.0 : 0.0);  // the plate starts at t = 0+
  }
  EXPECT_NEAR(kCouette.binMeanVelocity(0.2 * s, 0.3 * s, late), 0.25 * V, 1e-15 * V);
  EXPECT_EQ(kCouette.forceRatio(late), 1.0);
  EXPECT_EQ(kCouette.forceRatio(0.0), 0.0);
  // Just after the start the force has not reached the fixed plate: C4's leading term at τ = 1e-3 is 1e-108.
  EXPECT_LE(kCouette.forceRatio(1e-3 * kCouette.diffusionTime()), 1e-100);
  // ... while the fluid next to the moving plate already moves with it.
  EXPECT_NEAR(kCouette.velocity(s * (1.0 - 1e-9), 1e-3 * kCouette.diffusionTime()), V, 1e-6 * V);
  // Paper Eq. 39: 9.0 µN for A = 200 µm², V/s = 0.5 µs⁻¹, η = 0.09 Pa s (method.md §5); exact arithmetic.
  EXPECT_NEAR(couetteSteadyForce(0.09, 200e-12, 5.0, 10e-6), 9.0e-6, 1e-18);
}

TEST(StartupCouette, NinetyNinePercentTimeMatchesMethodNotes) {
  // method.md §5: 0.674 µs for s = 10 µm, 2.70 µs for s = 20 µm (half a unit of the last quoted digit).
  EXPECT_NEAR(kCouette.timeTo99Percent(), 0.674e-6, 0.0005e-6);
  const StartupCouette wide{20e-6, 5.0, 0.09 / 1130.0};
  EXPECT_NEAR(wide.timeTo99Percent(), 2.70e-6, 0.005e-6);
  // The force series there: 0.99 up to the next Fourier term, 2·0.005⁴ = 1.25e-9.
  EXPECT_NEAR(kCouette.forceRatio(kCouette.timeTo99Percent()), 0.99, 1.3e-9);
}

// ---- Stokes references ------------------------------------------------------------------------------------

constexpr double kCircumradius = 2e-6;  // [m]
constexpr double kEta = 0.09;           // PEG300 [Pa s]
// Half a unit of the last digit method.md quotes (6 significant figures for the geometry).
constexpr double kHalfUlp6 = 0.5e-5;

TEST(Icosahedron, ClosedFormsMatchMethodNotes) {
  namespace ico = icosahedron;
  const double um = 1e-6;
  EXPECT_NEAR(ico::edge(kCircumradius) / um, 2.10292, kHalfUlp6);
  EXPECT_NEAR(ico::inradius(kCircumradius) / um, 1.58931, kHalfUlp6);
  EXPECT_NEAR(ico::volume(kCircumradius) / (um * um * um), 20.2892, 10 * kHalfUlp6);  // 6 figures: 1e-4
  EXPECT_NEAR(ico::volumeEquivalentRadius(kCircumradius) / um, 1.69197, kHalfUlp6);
  EXPECT_NEAR(ico::area(kCircumradius) / (um * um), 38.2982, 10 * kHalfUlp6);
  EXPECT_NEAR(ico::kInertiaOverMassEdgeSquared, 0.261803, 0.5e-6);
  // The resistance radii (data/reference/icosahedron_stokes.json, a boundary-element computation) against
  // what is known without it: the Stokes resistance of a body lies between those of a body it contains and
  // of one that contains it (Hill & Power 1956, Q. J. Mech. Appl. Math. 9, 313: the drag is monotone under
  // inclusion), so the in-sphere (1.58931 µm) and the circumsphere (2 µm) bound both radii, strictly, since
  // the icosahedron is neither sphere.
  for (double r : {ico::translationalRadius(kCircumradius), ico::rotationalRadius(kCircumradius)}) {
    EXPECT_GT(r, ico::inradius(kCircumradius));
    EXPECT_LT(r, kCircumradius);
  }
  // Linear in the circumradius.
  EXPECT_DOUBLE_EQ(ico::edge(3.0 * kCircumradius), 3.0 * ico::edge(kCircumradius));
  EXPECT_DOUBLE_EQ(ico::translationalRadius(3.0 * kCircumradius),
                   3.0 * ico::translationalRadius(kCircumradius));
}

TEST(Icosahedron, ClosedFormsMatchTheGeometryLibrary) {
  // An independent construction: the library's icosahedron (vertices from planes), its volume by the
  // divergence theorem; circumradius = largest vertex distance, edge = shortest vertex–vertex distance,
  // inradius = smallest face-plane distance. Tolerance: the library's vertex round-off (~1e-15 relative).
  const geometry::ConvexPolyhedron poly = geometry::shapes::icosahedron(kCircumradius);
  double rMax = 0.0, edgeMin = 1e300;
  const auto& v = poly.vertices();
  ASSERT_EQ(v.size(), 12u);
  for (std::size_t i = 0; i < v.size(); ++i) {
    rMax = std::max(rMax, (v[i] - poly.centroid()).norm());
    for (std::size_t j = i + 1; j < v.size(); ++j) edgeMin = std::min(edgeMin, (v[i] - v[j]).norm());
  }
  EXPECT_NEAR(rMax, kCircumradius, 1e-12 * kCircumradius);
  EXPECT_NEAR(edgeMin, icosahedron::edge(kCircumradius), 1e-12 * kCircumradius);
  EXPECT_NEAR(poly.volume(), icosahedron::volume(kCircumradius), 1e-12 * icosahedron::volume(kCircumradius));
}

TEST(StokesResistance, IcosahedronDragAndTorqueMatchMethodNotes) {
  const double rt = icosahedron::translationalRadius(kCircumradius);
  const double rr = icosahedron::rotationalRadius(kCircumradius);
  // The drag in its other published form, the drag coefficient C_D = 24/Re of creeping flow past a sphere
  // (Re = ρ U 2R / η; e.g. White, Fluid Mechanics, §7.6): F = C_D · ½ ρ U² · π R², any density ρ. Rounding.
  const double rho = 1130.0, u = 5.0, re = rho * u * 2.0 * rt / kEta;
  EXPECT_NEAR(stokesDrag(kEta, rt, u), 24.0 / re * 0.5 * rho * u * u * std::numbers::pi * rt * rt,
              1e-14 * 14.63e-6);
  // By hand from the case's data (η = 0.09 Pa s, R_t = 1.7252 µm, U = 5 m/s, R_r = 1.7298 µm, γ̇ = 0.5 µs⁻¹):
  // 6π · 0.09 · 1.7252e-6 · 5 = 1.46337e-5 N and 4π · 0.09 · 1.7298³e-18 · 0.5e6 = 2.92691e-12 N m, which
  // method.md rounds to 14.63 µN and 2.93 µN·µm. Tolerance: half a unit of the 6th digit.
  EXPECT_NEAR(stokesDrag(kEta, rt, u), 1.46337e-5, 0.5e-10);
  EXPECT_NEAR(fixedBodyShearTorque(kEta, rr, 0.5e6), 2.92691e-12, 0.5e-17);
  // A torque-free sphere in simple shear turns with the fluid, at half its vorticity (Jeffery 1922, Proc. R.
  // Soc. A 102, 161): ω_z = ½ (∂v/∂x − ∂u/∂y) of u = γ̇ y x̂, by central differences of the velocity field
  // (exact for a linear field up to rounding), in magnitude.
  const double g = 0.5e6, d = 1e-7;
  auto ux = [&](double y) { return g * y; };
  const double vorticity = 0.0 - (ux(d) - ux(-d)) / (2.0 * d);
  EXPECT_NEAR(freeSpinRate(g), -0.5 * vorticity, 1e-9 * g);
  EXPECT_EQ(stokesTorque(kEta, rr, shearRotationRate(g) - freeSpinRate(g)), 0.0);
}

TEST(StokesResistance, WallAndPeriodicFactorsAreOneWhenUnconfined) {
  EXPECT_EQ(faxenCentrePlaneInverseFactor(0.0), 1.0);
  EXPECT_EQ(hasimotoCubicInverseFactor(0.0), 1.0);
  EXPECT_EQ(faxenCentrePlaneFactor(1e-6, 1e300), 1.0);
  EXPECT_EQ(hasimotoCubicFactor(1e-6, 1e300), 1.0);
  // Faxén's leading term, 1.004 λ (Faxén 1923, as quoted in Happel & Brenner; tolerance: the cubic term at
  // 1e-4). (Not an independent value: no other source is at hand for the two-wall coefficient.)
  EXPECT_NEAR((1.0 - faxenCentrePlaneInverseFactor(1e-4)) / 1e-4, 1.004, 1e-7);
}

/// The lattice constant ξ of the simple cubic lattice of unit side: the potential at a site of the periodic
/// Coulomb (or Stokeslet) sum of the other sites with a neutralising background, by Ewald's split at α = 2:
///   ξ = Σ_{n≠0} erfc(α|n|)/|n| + Σ_{k≠0} 4π exp(−|k|²/(4α²))/|k|² − 2α/√π − π/α²,   k = 2π m,
/// each sum over |n_i|, |m_i| ≤ 6 (the dropped terms are below erfc(12)/6 and exp(−π² 36/4)/…: 1e-60).
/// Hasimoto's first-order coefficient is −ξ: the periodic images' mean flow at a sphere is the lattice sum of
/// the Stokeslet, whose non-decaying part is the same lattice sum as Coulomb's (Hasimoto 1959, §3; the same
/// constant is the finite-size correction of the diffusion coefficient, 2.837297, Yeh & Hummer 2004, J. Phys.
/// Chem. B 108, 15873).
double simpleCubicEwaldConstant() {
  const double alpha = 2.0, pi = std::numbers::pi;
  double sum = 0.0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int k = -6; k <= 6; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double n2 = double(i * i + j * j + k * k), r = std::sqrt(n2), k2 = 4.0 * pi * pi * n2;
        sum += std::erfc(alpha * r) / r + 4.0 * pi * std::exp(-k2 / (4.0 * alpha * alpha)) / k2;
      }
  return sum - 2.0 * alpha / std::sqrt(pi) - pi / (alpha * alpha);
}

TEST(StokesResistance, HasimotosFactorMatchesTheLatticeSumAndHisVolumeFractionSeries) {
  // The first-order coefficient from an independent computation, the Ewald sum (−2.8372975): the code's
  // 2.8373 is it rounded to 5 digits (tolerance: that rounding, 5e-5, plus the cubic term at 1e-4, 4e-8).
  const double xi = simpleCubicEwaldConstant();
  EXPECT_NEAR(xi, -2.837297, 0.5e-6);  // Yeh & Hummer's value (half a unit of its last digit)
  EXPECT_NEAR((1.0 - hasimotoCubicInverseFactor(1e-4)) / 1e-4, -xi, 5e-5 + 4.2e-8);
  // Hasimoto's series in the volume fraction c = (4π/3)(R/L)³ as he published it (coefficients as quoted by
  // Sangani & Acrivos 1982, Int. J. Multiphase Flow 8, 343): 1/K = 1 − 1.7601 c^{1/3} + c − 1.5593 c². The
  // code's R/L form has these rounded (1.7601 (4π/3)^{1/3} = 2.83727, 4π/3 = 4.18879, 1.5593 (4π/3)² =
  // 27.359): tolerance the difference of each rounded coefficient times its power of R/L, plus the rounding
  // of 1.7601 itself (5e-5 · 1.612 R/L).
  for (double x : {0.02, 0.05, 0.1, 0.15, 0.2}) {
    const double c = 4.0 * std::numbers::pi / 3.0 * x * x * x;
    const double published = 1.0 - 1.7601 * std::cbrt(c) + c - 1.5593 * c * c;
    const double tol = (std::abs(2.8373 - 1.7601 * std::cbrt(4.0 * std::numbers::pi / 3.0)) + 8.1e-5) * x +
                       std::abs(4.19 - 4.0 * std::numbers::pi / 3.0) * x * x * x +
                       std::abs(27.4 - 1.5593 * std::pow(4.0 * std::numbers::pi / 3.0, 2)) * std::pow(x, 6);
    EXPECT_NEAR(hasimotoCubicInverseFactor(x), published, tol) << "R/L = " << x;
  }
}

TEST(StokesResistance, FaxenFactorForTheIcosahedronAtTwentyMicrons) {
  // method.md §5: K = 1.206 for the icosahedron at s = 20 µm, drag reference about 17.6 µN. The translational
  // resistance radius R_t = 1.7252 µm reproduces it (λ = 0.17252 → K = 1.20613); the volume-equivalent radius
  // 1.69197 µm would give 1.2015, outside the quoted digits. Tolerance: half a unit of the last quoted digit.
  const double rt = icosahedron::translationalRadius(kCircumradius);
  const double k = faxenCentrePlaneFactor(rt, 20e-6);
  EXPECT_NEAR(k, 1.206, 0.0005);
  EXPECT_GT(
      std::abs(faxenCentrePlaneFactor(icosahedron::volumeEquivalentRadius(kCircumradius), 20e-6) - 1.206),
      0.0005);
  // method.md's 17.6 µN is its rounded 14.63 µN × 1.206 = 17.644 µN; the unrounded product is 17.650 µN.
  // Tolerance: half a unit of the quoted 17.6 plus the rounding of the two factors (0.005 × 1.206 + 14.63 ×
  // 0.0005 = 0.013).
  EXPECT_NEAR(stokesDrag(kEta, rt, 5.0) * k, 17.6e-6, 0.063e-6);
}

TEST(StokesSettling, TerminalSpeedBalancesWeightMinusBuoyancy) {
  // A 2 µm sphere of density 2500 kg/m³ in PEG300 (1130 kg/m³) under g = 9.81 m/s²: drag at the terminal
  // speed equals the submerged weight, to rounding (1e-14 relative).
  const double rho = 2500.0, rhoF = 1130.0, g = 9.81, r = 2e-6;
  const double weight = (rho - rhoF) * g * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double v = stokesSettlingSpeed(rho, rhoF, g, r, kEta);
  EXPECT_NEAR(stokesDrag(kEta, r, v), weight, 1e-14 * weight);
  // In a periodic box of side L = 20 µm the drag is K times higher at the same speed: the array settles at
  // v/K.
  const double side = 20e-6, vp = hasimotoSettlingSpeed(rho, rhoF, g, r, kEta, side);
  EXPECT_NEAR(stokesDrag(kEta, r, vp) * hasimotoCubicFactor(r, side), weight, 1e-14 * weight);
  EXPECT_LT(vp, v);
  EXPECT_EQ(hasimotoSettlingSpeed(rho, rhoF, g, r, kEta, 1e300), v);
}

}  // namespace
}  // namespace demsph::analytic
