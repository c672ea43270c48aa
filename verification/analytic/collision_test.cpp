// The collision oracle of verification/analytic/collision.hpp against independent values: Hertz's closed form
// (Johnson 1985, §11.4), the damped harmonic oscillator, tanh-sinh quadrature of the Hertz time integral, the
// exact restitution of the Hertzian dashpot (a phase-plane map onto the linear dashpot), a perturbation
// expansion of the lens correction and an energy balance by Gauss–Kronrod quadrature. The bodies are two
// spheres of radius 1 mm and density 2500 kg/m³ with E = 100 MPa, ν = 0.3.
#include "analytic/collision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace demsph::analytic {
namespace {

constexpr double kRadius = 1e-3;                   // each sphere [m]
constexpr double kDensity = 2500.0;                // [kg/m³]
const double kEstar = 1e8 / (2.0 * (1.0 - 0.09));  // E* of two equal spheres, E = 1e8 Pa, ν = 0.3 [Pa]
constexpr double kRstar = 0.5e-3;                  // R* = r/2 [m]
const double kMass = 0.5 * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius * kDensity;  // m* [kg]

/// Pure Hertz, F = (4/3) E* sqrt(R*) δ^{3/2} [N].
auto hertzForce() {
  const double stiffness = 4.0 / 3.0 * kEstar * std::sqrt(kRstar);
  return [=](double delta, double) { return stiffness * delta * std::sqrt(delta); };
}

double relative(double value, double reference) {
  return value / reference - 1.0;
}

TEST(HertzImpact, TimeIntegralMatchesTanhSinhQuadrature) {
  // ∫₀¹ dx / sqrt(1 − x^{5/2}) by tanh-sinh, which handles the endpoint singularity; the two-argument form
  // gives 1 − x near x = 1 without cancellation (1 − x^{5/2} = −expm1(2.5 log1p(−(1 − x)))).
  boost::math::quadrature::tanh_sinh<double> integrator;
  double errorEstimate = 0.0;
  const double quadrature = integrator.integrate(
      [](double x, double xc) {
        const double oneMinus = xc > 0.0 ? -std::expm1(2.5 * std::log1p(-xc)) : 1.0 - std::pow(x, 2.5);
        return 1.0 / std::sqrt(oneMinus);
      },
      0.0, 1.0, std::sqrt(std::numeric_limits<double>::epsilon()), &errorEstimate);
  // 1e-13: tanh-sinh reaches rounding on this integrand (measured difference 2.2e-16; its own error estimate
  // is below 1e-10), Γ via std::tgamma is good to a few ulp.
  EXPECT_NEAR(hertzContactTimeIntegral(), quadrature, 1e-13);
  EXPECT_LE(errorEstimate, 1e-10);
  // The value quoted in collision.hpp (10 digits: half an ulp of the last digit).
  EXPECT_NEAR(hertzContactTimeIntegral(), 1.4716375922, 5e-11);
}

TEST(CollisionOracle, HertzMatchesJohnsonClosedForm) {
  for (double v0 : {0.2, 1.0, 5.0}) {
    const CollisionResult got = collide(kMass, v0, hertzForce());
    const HertzImpact want = hertzImpact(kEstar, kRstar, kMass, v0);
    SCOPED_TRACE(testing::Message() << "v0 = " << v0 << " m/s: t_c = " << got.contactTime << " s (Hertz "
                                    << want.contactTime << "), F_max = " << got.peakForce
                                    << " N, δ_max = " << got.maxDepth << " m");
    // 1e-7 relative: the oracle's stated accuracy target; measured at relTol 1e-10: t_c 7e-12, F_max 4e-11,
    // δ_max 3e-11 (the closed forms are exact).
    EXPECT_NEAR(relative(got.contactTime, want.contactTime), 0.0, 1e-7);
    EXPECT_NEAR(relative(got.peakForce, want.peakForce), 0.0, 1e-7);
    EXPECT_NEAR(relative(got.maxDepth, want.maxDepth), 0.0, 1e-7);
    // Energy conservation: the Hertz spring is conservative, so the rebound speed is v0; 1e-8 (measured
    // 2e-10).
    EXPECT_NEAR(relative(got.reboundSpeed, v0), 0.0, 1e-8);
  }
}

TEST(CollisionOracle, LinearSpringDashpotMatchesDampedOscillator) {
  // m δ̈ + c δ̇ + k δ = 0, δ(0) = 0, δ̇(0) = v0, with a = ζ ω0, ω_d = ω0 sqrt(1 − ζ²), A = v0/ω_d:
  //   δ(t) = A e^{−at} sin(ω_d t),   δ̇(t) = A e^{−at} (ω_d cos − a sin),
  //   F(t) = k δ + c δ̇ = m A e^{−at} ((ω_d² − a²) sin(ω_d t) + 2 a ω_d cos(ω_d t)).
  // Contact ends at t_c = π/ω_d with δ̇ = −v0 e^{−a t_c}: e = exp(−ζ π / sqrt(1 − ζ²)). δ̇ = 0 at
  // tan(ω_d t) = ω_d/a; dF/dt = 0 at tan(ω_d t) = ω_d (ω_d² − 3a²) / (a (3ω_d² − a²)), an interior maximum
  // only for ζ < 1/2 (else F decreases from F(0) = c v0). The force is not clipped: it turns tensile before
  // t_c (F(t_c) = c δ̇ < 0), which is what the end-of-contact location must handle.
  const double k = 2e4, v0 = 1.0;  // [N/m], [m/s]
  const double omega0 = std::sqrt(k / kMass);
  for (double zeta : {0.0, 0.1, 0.3, 0.7}) {
    const double c = 2.0 * zeta * std::sqrt(k * kMass);
    const CollisionResult got =
        collide(kMass, v0, [=](double delta, double rate) { return k * delta + c * rate; });
    const double a = zeta * omega0, omegaD = omega0 * std::sqrt(1.0 - zeta * zeta), A = v0 / omegaD;
    const double contactTime = std::numbers::pi / omegaD;
    const double restitution = std::exp(-a * contactTime);
    const double tDepth = std::atan2(omegaD, a) / omegaD;
    const double maxDepth = A * std::exp(-a * tDepth) * std::sin(omegaD * tDepth);
    const double tPeak = std::max(
        0.0,
        std::atan2(omegaD * (omegaD * omegaD - 3.0 * a * a), a * (3.0 * omegaD * omegaD - a * a)) / omegaD);
    const double peakForce =
        kMass * A * std::exp(-a * tPeak) *
        ((omegaD * omegaD - a * a) * std::sin(omegaD * tPeak) + 2.0 * a * omegaD * std::cos(omegaD * tPeak));
    SCOPED_TRACE(testing::Message() << "zeta = " << zeta << ": t_c = " << got.contactTime << " s, e = "
                                    << got.reboundSpeed / v0 << " (exact " << restitution << ")");
    // 1e-8 relative (restitution: absolute): the oracle's accuracy for smooth laws; measured ≤ 3e-11 for all
    // four quantities at relTol 1e-10.
    EXPECT_NEAR(relative(got.contactTime, contactTime), 0.0, 1e-8);
    EXPECT_NEAR(got.reboundSpeed / v0, restitution, 1e-8);
    EXPECT_NEAR(relative(got.maxDepth, maxDepth), 0.0, 1e-8);
    EXPECT_NEAR(relative(got.peakForce, peakForce), 0.0, 1e-8);
  }
}

TEST(HertzLiggghtsLaw, ElasticLimitIsHertz) {
  // e = 1: β = 0, γn = 0, F = (4/3) E* sqrt(R* δ) δ, Hertz itself; same tolerances as the Hertz test.
  for (double v0 : {0.2, 1.0, 5.0}) {
    SCOPED_TRACE(testing::Message() << "v0 = " << v0);
    const CollisionResult got = collide(kMass, v0, hertzLiggghtsForce(kEstar, kRstar, kMass, 1.0));
    const HertzImpact want = hertzImpact(kEstar, kRstar, kMass, v0);
    EXPECT_NEAR(relative(got.contactTime, want.contactTime), 0.0, 1e-7);
    EXPECT_NEAR(relative(got.peakForce, want.peakForce), 0.0, 1e-7);
    EXPECT_NEAR(relative(got.maxDepth, want.maxDepth), 0.0, 1e-7);
    EXPECT_NEAR(relative(got.reboundSpeed, v0), 0.0, 1e-8);
  }
}

TEST(HertzLiggghtsLaw, RestitutionIsTheInputAndVelocityIndependent) {
  // Why the input e is recovered exactly. With k_H = (4/3) E* sqrt(R*), the law is
  //   F = k_H δ^{3/2} + α sqrt(m* k_H) δ^{1/4} δ̇,   α = −2 sqrt(5/6) β sqrt(2 E* sqrt(R*)) / sqrt(k_H) = −√5
  //   β.
  // On the phase plane, v dv/dδ = −(k_H δ^{3/2} + α sqrt(m* k_H) δ^{1/4} v) / m*, the substitution
  // δ = (5/4)^{2/5} x^{4/5} (so δ^{1/4} dδ/dx = 2/√5 and δ^{3/2} dδ/dx = x) gives
  //   v dv/dx + 2 (α/√5) ω v + ω² x = 0,   ω² = k_H / m*,
  // the phase-plane equation of a linear spring-dashpot of damping ratio ζ = α/√5 = −β, whose restitution is
  // exp(−πζ / sqrt(1 − ζ²)) = exp(ln e) = e, at any v0 (Antypov & Elliott 2011, EPL 94, 50004, for this
  // Hertzian dashpot; Feng 2026, arXiv:2603.27764, for power laws). So the LIGGGHTS coefficient 2 sqrt(5/6)
  // of the unclipped law is exact, not a fit; clipping the tensile tail (limitForce on) would change e.
  // Measured |e_oracle − e| at relTol 1e-10: e = 0.9: 2.6e-9 (v0 = 0.2 and 5 m/s), 2.1e-9 (1 m/s); e = 0.5:
  // 1.2e-9 to 1.3e-9; at relTol 1e-12 all fall 100× (2.3e-11, 1.3e-11): integration error, not a model
  // deviation. It is larger than for Hertz because γn δ̇ ∝ δ^{1/4} is not smooth at contact.
  for (double e : {0.9, 0.5}) {
    const auto law = hertzLiggghtsForce(kEstar, kRstar, kMass, e);
    const double slow = collide(kMass, 0.2, law).reboundSpeed / 0.2;
    const double fast = collide(kMass, 5.0, law).reboundSpeed / 5.0;
    SCOPED_TRACE(testing::Message() << "e = " << e << ": oracle " << slow << " (0.2 m/s), " << fast
                                    << " (5 m/s)");
    // 1e-8: four times the largest measured integration error above.
    EXPECT_NEAR(slow, e, 1e-8);
    EXPECT_NEAR(fast, e, 1e-8);
    // Velocity independence is exact (the map above holds at every v0; equivalently m* δ̈ = −F is invariant
    // under δ → λ δ, t → λ^{−1/4} t, v0 → λ^{5/4} v0): 1e-7 as asked, measured 4e-12.
    EXPECT_NEAR(slow, fast, 1e-7);
  }
}

TEST(GeneralizedHertzSphereLaw, LensVolumeEqualsTwoSphericalCaps) {
  // Independent form: the lens is two caps, heights h_A = (rB − rA + D)(rB + rA − D) / (2D) on sphere A and
  // h_B = (rA − rB + D)(rA + rB − D) / (2D) on B, each of volume π h² (3r − h) / 3 (rA + rB − D = δ is used
  // as such: forming it from D would cost eps (rA + rB)/δ to cancellation).
  for (auto [rA, rB] : {std::pair{1e-3, 1e-3}, {1e-3, 0.4e-3}, {0.25e-3, 2e-3}}) {
    for (double fraction : {1e-4, 0.01, 0.2, 0.7}) {
      const double delta = fraction * 2.0 * std::min(rA, rB), D = rA + rB - delta;
      const double hA = (rB - rA + D) * delta / (2.0 * D), hB = (rA - rB + D) * delta / (2.0 * D);
      const double caps = std::numbers::pi / 3.0 * (hA * hA * (3.0 * rA - hA) + hB * hB * (3.0 * rB - hB));
      SCOPED_TRACE(testing::Message() << "rA = " << rA << ", rB = " << rB << ", delta = " << delta);
      // 1e-13 relative: two closed forms, a few roundings each.
      EXPECT_NEAR(relative(sphereLensVolume(rA, rB, delta), caps), 0.0, 1e-13);
    }
  }
  // Equal spheres, R* = r/2: V = π R* δ² (1 − δ/(12 R*)) exactly.
  const double delta = 3e-5;
  EXPECT_NEAR(relative(sphereLensVolume(kRadius, kRadius, delta),
                       std::numbers::pi * kRstar * delta * delta * (1.0 - delta / (12.0 * kRstar))),
              0.0, 1e-14);
}

TEST(GeneralizedHertzSphereLaw, ElasticLensLawConservesEnergyAndFallsBelowHertzByTheLensCorrection) {
  // Equal spheres: V δ = π R* δ³ (1 − δ/(12R*)), so F = E* k sqrt(V δ) = F_Hertz(δ) sqrt(1 − s x) with
  // x = δ/δ_H, s = δ_H/(12R*) (δ_H: Hertz's maximum depth). With c = 0 the law is conservative and F
  // increases with δ, so F_max = F(δ_max) with ∫₀^{δ_max} F dδ = m* v0²/2. Expanding sqrt(1 − s x) =
  // 1 − s x/2 − s² x²/8 and X = δ_max/δ_H = 1 + b1 s + b2 s²:
  //   (2/5) X^{5/2} − (s/7) X^{7/2} − (s²/36) X^{9/2} = 2/5  →  b1 = 1/7, b2 = 1/14 − 3/196 + 1/36 =
  //   0.0839002, F_max/F_H = X^{3/2} sqrt(1 − s X) = 1 − (2/7) s − 0.1700680 s² + O(s³).
  // First order: F_max = F_H (1 − δ_H/(42 R*)).
  for (double v0 : {1.0, 5.0}) {
    const CollisionResult got =
        collide(kMass, v0, generalizedHertzSphereForce(kEstar, kRadius, kRadius, 0.0));
    const HertzImpact hertz = hertzImpact(kEstar, kRstar, kMass, v0);
    const double s = hertz.maxDepth / (12.0 * kRstar);
    const double deficit = relative(got.peakForce, hertz.peakForce);
    SCOPED_TRACE(testing::Message() << "v0 = " << v0 << ": s = " << s << ", F_max/F_H - 1 = " << deficit
                                    << " (first order " << -2.0 / 7.0 * s << "), t_c = " << got.contactTime
                                    << " s (Hertz " << hertz.contactTime << ")");
    // Conservative law: rebound = v0 to 1e-8 (measured 2e-10).
    EXPECT_NEAR(relative(got.reboundSpeed, v0), 0.0, 1e-8);
    // First-order estimate, tolerance 0.2 s²: the second-order term is −0.170 s² (measured residual −0.171 s²
    // at 1 m/s, −0.1725 s² at 5 m/s: s = 4.6e-3 and 1.67e-2, so 4.2e-6 and 5.6e-5 absolute, against a deficit
    // of 1.3e-3 and 4.8e-3).
    EXPECT_NEAR(deficit, -2.0 / 7.0 * s, 0.2 * s * s);
    // Second order, tolerance 0.3 s³: the residual is the third-order term, measured −0.143 s³ and −0.144 s³
    // (the same coefficient at both speeds: the expansion's remainder, not oracle error, which is ~1e-10).
    EXPECT_NEAR(deficit, -2.0 / 7.0 * s - 0.1700680 * s * s, 0.3 * s * s * s);
  }
}

TEST(GeneralizedHertzSphereLaw, ElasticPeakMatchesEnergyBalanceByQuadrature) {
  // Independent of the time integration: δ_max solves ∫₀^{δ_max} F(δ) dδ = m* v0²/2 (TOMS 748 root), and
  // F_max = F(δ_max) for this monotone conservative law. The work integral in δ = δ_max u², which makes the
  // integrand (∝ u⁴ sqrt(1 − δ/(12R*))) smooth, so one 61-point Gauss–Kronrod rule is exact to rounding.
  const auto law = generalizedHertzSphereForce(kEstar, kRadius, kRadius, 0.0);
  for (double v0 : {1.0, 5.0}) {
    auto work = [&](double depth) {
      return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
          [&](double u) { return law(depth * u * u, 0.0) * 2.0 * u * depth; }, 0.0, 1.0, 0);
    };
    const double energy = 0.5 * kMass * v0 * v0;
    const double guess = hertzImpact(kEstar, kRstar, kMass, v0).maxDepth;
    std::uintmax_t iterations = 100;
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        [&](double d) { return work(d) - energy; }, 0.9 * guess, 1.1 * guess,
        boost::math::tools::eps_tolerance<double>(50), iterations);
    const double maxDepth = 0.5 * (lo + hi);
    const CollisionResult got = collide(kMass, v0, law);
    SCOPED_TRACE(testing::Message() << "v0 = " << v0 << ": delta_max = " << maxDepth << " m");
    // 1e-9 relative: the quadrature and root are good to ~1e-14; the oracle's maxima to ~5e-11 (Hertz test).
    EXPECT_NEAR(relative(got.maxDepth, maxDepth), 0.0, 1e-9);
    EXPECT_NEAR(relative(got.peakForce, law(maxDepth, 0.0)), 0.0, 1e-9);
  }
}

TEST(CollisionOracle, RefusesContactsThatDoNotEndAndBadInput) {
  const double k = 2e4, v0 = 1.0;
  // Overdamped (ζ = 2): δ decays to 0 without reaching it; the bodies stick.
  const double c = 4.0 * std::sqrt(k * kMass);
  EXPECT_THROW(collide(kMass, v0, [=](double delta, double rate) { return k * delta + c * rate; }),
               std::runtime_error);
  // No force: the bodies pass through each other.
  EXPECT_THROW(collide(kMass, v0, [](double, double) { return 0.0; }), std::runtime_error);
  EXPECT_THROW(collide(0.0, v0, hertzForce()), std::invalid_argument);
  EXPECT_THROW(collide(kMass, -1.0, hertzForce()), std::invalid_argument);
  EXPECT_THROW(hertzLiggghtsForce(kEstar, kRstar, kMass, 0.0), std::invalid_argument);
  EXPECT_THROW(hertzLiggghtsForce(kEstar, kRstar, kMass, 1.1), std::invalid_argument);
}

}  // namespace
}  // namespace demsph::analytic
