// Wendland C2 smoothing kernel, support 2h (Wendland, Adv. Comput. Math. 4 (1995) 389; in the form of Dehnen
// & Aly, MNRAS 425 (2012) 1068, doi 10.1111/j.1365-2966.2012.21526.x, with support 2h). With x = q/2:
//   2D, 3D: f = (1 − x)⁴ (4x + 1),      σ_2 = 7/(4π), σ_3 = 21/(16π);
//   1D    : f = (1 − x)³ (3x + 1),      σ_1 = 5/8     (the C2 function of one dimension is a different one).
#pragma once

#include <numbers>
#include <string_view>

namespace demsph::kernels {

struct WendlandC2 {
  static constexpr std::string_view name = "wendland_c2";
  static constexpr double support = 2.0;

  template <class Real>
  static constexpr Real sigma(int dim) {
    return dim == 1   ? Real(5) / Real(8)
           : dim == 2 ? Real(7) / (Real(4) * std::numbers::pi_v<Real>)
                      : Real(21) / (Real(16) * std::numbers::pi_v<Real>);
  }
  template <class Real>
  static constexpr Real f(Real q, int dim = 3) {
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    if (dim == 1) return t * t * t * (Real(1.5) * q + Real(1));
    const Real t2 = t * t;
    return t2 * t2 * (Real(2) * q + Real(1));
  }
  template <class Real>
  static constexpr Real dfdq(Real q, int dim = 3) {
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    if (dim == 1) return -Real(3) * q * t * t;
    return -Real(5) * q * t * t * t;
  }
};

}  // namespace demsph::kernels
