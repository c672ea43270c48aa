// Stokes-flow references for the particle tests of the paper (§5.2–5.3; docs/method.md §5): drag and
// torque of a sphere (or of a body through its resistance radii), wall and periodic-image corrections, the
// regular icosahedron's geometry and Stokes resistance, and the terminal settling speed. SI units throughout.
//
// - Stokes (1851) drag F = 6π η R U; torque T = 8π η R³ (Ω − ω) on a sphere spinning at ω in fluid rotating
// at Ω
//   (Happel & Brenner, Low Reynolds Number Hydrodynamics, 1965). In simple shear u = γ̇ y x̂ the fluid
//   rotation is Ω = γ̇/2: a fixed sphere feels 8π η R³ γ̇/2 = 4π η R³ γ̇, a free one spins at γ̇/2. (The paper's
//   Eq. 41 uses γ̇ for Ω: 2× too high; method.md §5.)
// - Faxén's factor for a sphere on the centre plane between two parallel walls of gap s, λ = R/(s/2):
//   F = 6π η R U K, 1/K = 1 − 1.004λ + 0.418λ³ + 0.21λ⁴ − 0.169λ⁵ (Faxén 1923, as quoted in Happel & Brenner
//   1965, ch. 7).
// - Hasimoto (1959), J. Fluid Mech. 5, 317–328, doi:10.1017/S0022112059000222, for a simple cubic array of
//   side L: F = 6π η R U K, 1/K = 1 − 2.8373 (R/L) + 4.19 (R/L)³ − 27.4 (R/L)⁶ (with the mean pressure
//   gradient that balances the array's drag; valid for dilute arrays, R/L ≲ 0.2).
// - Regular icosahedron of circumradius R_c (edge a = 4R_c / sqrt(10 + 2√5), volume 5(3+√5)a³/12, inradius
//   (3+√5)a/(4√3), area 5√3 a², inertia (φ²/10) m a² with φ the golden ratio), and its Stokes resistance
//   radii from a boundary-element computation (data/reference/icosahedron_stokes.json, with its source:
//   R_t = 1.7252 µm, R_r = 1.7298 µm at R_c = 2 µm, scaling linearly with R_c since Stokes resistance is
//   homogeneous in the body's size).
#pragma once

#include <cmath>
#include <numbers>

#include "reference_data.hpp"

