// Start-up (impulsively started) plane Couette flow: the analytic reference of the paper's Couette tests
// (§5.1, Eq. 39, Figs. 10–11; docs/method.md §5).
//
// Fluid at rest between a fixed plate at y = 0 and a plate at y = s that moves along +x at speed V from t =
// 0. The velocity u(y, t) along x obeys the diffusion equation u_t = ν u_yy with u(0, t) = 0, u(s, t) = V,
// u(y, 0) = 0. With η = y/s and the dimensionless time τ = ν t / s² (a = π² τ):
//
//   Fourier (separation of variables; e.g. Schlichting & Gersten, Boundary-Layer Theory; Batchelor 1967, ch.
//   4):
//     u/V   = η + (2/π) Σ_{n≥1} ((−1)^n / n) sin(nπη) exp(−n² a)                                     (C1)
//     F/F∞  = 1 + 2 Σ_{n≥1} (−1)^n exp(−n² a),   F∞ = η_dyn A V / s  (paper Eq. 39)                   (C2)
//
//   Images (the same solutions summed as error functions; Carslaw & Jaeger 1959, §3.3; equivalently the
//   Jacobi imaginary transformation θ₄(0 | i a/π) = sqrt(π/a) θ₂(0 | i π/a) applied to C2):
//     u/V   = Σ_{k≥0} [ erfc(((2k+1) − η) / (2√τ)) − erfc(((2k+1) + η) / (2√τ)) ]                   (C3)
//     F/F∞  = (2 s / sqrt(π ν t)) Σ_{k≥0} exp(−(2k+1)² s² / (4 ν t))                                 (C4)
//   C4 is −∂u/∂y of C3 at y = 0 times s/V: the erfc image of the moving plate at distance (2k+1)s and its
//   mirror in the fixed wall each contribute exp(−((2k+1)s)²/(4νt)) / sqrt(πνt).
//
// The two forms are identities for every t > 0; they differ only in how fast they converge. The terms of
// C1/C2 fall as exp(−n² a), those of C3/C4 as exp(−k² / τ) = exp(−k² π² / a), so at a = π (τ = 1/π) both need
// about four terms for 1e-13, and each form is used on its side of τ = 1/π (kSwitchTau). The term count is
// chosen from an explicit bound on the tail (below kTruncation = 1e-13 per series, so every returned value is
// within 1e-12 of the exact one, up to rounding). The count is capped at kMaxTerms: the Fourier forms
// evaluated directly (velocityFourier, forceRatioFourier, ...) reach the cap only for τ < ~1e-11; the image
// forms only for τ > ~1e10 (both far outside where the automatic forms use them).
//
// At t = 0 the Fourier velocity series (C1) is the sine series of −η on (0, 1): it converges only
// conditionally, as 1/N, with a Gibbs overshoot next to y = s, and the force series (C2) diverges (its
// partial sums oscillate between −1 and 1). That is why the automatic forms use the images at short times: C3
// tends to the exact initial state (0 for y < s, V at y = s) and C4 to 0 as t → 0+. At t ≤ 0 the functions
// return that initial state exactly (u = 0 below the moving plate, F = 0).
//
// Outside the gap the plates' velocities are returned (0 for y ≤ 0, V for y ≥ s), so that a bin of the
// velocity_profile monitor that reaches past the fluid averages the no-slip wall value there.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace demsph::analytic {

/// Steady plane Couette force on either plate, F∞ = η A V / s (paper Eq. 39) [N]:
/// dynamic viscosity η [Pa s], plate area A [m²], plate speed V [m/s], gap s [m].
inline double couetteSteadyForce(double viscosity, double area, double plateSpeed, double gap) {
  return viscosity * area * plateSpeed / gap;
}

