// Tait equation of state (Nassauer, Liedke & Kuna 2016, Eq. 17; doi 10.1007/s40571-015-0097-9):
//   p = B ((ρ/ρ0)^χ − 1),   speed of sound c = sqrt(χ B / ρ0)  (at ρ = ρ0).
#pragma once

#include <cmath>
#include <limits>
#include <string_view>

namespace demsph::kernels {

struct TaitEos {
  static constexpr std::string_view name = "tait";
  struct Params {
    double rho0 = 1000.0;  ///< reference density [kg/m³]
    double B = 1e5;        ///< pressure constant [Pa]
    double chi = 7.0;      ///< exponent χ [-]
  };
  template <class Real>
  static Real pressure(const Params& p, Real rho) {
    const Real ratio = rho / Real(p.rho0);
    const Real powered = p.chi == 1.0 ? ratio : p.chi == 7.0 ? pow7(ratio) : std::pow(ratio, Real(p.chi));
    return Real(p.B) * (powered - Real(1));
  }
  /// Reference speed of sound c0 = sqrt(χ B/ρ0) [m/s].
  static double soundSpeed(const Params& p) { return std::sqrt(p.chi * p.B / p.rho0); }
  /// The density at depth d in a column at rest under gravity g, with p = 0 at d = 0: the solution of
  /// dp/dd = ρ g, i.e. ρ/ρ0 = (1 + (χ−1) g d/c0²)^(1/(χ−1)) (exp(g d/c0²) for χ = 1). gDepth = g·d [m²/s²].
  static double hydrostaticDensity(const Params& p, double gDepth) {
    const double s = gDepth / (p.chi * p.B / p.rho0);
    return p.rho0 * (p.chi == 1.0 ? std::exp(s) : std::pow(1.0 + (p.chi - 1.0) * s, 1.0 / (p.chi - 1.0)));
  }
  /// The inverse of pressure(): ρ = ρ0 (1 + p/B)^(1/χ) [kg/m³], for p > −B (NaN at and below −B, where no
  /// density has that pressure).
  static double density(const Params& p, double pressure) {
    const double ratio = 1.0 + pressure / p.B;
    if (!(ratio > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return p.rho0 * (p.chi == 1.0 ? ratio : std::pow(ratio, 1.0 / p.chi));
  }

 private:
  template <class Real>
  static Real pow7(Real x) {
    const Real x2 = x * x;
    return x2 * x2 * x2 * x;
  }
};

}  // namespace demsph::kernels
