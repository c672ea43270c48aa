// Bounding-sphere detector: both bodies replaced by their spherical dummies (centroid, farthest-vertex
// radius; Nassauer, Liedke & Kuna 2016, §2, doi 10.1007/s40571-015-0097-9, use them for the broad phase
// only). The contact is that of two spheres: depth δ = rA + rB − |cB − cA|, normal along the centre line,
// volume the exact lens volume (sphere_lens.hpp). With the generalised Hertz law it gives Hertz between the
// dummies (V ≈ π R* δ²).
//
// What it gives up: the shape. A sharp grain touches earlier, harder and along the wrong normal; its error
// against the exact overlap is measured in verification/dem (and docs/dem.md). It costs a distance.
#pragma once

#include "kernels/concepts.hpp"
#include "kernels/detectors/sphere_lens.hpp"

namespace demsph::kernels {

struct BoundingSphere {
  static constexpr std::string_view name = "bounding_sphere";

  static ContactGeometry detect(const geometry::ConvexPolyhedron& a, const geometry::ConvexPolyhedron& b) {
    return sphereLens(a.centroid(), a.boundingRadius(), b.centroid(), b.boundingRadius());
  }
};
static_assert(ContactDetector<BoundingSphere>);

}  // namespace demsph::kernels
