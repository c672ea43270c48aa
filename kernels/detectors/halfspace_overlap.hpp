// Exact half-space overlap detector: the DEM contact of Nassauer, Liedke & Kuna (2016), §2 and Eq. 4
// (doi 10.1007/s40571-015-0097-9). The overlap polyhedron of both bodies' half-spaces gives Vo, Co, n_f and
// the depth d (geometry/overlap.hpp). Gives up nothing geometrically; it costs a clip of A by every plane of
// B (after bounding-sphere and separating-face early-outs).
#pragma once

#include "geometry/overlap.hpp"
#include "kernels/concepts.hpp"

namespace demsph::kernels {

struct HalfspaceOverlap {
  static constexpr std::string_view name = "halfspace_overlap";

  static ContactGeometry detect(const geometry::ConvexPolyhedron& a, const geometry::ConvexPolyhedron& b) {
    const geometry::OverlapResult o = geometry::overlap(a, b);
    return ContactGeometry{o.overlapping, o.volume, o.centroid, o.normal, o.depth};
  }
};
static_assert(ContactDetector<HalfspaceOverlap>);

}  // namespace demsph::kernels
