// Head-on collision of two bodies through a normal contact law: a brute-force oracle (collide) and the closed
// forms of Hertz, for the verification of the DEM contact laws (paper §2, Eqs. 2–3; docs/method.md
// §2). SI units throughout.
//
// The relative motion along the line of centres of two bodies of reduced mass m* = m1 m2 / (m1 + m2) that
// meet at relative speed v0 is, in the overlap δ (positive in contact) and its rate δ̇ (positive while
// closing),
//
//   m* δ̈ = −F(δ, δ̇),   δ(0) = 0,   δ̇(0) = v0,                                                        (1)
//
// until δ returns to 0 at the contact time t_c; the rebound speed is −δ̇(t_c) and the restitution −δ̇(t_c)/v0.
// collide() integrates (1) with Boost.Odeint's Dormand–Prince 5(4) pair (runge_kutta_dopri5, controlled,
// dense output; Dormand & Prince 1980, J. Comput. Appl. Math. 6, 19–26, doi:10.1016/0771-050X(80)90013-3):
// - The end of the contact is located by Hénon's trick (Hénon 1982, Physica D 5, 412–414,
//   doi:10.1016/0167-2789(82)90034-3): from the start of the time step in which δ changes sign, δ becomes the
//   independent variable, dt/dδ = 1/δ̇, dδ̇/dδ = −F/(m* δ̇), and one integration from that δ down to exactly 0
//   yields t_c and δ̇(t_c) to the integrator's accuracy; the force is never evaluated at δ < 0 on that path.
//   (During time integration a stage at δ < 0, only possible in the step that crosses 0 and is then
//   discarded, sees F = 0.)
// - Peak force and maximum depth: each step's dense output is sampled at kSamplesPerStep + 1 points and the
//   best sample refined by Brent's method (boost::math::tools::brent_find_minima), so the extrema between
//   steps are found to the accuracy of the trajectory (the dense output's), not to the step size.
// - The force is used as given: tensile values (F < 0) are not clipped; a law that clips does so itself.
//
// Hertz (1882); Johnson, Contact Mechanics (CUP 1985), §11.4: for F = (4/3) E* sqrt(R*) δ^{3/2} energy
// conservation gives the maximum depth δmax = (15 m* v0² / (16 E* sqrt(R*)))^{2/5}, and the contact time is
//
//   t_c = 2 (δmax / v0) ∫₀¹ dx / sqrt(1 − x^{5/2}) = 2 (δmax / v0) · (2/5) B(2/5, 1/2)       (2)
//
// (substitute u = x^{5/2}: dx = (2/5) u^{-3/5} du, a Beta integral): (2/5) Γ(2/5) Γ(1/2) / Γ(9/10) =
// 1.4716375922 (std::tgamma; tanh-sinh quadrature of the integral agrees to 1e-15, collision_test.cpp), so
// t_c = 2.9432751843 δmax/v0 (the "2.94" of the textbooks).
//
// Force laws for collide() (functions of δ [m], δ̇ [m/s] returning F [N]):
// - hertzLiggghtsForce: LIGGGHTS 3.8 `model hertz` (src/normal_model_hertz.h, default limitForce off):
//   kn = (4/3) E* sqrt(R* δ), Sn = 2 E* sqrt(R* δ), β = ln e / sqrt(ln² e + π²),
//   γn = −2 sqrt(5/6) β sqrt(Sn m*), F = kn δ + γn δ̇ (the Hertzian dashpot of Tsuji, Tanaka & Ishida 1992,
//   Powder Technol. 71, 239–250, doi:10.1016/0032-5910(92)88030-L).
// - generalizedHertzSphereForce: the paper's law F = E* k sqrt(V δ) (1 + c δ̇), k = 4/(3 sqrt(π)), clipped at
//   F ≥ 0 (Nassauer et al. 2016, Eq. 2; method.md §2), on two true spheres, V the exact lens volume.
#pragma once

#include <algorithm>
#include <array>
#include <boost/math/tools/minima.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace demsph::analytic {

/// What collide() reports about one collision (SI).
struct CollisionResult {
  double contactTime = 0.0;   ///< t_c: first t > 0 with δ(t) = 0 [s]
  double peakForce = 0.0;     ///< max of F(δ, δ̇) over [0, t_c] [N]
  double reboundSpeed = 0.0;  ///< −δ̇(t_c): relative separation speed after the contact (> 0) [m/s]
  double maxDepth = 0.0;      ///< max of δ over [0, t_c] [m]
};

