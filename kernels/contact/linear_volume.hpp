// A linear volume law, as YADE's Polyhedra use (Eliáš, "DEM simulation of railway ballast using polyhedral
// elemental shapes", 2013; yade Ig2_Polyhedra_Polyhedra_PolyhedraGeom /
// Law2_PolyhedraGeom_PolyhedraPhys_Volumetric):
//   Fn = k_V Vo (1 + c ḋ),   Fn ≥ 0,
// here with the stiffness k_V = E* / R* [N/m³] (R* from the two bounding-sphere radii, so that the law has
// the units of a force and scales like Hertz with the body size; YADE takes k_V from the material directly).
// A sphere on a plane then gets Fn ≈ π E* d² (R − d/3)/R: stiffer than Hertz above d/R = (4/(3π))² ≈ 0.18,
// softer below. Kept for comparison: it ignores the depth, so it cannot know the contact's shape.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "kernels/concepts.hpp"
#include "kernels/contact/material.hpp"

namespace demsph::kernels {

struct LinearVolume {
  static constexpr std::string_view name = "linear_volume";

  struct Params {
    double kV = 0.0;       ///< volume stiffness k_V [N/m³]
    double damping = 0.0;  ///< c [s/m]
  };

  static Params mix(const Material& a, const Material& b, const PairScale& s) {
    return Params{contactModulus(a, b) / s.reducedRadius(), pairMean(a.damping, b.damping)};
  }

  static double force(const Params& p, const ContactGeometry& g, double approachRate) {
    return std::max(p.kV * g.volume * (1.0 + p.damping * approachRate), 0.0);
  }

  /// Duration [s] of an undamped impact at `speed` of a sphere (radius R, mass m) on a plane under
  /// Fn = k_V π R d²: energy balance gives d_max = (3 m v² / (2 π k_V R))^(1/3) and
  /// t_c = 2 (d_max / v) ∫₀¹ dx / sqrt(1 − x³) = 2.80436 d_max / v.
  static double contactTime(const Params& p, double mass, double radius, double speed) {
    const double dMax = std::cbrt(3.0 * mass * speed * speed / (2.0 * std::numbers::pi * p.kV * radius));
    return 2.0 * 1.4021821 * dMax / speed;
  }

  /// Duration [s] of an undamped impact of a flat face of area A [m²] on a larger flat face: Vo = A d, so
  /// Fn = k_V A d, a linear spring, and t_c = π sqrt(m/(k_V A)), at any speed.
  static double faceContactTime(const Params& p, double mass, double area) {
    if (!(area > 0.0)) return std::numeric_limits<double>::infinity();
    return std::numbers::pi * std::sqrt(mass / (p.kV * area));
  }
};
static_assert(NormalLaw<LinearVolume>);

}  // namespace demsph::kernels
