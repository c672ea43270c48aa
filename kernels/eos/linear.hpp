// Linear (isothermal) equation of state: p = c² (ρ − ρ0), the small-compression limit of Tait (Eq. 17) with
// c² = χ B / ρ0 (Monaghan 1994, J. Comput. Phys. 110, 399). It shares TaitEos::Params (ρ0, B, χ) so a case
// switches EOS without changing its parameters.
#pragma once

#include <cmath>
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
};

}  // namespace demsph::kernels
