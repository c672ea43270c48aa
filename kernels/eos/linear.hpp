// Linear (isothermal) equation of state: p = c² (ρ − ρ0), the small-compression limit of Tait (Eq. 17) with
// c² = χ B / ρ0 (Monaghan 1994, J. Comput. Phys. 110, 399). It shares TaitEos::Params (ρ0, B, χ) so a case
// switches EOS without changing its parameters.
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

#include "kernels/eos/tait.hpp"

namespace demsph::kernels {

struct LinearEos {
  static constexpr std::string_view name = "linear";
  using Params = TaitEos::Params;
  template <class Real>
  static Real pressure(const Params& p, Real rho) {
    return Real(p.chi * p.B / p.rho0) * (rho - Real(p.rho0));
  }
  static double soundSpeed(const Params& p) { return TaitEos::soundSpeed(p); }
  /// The density at depth d in a column at rest under gravity g (p = 0 at d = 0): dp/dd = c² dρ/dd = ρ g,
  /// ρ = ρ0 exp(g d / c²). gDepth = g·d [m²/s²].
  static double hydrostaticDensity(const Params& p, double gDepth) {
    return p.rho0 * std::exp(gDepth / (p.chi * p.B / p.rho0));
  }
  /// The inverse of pressure(): ρ = ρ0 + p ρ0 / (χ B) [kg/m³] (NaN where that is not positive).
  static double density(const Params& p, double pressure) {
    const double rho = p.rho0 + pressure * p.rho0 / (p.chi * p.B);
    return rho > 0.0 ? rho : std::numeric_limits<double>::quiet_NaN();
  }
};

}  // namespace demsph::kernels
