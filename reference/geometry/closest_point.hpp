// Closest point on the surface of a convex polyhedron to a point: the contact search of Nassauer, Liedke &
// Kuna (2016), §4.2, Eqs. 20–33 (doi 10.1007/s40571-015-0097-9): faces first (the foot point on a plane the
// point is outside of, accepted if it satisfies every other half-space), then edges (the projection onto the
// segment), then vertices.
//
// Defined for every point (the paper assumes it is outside):
//   outside: the exact nearest surface point; feature Face / Edge / Vertex as found; distance > 0;
//   inside : the foot point on the nearest face plane (for a convex body that foot point lies on the face);
//            feature Face; signedDistance = −distance < 0;
//   on the surface (within kClipRelTol × lengthScale of it): the point itself, distance 0, feature by the
//            number of face planes it lies on: 1 → Face, 2 → Edge, ≥ 3 → Vertex.
#pragma once

#include "geometry/convex_polyhedron.hpp"

namespace demsph::geometry {

enum class Feature { Face, Edge, Vertex };
const char* featureName(Feature f);

struct SurfacePoint {
  Vec3 point = Vec3::Zero();  ///< nearest point on the surface [m]
  Feature feature = Feature::Face;
  int index = -1;               ///< index into faces(), edges() or vertices() by feature
  double distance = 0.0;        ///< |x − point| [m]
  double signedDistance = 0.0;  ///< +distance outside, −distance inside [m]
};

SurfacePoint closestPoint(const ConvexPolyhedron& poly, const Vec3& x);

}  // namespace demsph::geometry