namespace collision_detail {

using State = std::array<double, 2>;

inline constexpr int kSamplesPerStep = 8;  ///< dense-output samples per step for the extrema [-]
inline constexpr double kTimeBoundFactor =
    1000.0;                                   ///< give up at t > this × (time of the first turnaround) [-]
inline constexpr long kMaxSteps = 1'000'000;  ///< give up after this many steps (no turnaround) [-]
inline constexpr int kMaxRetries = 60;        ///< consecutive shortened retries of a crossing step [-]

/// Maximum of g over [a, b]: kSamplesPerStep + 1 equidistant samples, the best one refined by Brent's method
/// between its neighbours (to half the double digits in the abscissa, which is enough at a smooth maximum,
/// where the value's error is second order in the abscissa's). Never below the best sample.
template <class G>
double maximumOnInterval(G&& g, double a, double b) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  auto at = [&](int i) { return i == kSamplesPerStep ? hi : lo + (hi - lo) * i / kSamplesPerStep; };
  double best = -std::numeric_limits<double>::infinity();
  int bestIndex = 0;
  for (int i = 0; i <= kSamplesPerStep; ++i) {
    const double v = g(at(i));
    if (v > best) best = v, bestIndex = i;
  }
  // Brent on u ∈ [0, 1] across the best sample's neighbours: Boost's tolerance has an absolute part
  // (2^-bits/4), which in seconds would be far too coarse.
  const double left = at(std::max(bestIndex - 1, 0)), right = at(std::min(bestIndex + 1, kSamplesPerStep));
  auto x = [&](double u) { return left + (right - left) * u; };
  std::uintmax_t iterations = 200;
  const auto [u, negMax] = boost::math::tools::brent_find_minima(
      [&](double v) { return -g(x(v)); }, 0.0, 1.0, std::numeric_limits<double>::digits / 2, iterations);
  (void)u;
  return std::max(best, -negMax);
}

/// A rough time scale of the collision, only used for the first trial step: the T at which the impulse
/// F(v0 T, v0) T reaches the momentum m* v0 (by halving/doubling from 1 s). The step controller corrects it.
template <class F>
double impulseTimeScale(F& force, double reducedMass, double impactSpeed) {
  auto ratio = [&](double T) {
    return force(impactSpeed * T, impactSpeed) * T / (reducedMass * impactSpeed);
  };
  double T = 1.0;
  if (ratio(T) >= 1.0) {
    for (int i = 0; i < 400 && ratio(T) >= 1.0; ++i) T *= 0.5;
  } else {
    for (int i = 0; i < 400 && !(ratio(T) >= 1.0); ++i) T *= 2.0;
  }
  return T;
}

}  // namespace collision_detail

