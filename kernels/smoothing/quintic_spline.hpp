// Quintic B-spline smoothing kernel, support 3h (Morris, Fox & Zhu, J. Comput. Phys. 136 (1997) 214,
// doi 10.1006/jcph.1997.5776, Eq. 14):
//   f(q) = (3 − q)⁵ − 6 (2 − q)⁵ + 15 (1 − q)⁵ (0 ≤ q < 1),  (3 − q)⁵ − 6 (2 − q)⁵ (1 ≤ q < 2),
//          (3 − q)⁵ (2 ≤ q < 3),  0 (q ≥ 3);
//   σ_1 = 1/120, σ_2 = 7/(478π), σ_3 = 1/(120π).
// σ_3 is often quoted as 3/(359π); integrating the pieces exactly gives ∫_0^3 4π q² f dq = 120π, so that
// value normalises to 360/359 (0.28 % too much): the property suite checks ∫W = 1 in every dimension.
#pragma once

#include <numbers>
#include <string_view>

namespace demsph::kernels {

struct QuinticSpline {
  static constexpr std::string_view name = "quintic_spline";
  static constexpr double support = 3.0;

  template <class Real>
  static constexpr Real sigma(int dim) {
    return dim == 1   ? Real(1) / Real(120)
           : dim == 2 ? Real(7) / (Real(478) * std::numbers::pi_v<Real>)
                      : Real(1) / (Real(120) * std::numbers::pi_v<Real>);
  }
  template <class Real>
  static constexpr Real f(Real q, int /*dim*/ = 3) {
    Real w = 0;
    if (q < Real(3)) w += pow5(Real(3) - q);
    if (q < Real(2)) w -= Real(6) * pow5(Real(2) - q);
    if (q < Real(1)) w += Real(15) * pow5(Real(1) - q);
    return w;
  }
  template <class Real>
  static constexpr Real dfdq(Real q, int /*dim*/ = 3) {
    Real d = 0;
    if (q < Real(3)) d -= Real(5) * pow4(Real(3) - q);
    if (q < Real(2)) d += Real(30) * pow4(Real(2) - q);
    if (q < Real(1)) d -= Real(75) * pow4(Real(1) - q);
    return d;
  }

 private:
  template <class Real>
  static constexpr Real pow4(Real x) {
    const Real x2 = x * x;
    return x2 * x2;
  }
  template <class Real>
  static constexpr Real pow5(Real x) {
    return pow4(x) * x;
  }
};

}  // namespace demsph::kernels
