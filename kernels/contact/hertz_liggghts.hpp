// Hertz with LIGGGHTS' damping: `pair gran model hertz` of LIGGGHTS 3.8 (src/normal_model_hertz.h, the
// CFDEMproject/LIGGGHTS-PUBLIC sources; its doc/gran_model_hertz.html), for the cross-check of issue 6:
//   Fn = kn d + γn ḋ,   kn = (4/3) E* sqrt(R* d),
//   γn = −2 sqrt(5/6) β sqrt(Sn m*),   Sn = 2 E* sqrt(R* d),   β = ln e / sqrt(ln² e + π²)  (β ≤ 0),
// with d the indentation depth, ḋ the approach rate (positive while closing), E* the contact modulus
// (material.hpp; LIGGGHTS' Y*), R* = rA rB/(rA + rB) the reduced radius, m* the reduced mass (a fixed or
// prescribed body counts as infinitely heavy; two of them, m* = ∞, get no damping term: see force()) and e
// the pair's coefficient of restitution. Like LIGGGHTS by default (limitForce off), the force is not clipped:
// it turns tensile at the end of a damped impact.
//
// On two true spheres (the `sphere` shape) d is the exact overlap and this is LIGGGHTS' law, term for term;
// on polyhedra it is Hertz between the bounding spheres' radii with the polyhedral overlap's depth, a variant
// with no claim of accuracy (it ignores the shape, like linear_volume ignores the depth).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "kernels/concepts.hpp"
#include "kernels/contact/material.hpp"

namespace demsph::kernels {

struct HertzLiggghts {
  static constexpr std::string_view name = "hertz_liggghts";

  struct Params {
    double Estar = 0.0;  ///< E* [Pa]
    double Rstar = 0.0;  ///< R* [m]
    double mstar = 0.0;  ///< m* [kg]
    double beta = 0.0;   ///< β [-], in [−1, 0]
  };

  /// β of a coefficient of restitution e in (0, 1] [-].
  static double betaOf(double e) {
    const double l = std::log(e);
    return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  }

  static Params mix(const Material& a, const Material& b, const PairScale& s) {
    return Params{contactModulus(a, b), s.reducedRadius(), s.reducedMass(),
                  betaOf(pairMean(a.restitution, b.restitution))};
  }

  static double force(const Params& p, const ContactGeometry& g, double approachRate) {
    const double sqrtval = std::sqrt(p.Rstar * std::max(g.depth, 0.0));
    const double kn = 4.0 / 3.0 * p.Estar * sqrtval;
    const double Sn = 2.0 * p.Estar * sqrtval;
    // sqrt(5/6) as LIGGGHTS writes it. Two bodies that forces cannot move (both fixed or prescribed: m*
    // infinite; `inspect` reports such a pair, a run never pairs them) have no impact to damp: γn is chosen
    // so that a free impact rebounds with e, it grows as sqrt(m*) and has no finite value at m* = ∞, where
    // the relative motion is prescribed and e means nothing. Their force is the elastic term alone (0 × ∞
    // gave NaN).
    const double gamman = p.beta == 0.0 || std::isinf(p.mstar)
                              ? 0.0
                              : -2.0 * 0.91287092917527685576 * p.beta * std::sqrt(Sn * p.mstar);
    return kn * g.depth + gamman * approachRate;
  }

  /// Undamped Hertz impact duration, as GeneralizedHertz::contactTime (Johnson 1985, §11.4) [s].
  static double contactTime(const Params& p, double mass, double radius, double speed) {
    return 2.8683 * std::pow(mass * mass / (radius * p.Estar * p.Estar * speed), 0.2);
  }

  /// The force depends on the depth and the bounding radii only, not on the overlap's shape: a face landing
  /// on a face is no stiffer than contactTime's sphere. +inf [s].
  static double faceContactTime(const Params&, double, double) {
    return std::numeric_limits<double>::infinity();
  }
};
static_assert(NormalLaw<HertzLiggghts>);

}  // namespace demsph::kernels