/// Integrates m* δ̈ = −F(δ, δ̇) from δ = 0, δ̇ = v0 to the end of the contact (see the file comment).
/// reducedMass m* [kg] > 0, impactSpeed v0 [m/s] > 0; force(δ [m], δ̇ [m/s]) -> F [N], positive repulsive,
/// called for δ ≥ 0 only (F = 0 is used for δ < 0). relTol: the relative tolerance of the step control (per
/// component, no absolute part) [-]. Measured errors at the default 1e-10 (collision_test.cpp), falling in
/// proportion to relTol: Hertz and the linear spring-dashpot, contact time ≤ 3e-11, peak force and maximum
/// depth ≤ 5e-11, rebound ≤ 2e-10 relative; the LIGGGHTS Hertzian dashpot (damping ∝ δ^{1/4}, not smooth at
/// contact), rebound ≤ 3e-9. Throws std::invalid_argument on bad input, std::runtime_error if the contact
/// does not end (sticking, or an endless approach) within kTimeBoundFactor × the time of the first
/// turnaround, within kMaxSteps steps, or if the state stops being finite.
template <class Force>
CollisionResult collide(double reducedMass, double impactSpeed, Force force, double relTol = 1e-10) {
  namespace odeint = boost::numeric::odeint;
  using collision_detail::State;
  if (!(reducedMass > 0.0) || !(impactSpeed > 0.0) || !(relTol > 0.0 && relTol < 1.0))
    throw std::invalid_argument("collide: needs reducedMass > 0, impactSpeed > 0, 0 < relTol < 1");
  const double m = reducedMass;
  auto F = [&](double delta, double rate) -> double {
    return delta < 0.0 ? 0.0 : double(force(delta, rate));
  };
  // (δ, δ̇) in time t.
  auto timeRhs = [&](const State& x, State& dxdt, double) {
    dxdt[0] = x[1];
    dxdt[1] = -F(x[0], x[1]) / m;
  };
  // (t, δ̇) in δ (Hénon): valid while δ̇ < 0.
  auto depthRhs = [&](const State& y, State& dyds, double s) {
    dyds[0] = 1.0 / y[1];
    dyds[1] = -F(s, y[1]) / (m * y[1]);
  };
  auto makeStepper = [&] {
    return odeint::make_dense_output(0.0, relTol, odeint::runge_kutta_dopri5<State>());
  };

  // From (t0, δ0 > 0, δ̇0 < 0): integrate in δ from δ0 down to exactly 0. Returns (t_c, δ̇(t_c), the peak
  // force on the way), or nothing if δ̇ loses half its size on the way (the bodies turn around before
  // δ = 0, or nearly: the time step must be shortened instead).
  struct Exit {
    double time, rate, peak;
  };
  auto exitInDepth = [&](double t0, double delta0, double rate0) -> std::optional<Exit> {
    auto st = makeStepper();
    st.initialize(State{t0, rate0}, delta0, -delta0);
    double peak = -std::numeric_limits<double>::infinity();
    for (long n = 0; st.current_time() > 0.0; ++n) {
      if (n > collision_detail::kMaxSteps)
        throw std::runtime_error("collide: no end of the exit integration");
      const double remaining = -st.current_time();
      if (st.current_time_step() < remaining) {  // the next step would pass δ = 0: land on it exactly
        const State y = st.current_state();
        st.initialize(y, st.current_time(), remaining);
      }
      st.do_step(depthRhs);
      const State y1 = st.current_state();
      if (!(y1[1] <= 0.5 * rate0) || !std::isfinite(y1[0])) return std::nullopt;
      peak = std::max(peak, collision_detail::maximumOnInterval(
                                [&](double s) {
                                  State z;
                                  st.calc_state(s, z);
                                  return F(s, z[1]);
                                },
                                st.previous_time(), st.current_time()));
    }
    return Exit{st.current_state()[0], st.current_state()[1], peak};
  };

  auto st = makeStepper();
  st.initialize(State{0.0, impactSpeed}, 0.0,
                1e-3 * collision_detail::impulseTimeScale(F, reducedMass, impactSpeed));
  double peak = -std::numeric_limits<double>::infinity(), depth = 0.0;
  double turnTime = -1.0;
  int retries = 0;
  for (long steps = 0;; ++steps) {
    if (steps > collision_detail::kMaxSteps)
      throw std::runtime_error("collide: the contact does not end within the step limit");
    const double t0 = st.current_time();
    const State x0 = st.current_state();
    st.do_step(timeRhs);
    const double t1 = st.current_time();
    const State x1 = st.current_state();
    if (!std::isfinite(x1[0]) || !std::isfinite(x1[1]) || !std::isfinite(t1))
      throw std::runtime_error("collide: the state is not finite (the bodies are not stopped?)");
    auto dense = [&](double t) {
      State x;
      st.calc_state(t, x);
      return x;
    };
    bool crossed = x1[0] <= 0.0;
    for (int i = 1; i < collision_detail::kSamplesPerStep && !crossed; ++i)
      crossed = dense(t0 + (t1 - t0) * i / collision_detail::kSamplesPerStep)[0] <= 0.0;
    if (!crossed) {
      peak = std::max(peak, collision_detail::maximumOnInterval(
                                [&](double t) {
                                  const State x = dense(t);
                                  return F(x[0], x[1]);
                                },
                                t0, t1));
      depth =
          std::max(depth, collision_detail::maximumOnInterval([&](double t) { return dense(t)[0]; }, t0, t1));
      if (turnTime < 0.0 && x1[1] <= 0.0) turnTime = t1;
      if (turnTime > 0.0 && t1 > collision_detail::kTimeBoundFactor * turnTime)
        throw std::runtime_error("collide: the contact does not end (the bodies stick?)");
      retries = 0;
      continue;
    }
    // δ reaches 0 in [t0, t1]: end the contact in δ from (t0, x0), or retry a shorter time step.
    if (x0[0] > 0.0 && x0[1] < 0.0) {
      if (const std::optional<Exit> exit = exitInDepth(t0, x0[0], x0[1])) {
        return CollisionResult{exit->time, std::max(peak, exit->peak), -exit->rate, std::max(depth, x0[0])};
      }
    }
    if (++retries > collision_detail::kMaxRetries)
      throw std::runtime_error("collide: cannot locate the end of the contact");
    st.initialize(x0, t0, (t1 - t0) / 8.0);
  }
}

// ---- Hertz ------------------------------------------------------------------------------------------------