namespace demsph::analytic {

// ---- sphere (or a body through its resistance radii) ------------------------------------------------------

/// Stokes drag 6π η R U [N]: viscosity η [Pa s], (translational resistance) radius R [m], speed U [m/s].
inline double stokesDrag(double viscosity, double radius, double speed) {
  return 6.0 * std::numbers::pi * viscosity * radius * speed;
}

/// Stokes torque 8π η R³ (Ω − ω) [N m]: (rotational resistance) radius R [m], fluid rotation Ω minus the
/// body's spin ω [rad/s].
inline double stokesTorque(double viscosity, double radius, double relativeSpin) {
  return 8.0 * std::numbers::pi * viscosity * radius * radius * radius * relativeSpin;
}

/// Fluid rotation rate of simple shear u = γ̇ y x̂: Ω = γ̇/2 [rad/s] (the vorticity is −γ̇ ẑ; |Ω| = |ω_z|/2).
inline double shearRotationRate(double shearRate) {
  return 0.5 * shearRate;
}

/// Torque on a fixed (non-rotating) body in simple shear γ̇ [1/s]: 8π η R_r³ γ̇/2 [N m].
inline double fixedBodyShearTorque(double viscosity, double rotationalRadius, double shearRate) {
  return stokesTorque(viscosity, rotationalRadius, shearRotationRate(shearRate));
}

/// Spin of a torque-free sphere (or body with isotropic rotational resistance) in simple shear: γ̇/2 [rad/s].
inline double freeSpinRate(double shearRate) {
  return shearRotationRate(shearRate);
}

// ---- wall and periodic-image corrections -----------------------------------------------------------------

/// Faxén's 1/K for a sphere of radius R on the centre plane between two walls of gap s, as a function of
/// λ = R/(s/2) [-] (drag = 6π η R U · K). Valid for λ ≲ 0.5.
inline double faxenCentrePlaneInverseFactor(double lambda) {
  const double l2 = lambda * lambda, l3 = l2 * lambda;
  return 1.0 - 1.004 * lambda + 0.418 * l3 + 0.21 * l3 * lambda - 0.169 * l3 * l2;
}

/// Faxén's K for a body of radius R [m] midway between walls of gap s [m] [-].
inline double faxenCentrePlaneFactor(double radius, double gap) {
  return 1.0 / faxenCentrePlaneInverseFactor(radius / (0.5 * gap));
}

/// Hasimoto's 1/K for a simple cubic array of spheres, as a function of R/L [-] (drag = 6π η R U · K).
inline double hasimotoCubicInverseFactor(double radiusOverSide) {
  const double c = radiusOverSide, c3 = c * c * c;
  return 1.0 - 2.8373 * c + 4.19 * c3 - 27.4 * c3 * c3;
}

/// Hasimoto's K for spheres of radius R [m] in a periodic cubic box of side L [m] [-].
inline double hasimotoCubicFactor(double radius, double side) {
  return 1.0 / hasimotoCubicInverseFactor(radius / side);
}

// ---- settling -------------------------------------------------------------------------------------------

/// Terminal (Stokes) settling speed of an isolated sphere, 2 (ρ_s − ρ_f) g R² / (9 η) [m/s]: densities
/// [kg/m³], gravity g [m/s²], radius R [m], viscosity η [Pa s]. (Weight minus buoyancy = 6π η R v.)
inline double stokesSettlingSpeed(double solidDensity, double fluidDensity, double gravity, double radius,
                                  double viscosity) {
  return 2.0 * (solidDensity - fluidDensity) * gravity * radius * radius / (9.0 * viscosity);
}

/// Settling speed of a simple cubic array of side L [m] (one sphere per periodic box): the isolated speed
/// times Hasimoto's 1/K [m/s].
inline double hasimotoSettlingSpeed(double solidDensity, double fluidDensity, double gravity, double radius,
                                    double viscosity, double side) {
  return stokesSettlingSpeed(solidDensity, fluidDensity, gravity, radius, viscosity) *
         hasimotoCubicInverseFactor(radius / side);
}

// ---- regular icosahedron, as functions of the circumradius R_c [m] ----------------------------------------

namespace icosahedron {

inline const double kSqrt5 = std::sqrt(5.0);
inline constexpr double kPhi = std::numbers::phi;  ///< golden ratio (1 + √5)/2 [-]

/// Edge a = 4 R_c / sqrt(10 + 2√5) [m].
inline double edge(double circumradius) {
  return 4.0 * circumradius / std::sqrt(10.0 + 2.0 * kSqrt5);
}
/// Inradius (centre to face) (3 + √5) a / (4√3) = φ² a / (2√3) [m].
inline double inradius(double circumradius) {
  return (3.0 + kSqrt5) * edge(circumradius) / (4.0 * std::sqrt(3.0));
}
/// Volume 5 (3 + √5) a³ / 12 [m³].
inline double volume(double circumradius) {
  const double a = edge(circumradius);
  return 5.0 * (3.0 + kSqrt5) * a * a * a / 12.0;
}
/// Surface area 5√3 a² (twenty equilateral triangles) [m²].
inline double area(double circumradius) {
  const double a = edge(circumradius);
  return 5.0 * std::sqrt(3.0) * a * a;
}
/// Radius of the sphere of the same volume, (3V/(4π))^(1/3) [m].
inline double volumeEquivalentRadius(double circumradius) {
  return std::cbrt(3.0 * volume(circumradius) / (4.0 * std::numbers::pi));
}
/// Isotropic moment of inertia of the solid body over m a²: φ²/10 = 0.261803 [-].
inline constexpr double kInertiaOverMassEdgeSquared = kPhi * kPhi / 10.0;

/// Stokes translational resistance radius (drag = 6π η R_t U), proportional to R_c [m]: 1.7252 µm at
/// R_c = 2 µm (data/reference/icosahedron_stokes.json, a boundary-element computation).
inline double translationalRadius(double circumradius) {
  static const double perCircumradius =
      verification::referenceValue("icosahedron_stokes", "translational_radius", "m") /
      verification::referenceValue("icosahedron_stokes", "circumradius", "m");
  return perCircumradius * circumradius;
}
/// Stokes rotational resistance radius (torque = 8π η R_r³ Ω), proportional to R_c [m]: 1.7298 µm at
/// R_c = 2 µm (data/reference/icosahedron_stokes.json).
inline double rotationalRadius(double circumradius) {
  static const double perCircumradius =
      verification::referenceValue("icosahedron_stokes", "rotational_radius", "m") /
      verification::referenceValue("icosahedron_stokes", "circumradius", "m");
  return perCircumradius * circumradius;
}

}  // namespace icosahedron

}  // namespace demsph::analytic
