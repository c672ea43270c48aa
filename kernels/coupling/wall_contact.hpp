// What a contact-law wall coupling (kernels/coupling/virtual_particle.hpp) is given and shares: one SPH
// particle against one solid surface point (WallContact), the fluid's constants (WallFluid) and the normal
// repulsion of Nassauer, Liedke & Kuna (2016), Eq. 37, that both of the paper's kind use
// (doi 10.1007/s40571-015-0097-9).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace demsph::kernels {

/// One SPH particle against one solid surface point.
struct WallContact {
  double distance = 0.0;                              ///< δ, particle to surface, clamped ≥ δ_min [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, from the surface to the particle [-]
  Eigen::Vector3d relativeVelocity = Eigen::Vector3d::Zero();  ///< v_a − v_surface [m/s]
  double density = 0.0;                                        ///< ρ_a [kg/m³]
};

/// The fluid constants a wall coupling uses.
struct WallFluid {
  double spacing = 0.0;  ///< lattice spacing l [m]
  double h = 0.0;        ///< smoothing length [m]
  double B = 0.0;        ///< Tait pressure constant, the wall repulsion's stiffness [Pa]
  double chi = 1.0;      ///< Tait exponent, the repulsion's exponent [-]
  double eta = 0.0;      ///< dynamic viscosity [Pa s]
  double mass = 0.0;     ///< SPH particle mass [kg]
};

/// The smallest distance a law is evaluated at, in units of l: the repulsion there is 9 l² B (χ = 1).
inline constexpr double kMinDistanceOverL = 0.05;

/// Eq. 37: the force on the SPH particle along the contact normal [N], ≥ 0.
inline double wallRepulsion(const WallFluid& f, double distance) {
  const double l = f.spacing;
  if (!(2.0 * distance < l)) return 0.0;
  const double ratio = l / (2.0 * distance);
  const double power = f.chi == 1.0 ? ratio : std::pow(ratio, f.chi);
  return l * l * f.B * (power - 1.0);
}

}  // namespace demsph::kernels