/// Eq. 2: ∫₀¹ dx / sqrt(1 − x^{5/2}) = (2/5) B(2/5, 1/2) = (2/5) Γ(2/5) sqrt(π) / Γ(9/10) = 1.4716375922 [-].
inline double hertzContactTimeIntegral() {
  return 0.4 * std::tgamma(0.4) * std::sqrt(std::numbers::pi) / std::tgamma(0.9);
}

/// Closed-form Hertz impact (Johnson 1985, §11.4; F = (4/3) E* sqrt(R*) δ^{3/2}).
struct HertzImpact {
  double maxDepth = 0.0;     ///< δmax [m]
  double peakForce = 0.0;    ///< F(δmax) [N]
  double contactTime = 0.0;  ///< t_c [s]
};

/// Contact modulus E* [Pa], effective radius R* [m], reduced mass m* [kg], impact speed v0 [m/s].
inline HertzImpact hertzImpact(double Estar, double Rstar, double reducedMass, double v0) {
  const double stiffness = 4.0 / 3.0 * Estar * std::sqrt(Rstar);  // F = stiffness δ^{3/2} [N/m^{3/2}]
  const double maxDepth = std::pow(15.0 * reducedMass * v0 * v0 / (16.0 * Estar * std::sqrt(Rstar)), 0.4);
  return {maxDepth, stiffness * maxDepth * std::sqrt(maxDepth),
          2.0 * maxDepth / v0 * hertzContactTimeIntegral()};
}

// ---- force laws for collide() ---------------------------------------------------------------------------

/// LIGGGHTS 3.8 `model hertz` normal force (not clipped, see the file comment) as a function (δ [m], δ̇ [m/s])
/// -> F [N]: contact modulus E* [Pa], effective radius R* [m], reduced mass m* [kg], restitution e ∈ (0, 1].
inline auto hertzLiggghtsForce(double Estar, double Rstar, double reducedMass, double restitution) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument("hertzLiggghtsForce: needs 0 < restitution <= 1");
  const double logE = std::log(restitution);
  const double beta = logE / std::sqrt(logE * logE + std::numbers::pi * std::numbers::pi);  // ≤ 0 [-]
  const double sqrtFiveOverSix = std::sqrt(5.0 / 6.0);
  return [=](double delta, double deltaDot) -> double {
    if (!(delta > 0.0)) return 0.0;
    const double sqrtval = std::sqrt(Rstar * delta);
    const double Sn = 2.0 * Estar * sqrtval;                                            // [N/m]
    const double kn = 4.0 / 3.0 * Estar * sqrtval;                                      // [N/m]
    const double gamman = -2.0 * sqrtFiveOverSix * beta * std::sqrt(Sn * reducedMass);  // [N s/m]
    return kn * delta + gamman * deltaDot;
  };
}

/// Volume of the lens in which two spheres of radii rA, rB [m] overlap by δ [m] (centre distance
/// D = rA + rB − δ): π δ² (D² + 2D(rA + rB) − 3(rA − rB)²) / (12 D) for |rA − rB| ≤ D; the smaller sphere's
/// volume once it lies inside the other; 0 for δ ≤ 0 [m³].
inline double sphereLensVolume(double radiusA, double radiusB, double delta) {
  if (!(delta > 0.0)) return 0.0;
  const double D = radiusA + radiusB - delta, dr = radiusA - radiusB;
  if (D <= std::abs(dr)) {
    const double r = std::min(radiusA, radiusB);
    return 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  return std::numbers::pi * delta * delta * (D * D + 2.0 * D * (radiusA + radiusB) - 3.0 * dr * dr) /
         (12.0 * D);
}

/// The paper's normal law (Eq. 2) on two true spheres as a function (δ [m], δ̇ [m/s]) -> F [N]:
/// F = max(0, E* k sqrt(V δ) (1 + c δ̇)), k = 4/(3 sqrt(π)), V = sphereLensVolume(rA, rB, δ).
/// Contact modulus E* [Pa], radii rA, rB [m], damping c [s/m].
inline auto generalizedHertzSphereForce(double Estar, double radiusA, double radiusB, double damping) {
  const double k = 4.0 / (3.0 * std::sqrt(std::numbers::pi));
  return [=](double delta, double deltaDot) -> double {
    if (!(delta > 0.0)) return 0.0;
    const double V = sphereLensVolume(radiusA, radiusB, delta);
    return std::max(0.0, Estar * k * std::sqrt(V * delta) * (1.0 + damping * deltaDot));
  };
}

}  // namespace demsph::analytic
