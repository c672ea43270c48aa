// The contact material of a DEM body and how two of them combine for one contact (Nassauer, Liedke & Kuna
// 2016, §2, Eqs. 2–3; doi 10.1007/s40571-015-0097-9):
//   contact modulus  1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2   (method.md §2: the paper's text says "Young's
//   modulus";
//                                                          E* is what makes a sphere obey Hertz);
//   damping c, restitution e and friction coefficient μ of a pair: the arithmetic mean of the two bodies'
//   values (equal materials: the value itself). The paper gives no mixing rule; LIGGGHTS takes pair values
//   from a matrix.
#pragma once

#include <cmath>

namespace demsph::kernels {

struct Material {
  double E = 1e9;            ///< Young's modulus [Pa]
  double nu = 0.3;           ///< Poisson's ratio [-], in [0, 0.5)
  double damping = 0.0;      ///< c of Eq. 2 [s/m]: Fn ∝ (1 + c ḋ) (generalized_hertz, linear_volume)
  double friction = 0.0;     ///< Coulomb coefficient μ [-]
  double restitution = 1.0;  ///< coefficient of restitution e [-], in (0, 1] (hertz_liggghts only)
};

/// E* of two materials [Pa].
inline double contactModulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.nu * a.nu) / a.E + (1.0 - b.nu * b.nu) / b.E);
}

/// The pair's mean of a per-body coefficient.
inline double pairMean(double a, double b) {
  return 0.5 * (a + b);
}

/// What a normal law may know about the pair besides the materials: the radii of the two bodies' bounding
/// spheres (the paper's spherical dummies; a true sphere's radius) [m] and their masses [kg], infinite for a
/// body that does not move under forces (fixed or prescribed).
struct PairScale {
  double radiusA = 0.0;
  double radiusB = 0.0;
  double massA = INFINITY;
  double massB = INFINITY;
  /// R* = rA rB / (rA + rB) [m].
  double reducedRadius() const { return radiusA * radiusB / (radiusA + radiusB); }
  /// m* = mA mB / (mA + mB) [kg]: the other body's mass when one is infinite (infinite when both are).
  double reducedMass() const {
    if (std::isinf(massA)) return massB;
    if (std::isinf(massB)) return massA;
    return massA * massB / (massA + massB);
  }
};

}  // namespace demsph::kernels
