// The generalised Hertz law of Nassauer, Liedke & Kuna (2016), §2, Eqs. 2–3 (doi 10.1007/s40571-015-0097-9),
// in the form method.md §2 reconstructs:
//   Fn = E* k sqrt(Vo d) (1 + c ḋ),   k = 4/(3 sqrt(π)) = 0.752253,   Fn ≥ 0,
// with Vo the overlap volume, d the indentation depth, ḋ the approach rate (positive while the bodies close)
// and c [s/m] the damping. For a sphere of radius R on a plane Vo = π d² (R − d/3), so
// Fn = (4/3) E* sqrt(R) d^1.5 sqrt(1 − d/(3R)): Hertz to O(d/R).
//
// The law has no potential in d alone (Vo depends on the shapes), so it reports no energy.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "kernels/concepts.hpp"
#include "kernels/contact/material.hpp"

namespace demsph::kernels {

struct GeneralizedHertz {
  static constexpr std::string_view name = "generalized_hertz";
  /// k of Eq. 2 [-].
  static constexpr double k = 4.0 / (3.0 * 1.7724538509055160273);  // 4 / (3 sqrt(π))

  struct Params {
    double Estar = 0.0;    ///< contact modulus E* [Pa]
    double damping = 0.0;  ///< c [s/m]
  };

  static Params mix(const Material& a, const Material& b, const PairScale&) {
    return Params{contactModulus(a, b), pairMean(a.damping, b.damping)};
  }

  /// Fn [N] for a contact of volume Vo [m³] and depth d [m] closing at ḋ [m/s].
  static double force(const Params& p, const ContactGeometry& g, double approachRate) {
    const double elastic = p.Estar * k * std::sqrt(std::max(g.volume * g.depth, 0.0));
    return std::max(elastic * (1.0 + p.damping * approachRate), 0.0);
  }

  /// Duration [s] of an undamped head-on impact at `speed` [m/s] of a sphere of radius `radius` [m] and
  /// (reduced) mass `mass` [kg] on a plane, under this law in its Hertz limit:
  /// t_c = 2.868 (m² / (R E*² v))^(1/5) (Johnson, Contact Mechanics, 1985, §11.4).
  static double contactTime(const Params& p, double mass, double radius, double speed) {
    return 2.8683 * std::pow(mass * mass / (radius * p.Estar * p.Estar * speed), 0.2);
  }

  /// Duration [s] of an undamped impact of a flat face of area A [m²] landing on a larger flat face, at any
  /// speed: the overlap is Vo = A d, so Fn = E* k sqrt(A) d, a linear spring K = E* k sqrt(A), and
  /// t_c = π sqrt(m/K). Far stiffer than the sphere of contactTime for a cube: its step must resolve this.
  static double faceContactTime(const Params& p, double mass, double area) {
    if (!(area > 0.0)) return std::numeric_limits<double>::infinity();
    return std::numbers::pi * std::sqrt(mass / (p.Estar * k * std::sqrt(area)));
  }
};
static_assert(NormalLaw<GeneralizedHertz>);

}  // namespace demsph::kernels
