// Wall couplings between one SPH particle and one solid surface (Nassauer, Liedke & Kuna 2016, §4,
// doi 10.1007/s40571-015-0097-9). The coupling loop (reference/coupling) finds, for an SPH particle a and a
// body (or a rigid assembly of bodies), the closest surface point and gives a law a WallContact: the
// distance δ from the particle to the surface, the unit normal from the surface to the particle, and the
// velocity of the particle relative to the surface point. A law returns the particle's acceleration; the
// body gets −m_a times it at the surface point (Newton's third law, with its torque).
//
// Both laws share the normal force of Eq. 37, modelling particle a as a cube of edge l squeezed to 2δ:
//   F = l² B ((l/(2δ))^χ − 1)  along the normal (away from the solid), if 2δ < l; else 0.
// Under a pressure p the particle rests at δ = l / (2 (1 + p/B)) (χ = 1).
//
// They differ in the shear (tangential and normal relative velocity alike, as the Morris term does):
//   VirtualParticleWall ("virtual_particle", the paper's Eq. 38): one virtual particle at the surface point,
//     moving with the surface, with a's mass and density, in the Morris term (Eq. 18) with the kernel's 1D
//     normalisation over the projected area l², σ_VP = σ_1/(h l²) (= 2/(3 h l²) for the cubic spline):
//       dv_a/dt = 2 η m r (dW_VP/dr) / (ρ_a² (r² + 0.01 h²)) · (v_a − v_s),   r = δ,  W_VP = σ_VP f(r/h).
//     Its bias on an ideal lattice (method.md §5): Couette force +5 % at s/l = 10, −56 % at s/l = 1.
//   WallIntegral ("wall_integral", ours): the Morris sum over the fluid that would lie beyond the wall, as
//     the exact integral over the half-space behind the tangent plane at the contact point, the ghost fluid
//     moving with Morris et al.'s (1997) linear extension through the wall velocity, v_g = v_s − (z/δ)(v_a −
//     v_s) at depth z behind the wall (no clamp):
//       dv_a/dt = (2η/ρ_a) (v_a − v_s) ∫_{behind} r W'(r) / (r² + 0.01 h²) (1 + z/δ) dV
//               = (2η/ρ_a) (v_a − v_s) σ_3 h⁻² [Î0(δ/h) + Î1(δ/h) h/δ],
//     Î_k(d) = ∫_d^{q_s} (ẑ − d)^k Ĝ(ẑ) dẑ, Ĝ(ẑ) = 2π ∫_ẑ^{q_s} q² f'(q)/(q² + 0.01) dq (q_s the support),
//     tabulated once per kernel (WallIntegralTable). For a linear shear flow over a half-space of continuum
//     fluid this gives the wall a stress of exactly the one the Morris term carries inside the fluid (the
//     same double integral), and the first particle sees no slip.
// δ is clamped below at kMinDistanceOverL · l (an SPH particle on or inside the surface: the largest
// repulsion, no singularity); the wall integral's drag at h/4 (WallIntegral::kMinDragDistanceOverH: below it
// the drag would make the explicit step unstable). Both laws are exact zero beyond the support (δ ≥ q_s h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include "kernels/concepts.hpp"
#include "kernels/coupling/wall_contact.hpp"
#include "kernels/smoothing/kernel.hpp"
#include "kernels/viscosity/morris.hpp"

namespace demsph::kernels {

struct VirtualParticleWall {
  static constexpr std::string_view name = "virtual_particle";
  /// The case builder keeps the fluid's lattice sites more than this × l outside a body: the rest distance of
  /// the repulsion (Eq. 37) at zero pressure [-].
  static constexpr double kFluidStandOffOverL = 0.5;

  template <SmoothingKernel K>
  struct Params {
    WallFluid fluid;
    double sigmaVP = 0.0;  ///< σ_1 / (h l²) [1/m³]
  };
  template <SmoothingKernel K>
  static Params<K> make(const WallFluid& f) {
    return Params<K>{f, K::template sigma<double>(1) / (f.h * f.spacing * f.spacing)};
  }

  /// Acceleration of the SPH particle [m/s²]: the repulsion over m and the virtual particle's Morris term.
  template <SmoothingKernel K>
  static Eigen::Vector3d acceleration(const Params<K>& p, const WallContact& c) {
    const WallFluid& f = p.fluid;
    const double r = c.distance, h = f.h;
    Eigen::Vector3d a = (wallRepulsion(f, r) / f.mass) * c.normal;
    if (r < K::support * h) {
      const double dWdr = p.sigmaVP * K::template dfdq<double>(r / h) / h;
      // The Morris pair term (Eq. 18) with b the virtual particle (a's mass and density, r_ab = δ n, |n| =
      // 1): 2 η m r W'(r) / (ρ² (r² + ε h²)) (v_a − v_b), ε = MorrisViscosity::kRegularisation. Written out
      // rather than through MorrisViscosity::acceleration, whose r_ab·∇W = (δ n)·(n W') rounds differently
      // from δ W' and changed the pinned state hash (thread_determinism_test) at round-off.
      const double s = 2.0 * f.eta * f.mass * r * dWdr /
                       (c.density * c.density * (r * r + MorrisViscosity::kRegularisation * h * h));
      a += s * c.relativeVelocity;
    }
    return a;
  }
};

/// Î0(d) and Î1(d) of WallIntegral on d ∈ [0, q_s] (dimensionless, in units of h), tabulated at kPoints
/// points and interpolated linearly; built by Gauss–Legendre quadrature on every polynomial piece.
template <SmoothingKernel K>
class WallIntegralTable {
 public:
  static constexpr int kPoints =
      517;  // 516 intervals: the knots at q = 1, 2 fall on the grid for supports 2 and 3

