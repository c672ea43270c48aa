// Bounding-sphere detector: both bodies replaced by their spherical dummies (centroid, farthest-vertex radius;
// Nassauer, Liedke & Kuna 2016, §2, doi 10.1007/s40571-015-0097-9, use them for the broad phase only). The
// contact is that of two spheres: depth δ = rA + rB − |cB − cA|, normal along the centre line, volume the
// exact lens volume V = π δ² (D² + 2D (rA + rB) − 3 (rA − rB)²) / (12 D) (D the centre distance; the smaller
// sphere's volume when one holds the other), acting at the middle of the overlap on the centre line,
// cA + n (rA − δ/2). With the generalised Hertz law it gives Hertz between the dummies (V ≈ π R* δ²).
//
// What it gives up: the shape. A sharp grain touches earlier, harder and along the wrong normal; its error
// against the exact overlap is measured in verification/dem (and docs/dem.md). It costs a distance.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernels/concepts.hpp"

namespace demsph::kernels {

struct BoundingSphere {
  static constexpr std::string_view name = "bounding_sphere";

  static ContactGeometry detect(const geometry::ConvexPolyhedron& a, const geometry::ConvexPolyhedron& b) {
    const geometry::Vec3 d = b.centroid() - a.centroid();
    const double D = d.norm(), ra = a.boundingRadius(), rb = b.boundingRadius();
    const double delta = ra + rb - D;
    if (!(delta > 0.0)) return {};
    ContactGeometry g;
    g.touching = true;
    g.depth = delta;
    const double rmin = std::min(ra, rb);
    if (D <= std::abs(ra - rb)) {
      g.volume = 4.0 / 3.0 * std::numbers::pi * rmin * rmin * rmin;
    } else {
      g.volume = std::numbers::pi * delta * delta * (D * D + 2.0 * D * (ra + rb) - 3.0 * (ra - rb) * (ra - rb)) /
                 (12.0 * D);
    }
    g.normal = D > 0.0 ? geometry::Vec3(d / D) : geometry::Vec3::Zero();
    g.point = a.centroid() + g.normal * (ra - 0.5 * delta);
    return g;
  }
};
static_assert(ContactDetector<BoundingSphere>);

}  // namespace demsph::kernels
