// Cubic B-spline smoothing kernel, support 2h: the kernel of Nassauer, Liedke & Kuna (2016), Eqs. 7–11
// (doi 10.1007/s40571-015-0097-9), after Monaghan & Lattanzio (1985).
//   W(r, h) = σ_D / h^D · f(q),  q = r/h,
//   f(q) = 1 − 1.5 q² + 0.75 q³ (0 ≤ q ≤ 1),  0.25 (2 − q)³ (1 < q ≤ 2),  0 (q > 2);
//   σ_1 = 2/3, σ_2 = 10/(7π), σ_3 = 1/π.
#pragma once

#include <numbers>
#include <string_view>

namespace demsph::kernels {

struct CubicSpline {
  static constexpr std::string_view name = "cubic_spline";
  static constexpr double support = 2.0;  ///< compact support radius in units of h [-]

  template <class Real>
  static constexpr Real sigma(int dim) {
    return dim == 1   ? Real(2) / Real(3)
           : dim == 2 ? Real(10) / (Real(7) * std::numbers::pi_v<Real>)
                      : Real(1) / std::numbers::pi_v<Real>;
  }
  /// Dimensionless shape f(q) (`dim` is unused: the same polynomial in every dimension).
  template <class Real>
  static constexpr Real f(Real q, int /*dim*/ = 3) {
    if (q <= Real(1)) return Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q;
    if (q < Real(2)) {
      const Real t = Real(2) - q;
      return Real(0.25) * t * t * t;
    }
    return Real(0);
  }
  /// df/dq (Eq. 11's bracket).
  template <class Real>
  static constexpr Real dfdq(Real q, int /*dim*/ = 3) {
    if (q <= Real(1)) return -Real(3) * q + Real(2.25) * q * q;
    if (q < Real(2)) {
      const Real t = Real(2) - q;
      return -Real(0.75) * t * t;
    }
    return Real(0);
  }
};

}  // namespace demsph::kernels