  WallIntegralTable() {
    const double qs = K::support;
    const double dq = qs / (kPoints - 1);
    // Ĝ(ẑ) on the grid by integrating downward from q_s: G[i] = 2π ∫_{ẑ_i}^{q_s} q² f'/(q² + 0.01) dq.
    std::array<double, kPoints> G{};
    for (int i = kPoints - 2; i >= 0; --i)
      G[i] = G[i + 1] + 2.0 * std::numbers::pi * gauss(i * dq, (i + 1) * dq);
    // Î_k(d_j) = ∫_{d_j}^{q_s} (ẑ − d_j)^k Ĝ(ẑ) dẑ with Ĝ piecewise linear between the grid points
    // (the trapezoid-exact integral of a linear Ĝ times (ẑ − d)^k on every interval).
    for (int j = 0; j < kPoints; ++j) {
      double i0 = 0.0, i1 = 0.0;
      for (int i = j; i < kPoints - 1; ++i) {
        const double a = (i - j) * dq, b = a + dq;  // ẑ − d at the interval's ends
        const double ga = G[i], gb = G[i + 1];
        // ∫_a^b g(u) du and ∫_a^b u g(u) du for g linear from ga to gb.
        i0 += 0.5 * (ga + gb) * dq;
        i1 += dq * (ga * (2.0 * a + b) + gb * (a + 2.0 * b)) / 6.0;
      }
      I0_[j] = i0;
      I1_[j] = i1;
    }
    step_ = dq;
  }

  double I0(double d) const { return lerp(I0_, d); }
  double I1(double d) const { return lerp(I1_, d); }

 private:
  /// ∫_a^b q² f'(q)/(q² + ε) dq (ε = MorrisViscosity::kRegularisation, 0.01), 8-point Gauss–Legendre (the
  /// integrand is smooth on one grid interval except at the kernel's knots, which fall on the grid points).
  static double gauss(double a, double b) {
    static constexpr std::array<double, 4> x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                             0.9602898564975363};
    static constexpr std::array<double, 4> w{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                             0.1012285362903763};
    const double m = 0.5 * (a + b), r = 0.5 * (b - a);
    double s = 0.0;
    for (int k = 0; k < 4; ++k)
      for (const double sign : {-1.0, 1.0}) {
        const double q = m + sign * r * x[k];
        s += w[k] * q * q * K::template dfdq<double>(q) / (q * q + MorrisViscosity::kRegularisation);
      }
    return s * r;
  }
  double lerp(const std::array<double, kPoints>& t, double d) const {
    if (!(d > 0.0)) return t[0];
    const double u = d / step_;
    const int i = static_cast<int>(u);
    if (i >= kPoints - 1) return 0.0;
    const double w = u - i;
    return (1.0 - w) * t[i] + w * t[i + 1];
  }

  std::array<double, kPoints> I0_{}, I1_{};
  double step_ = 1.0;
};

struct WallIntegral {
  static constexpr std::string_view name = "wall_integral";
  /// As VirtualParticleWall's (the same repulsion) [-].
  static constexpr double kFluidStandOffOverL = 0.5;

  template <SmoothingKernel K>
  struct Params {
    WallFluid fluid;
    double prefactor = 0.0;  ///< 2 η σ_3 / h² [Pa s/m⁵]: the acceleration is prefactor/ρ · [Î0 + Î1 h/δ] v
    const WallIntegralTable<K>* table = nullptr;
  };
  template <SmoothingKernel K>
  static Params<K> make(const WallFluid& f) {
    static const WallIntegralTable<K> table;  // built once per kernel, immutable afterwards
    return Params<K>{f, 2.0 * f.eta * K::template sigma<double>(3) / (f.h * f.h), &table};
  }

  /// The drag is evaluated at δ/h >= this [-]. The ghost factor (1 + z/δ) grows without bound as δ → 0 and
  /// with it the drag rate λ = (2η/ρ) σ_3 h⁻² |Î0 + Î1 h/δ|; the explicit step is stable for λ dt < 1
  /// (fluid_solver.hpp), which at the viscous limit 0.125 h²/ν is reached at δ ≈ h/6 for the cubic spline
  /// (λ dt = 0.44 at the lattice stand-off δ = l/2 = h/3, 0.63 at h/4, 1.0 at h/6, 5.2 at h/30). Capped at
  /// h/4, the drag of a particle pressed closer than h/4 stays that of h/4 (Morris et al. 1997 cap their
  /// ghost factor at 1.5 for the same reason); particles resting at l/2 are untouched.
  static constexpr double kMinDragDistanceOverH = 0.25;

  template <SmoothingKernel K>
  static Eigen::Vector3d acceleration(const Params<K>& p, const WallContact& c) {
    const WallFluid& f = p.fluid;
    Eigen::Vector3d a = (wallRepulsion(f, c.distance) / f.mass) * c.normal;
    const double d = std::max(c.distance / f.h, kMinDragDistanceOverH);
    if (d < K::support) {
      const double bracket = p.table->I0(d) + p.table->I1(d) / d;  // ≤ 0
      a += (p.prefactor * bracket / c.density) * c.relativeVelocity;
    }
    return a;
  }
};

}  // namespace demsph::kernels
