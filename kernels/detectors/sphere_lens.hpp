// The exact contact of two spheres: depth δ = rA + rB − D (D = |cB − cA|), normal along the centre line from
// A into B, volume the lens V = π δ² (D² + 2D (rA + rB) − 3 (rA − rB)²) / (12 D) (the smaller sphere's volume
// when one holds the other), acting at the middle of the overlap on the centre line, cA + n (rA − δ/2). To
// leading order V = π R* δ² (R* = rA rB / (rA + rB)), so the generalised Hertz law of Nassauer, Liedke & Kuna
// (2016, Eq. 2) gives Hertz, (4/3) E* sqrt(R*) δ^1.5, to O(δ/R*).
//
// Used by the `bounding_sphere` detector (on the bodies' spherical dummies) and by the DEM for pairs of true
// `sphere` bodies.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernels/concepts.hpp"

namespace demsph::kernels {

/// The contact of sphere A (centre cA, radius rA) with sphere B [m]; not touching unless δ > 0.
inline ContactGeometry sphereLens(const geometry::Vec3& cA, double rA, const geometry::Vec3& cB, double rB) {
  const geometry::Vec3 d = cB - cA;
  const double D = d.norm();
  const double delta = rA + rB - D;
  if (!(delta > 0.0)) return {};
  ContactGeometry g;
  g.touching = true;
  g.depth = delta;
  const double rmin = std::min(rA, rB);
  if (D <= std::abs(rA - rB)) {
    g.volume = 4.0 / 3.0 * std::numbers::pi * rmin * rmin * rmin;
  } else {
    g.volume = std::numbers::pi * delta * delta *
               (D * D + 2.0 * D * (rA + rB) - 3.0 * (rA - rB) * (rA - rB)) / (12.0 * D);
  }
  g.normal = D > 0.0 ? geometry::Vec3(d / D) : geometry::Vec3::Zero();
  g.point = cA + g.normal * (rA - 0.5 * delta);
  return g;
}

}  // namespace demsph::kernels