namespace couette {

inline constexpr double kTruncation = 1e-13;  ///< bound on each series' tail [-]
inline constexpr int kMaxTerms = 1'000'000;   ///< cap on the number of terms [-]
/// τ = νt/s² at which the automatic forms switch from the images (C3, C4) to Fourier (C1, C2) [-].
inline constexpr double kSwitchTau = 1.0 / std::numbers::pi;

/// Terms n = 1..N of the Fourier series C1/C2 such that Σ_{n>N} exp(−n²a) ≤ kTruncation / 2 (a = π²τ), from
/// Σ_{n>N} exp(−n²a) ≤ exp(−(N+1)²a) / (1 − exp(−2(N+1)a)). The velocity series' tail (its terms carry a
/// factor 2/(πn) ≤ 1) and the force series' (factor 2) are then below kTruncation. Capped at kMaxTerms.
inline int fourierTerms(double tau) {
  const double a = std::numbers::pi * std::numbers::pi * tau;
  if (!(a > 0.0)) return kMaxTerms;
  // Start at the N where the leading tail term alone reaches the bound, then step until the full bound holds.
  const double target = std::log(2.0 / kTruncation);
  int n = static_cast<int>(std::clamp(std::floor(std::sqrt(target / a)) - 1.0, 0.0, double(kMaxTerms)));
  while (n < kMaxTerms) {
    const double m = n + 1.0;
    if (std::exp(-m * m * a) / (-std::expm1(-2.0 * m * a)) <= kTruncation / 2.0) break;
    ++n;
  }
  return n;
}

/// Terms k = 0..K−1 of the image series C3/C4 such that the tail is below kTruncation. For k ≥ K ≥ 1 each C3
/// term is at most erfc(k/√τ) ≤ exp(−k²/τ), each C4 term (with its prefactor 2/sqrt(πτ)) at most that times
/// 2/sqrt(πτ); Σ_{k≥K} exp(−k²/τ) ≤ exp(−K²/τ) / (1 − exp(−2K/τ)). Capped at kMaxTerms.
inline int imageTerms(double tau) {
  if (!(tau > 0.0)) return 1;
  const double prefactor = std::max(1.0, 2.0 / std::sqrt(std::numbers::pi * tau));
  int k = static_cast<int>(std::clamp(std::floor(std::sqrt(tau * std::log(prefactor / kTruncation))) - 1.0,
                                      1.0, double(kMaxTerms)));
  while (k < kMaxTerms) {
    const double kk = k;
    if (prefactor * std::exp(-kk * kk / tau) / (-std::expm1(-2.0 * kk / tau)) <= kTruncation) break;
    ++k;
  }
  return k;
}

/// C1: u/V at η = y/s ∈ [0, 1], τ = νt/s² > 0, Fourier series.
inline double velocityFourier(double eta, double tau) {
  const double a = std::numbers::pi * std::numbers::pi * tau;
  const int terms = fourierTerms(tau);
  double sum = 0.0;
  for (int n = terms; n >= 1; --n) {  // smallest terms first
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    sum += sign / n * std::sin(n * std::numbers::pi * eta) * std::exp(-double(n) * n * a);
  }
  return eta + 2.0 / std::numbers::pi * sum;
}

/// C3: u/V at η = y/s ∈ [0, 1], τ = νt/s² > 0, image (erfc) series.
inline double velocityImages(double eta, double tau) {
  const double w = 2.0 * std::sqrt(tau);
  const int terms = imageTerms(tau);
  double sum = 0.0;
  for (int k = terms - 1; k >= 0; --k) {
    const double c = 2.0 * k + 1.0;
    sum += std::erfc((c - eta) / w) - std::erfc((c + eta) / w);
  }
  return sum;
}

/// C2: F(t)/F∞ at τ = νt/s² > 0, Fourier series.
inline double forceRatioFourier(double tau) {
  const double a = std::numbers::pi * std::numbers::pi * tau;
  const int terms = fourierTerms(tau);
  double sum = 0.0;
  for (int n = terms; n >= 1; --n) sum += ((n % 2 == 0) ? 1.0 : -1.0) * std::exp(-double(n) * n * a);
  return 1.0 + 2.0 * sum;
}

/// C4: F(t)/F∞ at τ = νt/s² > 0, image series: (2/sqrt(πτ)) Σ_{k≥0} exp(−(2k+1)²/(4τ)).
inline double forceRatioImages(double tau) {
  const int terms = imageTerms(tau);
  double sum = 0.0;
  for (int k = terms - 1; k >= 0; --k) {
    const double c = 2.0 * k + 1.0;
    sum += std::exp(-c * c / (4.0 * tau));
  }
  return 2.0 / std::sqrt(std::numbers::pi * tau) * sum;
}

/// Mean of u/V over η ∈ [eta0, eta1] ⊂ [0, 1] (eta1 > eta0), C1 integrated termwise:
/// (η0+η1)/2 + (2/π) Σ ((−1)^n/n) exp(−n²a) (cos nπη0 − cos nπη1) / (nπ (η1 − η0)).
/// Since |cos nπη0 − cos nπη1| ≤ nπ(η1 − η0), every term is bounded by C1's and so is the tail.
inline double binMeanFourier(double eta0, double eta1, double tau) {
  const double a = std::numbers::pi * std::numbers::pi * tau;
  const double width = eta1 - eta0;
  const int terms = fourierTerms(tau);
  double sum = 0.0;
  for (int n = terms; n >= 1; --n) {
    const double sign = (n % 2 == 0) ? 1.0 : -1.0;
    const double k = n * std::numbers::pi;
    // cos x0 − cos x1 = 2 sin((x0+x1)/2) sin((x1−x0)/2): no cancellation for narrow bins.
    const double dcos = 2.0 * std::sin(0.5 * k * (eta0 + eta1)) * std::sin(0.5 * k * width);
    sum += sign / n * std::exp(-double(n) * n * a) * dcos / (k * width);
  }
  return 0.5 * (eta0 + eta1) + 2.0 / std::numbers::pi * sum;
}

/// Mean of u/V over η ∈ [eta0, eta1] ⊂ [0, 1] (eta1 > eta0), C3 integrated termwise with
/// ∫ erfc(x) dx = G(x) = x erfc(x) − exp(−x²)/√π. The difference of G over the bin loses about
/// ε·√τ/(η1 − η0) to rounding (1e-15 for the monitor's bins).
inline double binMeanImages(double eta0, double eta1, double tau) {
  const double w = 2.0 * std::sqrt(tau);
  auto G = [](double x) { return x * std::erfc(x) - std::exp(-x * x) / std::sqrt(std::numbers::pi); };
  const int terms = imageTerms(tau);
  double sum = 0.0;
  for (int k = terms - 1; k >= 0; --k) {
    const double c = 2.0 * k + 1.0;
    // ∫ erfc((c − η)/w) dη = w [G((c−η0)/w) − G((c−η1)/w)];  ∫ erfc((c + η)/w) dη = w [G((c+η1)/w) −
    // G((c+η0)/w)].
    sum += (G((c - eta0) / w) - G((c - eta1) / w)) - (G((c + eta1) / w) - G((c + eta0) / w));
  }
  return w * sum / (eta1 - eta0);
}

}  // namespace couette

/// Start-up plane Couette flow from rest (see the file comment): the plate at y = 0 fixed, the plate at y = s
/// moving along +x at V from t = 0. Every function is accurate to 1e-12 (relative to V or F∞) for t > 0.
struct StartupCouette {
  double gap = 0.0;                 ///< s: distance between the plates [m]
  double plateSpeed = 0.0;          ///< V: speed of the plate at y = s for t > 0 [m/s]
  double kinematicViscosity = 0.0;  ///< ν = η/ρ [m²/s]

  /// s²/ν: the diffusion time of the gap [s].
  double diffusionTime() const { return gap * gap / kinematicViscosity; }
  /// τ = νt/s² [-].
  double tau(double t) const { return t / diffusionTime(); }

  /// u(y, t) [m/s] at height y [m] and time t [s]; the plates' velocities outside [0, s]; the initial state
  /// at t ≤ 0 (0 below the moving plate).
  double velocity(double y, double t) const {
    if (y <= 0.0) return 0.0;
    if (y >= gap) return t > 0.0 ? plateSpeed : 0.0;
    if (t <= 0.0) return 0.0;
    const double tt = tau(t);
    return plateSpeed * (tt < couette::kSwitchTau ? couette::velocityImages(y / gap, tt)
                                                  : couette::velocityFourier(y / gap, tt));
  }

  /// Mean of u over y ∈ [y0, y1] at time t [m/s] (what the velocity_profile monitor reports for a bin, up to
  /// its particle sampling). The parts of the bin outside [0, s] average the plates' velocities. y0 < y1 [m].
  double binMeanVelocity(double y0, double y1, double t) const {
    if (!(y1 > y0)) throw std::invalid_argument("StartupCouette::binMeanVelocity: needs y1 > y0");
    const double lo = std::clamp(y0, 0.0, gap), hi = std::clamp(y1, 0.0, gap);
    const double above = std::max(0.0, y1 - std::max(y0, gap));  // length of the bin above the moving plate
    double inside = 0.0;                                         // ∫ u dy over [lo, hi]
    if (hi > lo && t > 0.0) {
      const double tt = tau(t);
      const double mean = tt < couette::kSwitchTau ? couette::binMeanImages(lo / gap, hi / gap, tt)
                                                   : couette::binMeanFourier(lo / gap, hi / gap, tt);
      inside = plateSpeed * mean * (hi - lo);
    }
    return (inside + (t > 0.0 ? plateSpeed * above : 0.0)) / (y1 - y0);
  }

  /// F(t)/F∞: the viscous force on the fixed plate over its steady value η A V / s [-]; 0 for t ≤ 0.
  double forceRatio(double t) const {
    if (t <= 0.0) return 0.0;
    const double tt = tau(t);
    return tt < couette::kSwitchTau ? couette::forceRatioImages(tt) : couette::forceRatioFourier(tt);
  }

  /// Time at which the fixed-plate force reaches 99 % of F∞, s² ln(200) / (π² ν) [s]: the leading Fourier
  /// term of C2 alone (1 − 2 exp(−a) = 0.99); the next term, 2 exp(−4a) = 1.25e-9, shifts it by less than
  /// 1e-9 relative.
  double timeTo99Percent() const {
    return diffusionTime() * std::log(200.0) / (std::numbers::pi * std::numbers::pi);
  }
};

}  // namespace demsph::analytic
