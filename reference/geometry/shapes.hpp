// Shape generators. Every generator returns a body centred on the frame origin (the centroid is the origin
// for the regular solids and boxes; for random grains the origin is the centre the planes are drawn about).
#pragma once

#include <cstdint>
#include <random>

#include "geometry/convex_polyhedron.hpp"

namespace demsph::geometry::shapes {

/// A uniform double in [0, 1) from the top 53 bits of one draw: the library's own mapping (the standard's
/// distributions are implementation-defined), so a seed gives the same numbers on every platform.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

ConvexPolyhedron box(const Vec3& size);              ///< edge lengths along x, y, z [m]
ConvexPolyhedron cube(double edge);                  ///< [m]
ConvexPolyhedron tetrahedron(double circumradius);   ///< regular; [m]
ConvexPolyhedron octahedron(double circumradius);    ///< regular; [m]
ConvexPolyhedron icosahedron(double circumradius);   ///< regular; [m]
ConvexPolyhedron dodecahedron(double circumradius);  ///< regular; [m]

/// Circumscribed "geodesic sphere": planes tangent to the sphere of radius `inradius` at the directions of
/// the face centres of an icosahedron subdivided `level` times (20·4^level faces: 20, 80, 320, ...).
ConvexPolyhedron geodesicSphere(double inradius, int level);

/// The paper's random abrasive grain: `planes` randomly oriented planes at random distances from the centre.
/// The first four normals are a randomly rotated regular tetrahedron's (each still uniform on the sphere), so
/// the set is bounded by construction; the others are uniform on the sphere. Distances are uniform in
/// [minRatio·radius, radius]. Planes that cut nothing are dropped, so the grain has at most `planes` faces.
/// Reproducible: a std::mt19937_64 stream from `seed` with the library's own uniform mapping (no
/// implementation-defined distributions), identical on every platform.
struct RandomGrainParams {
  int planes = 18;  ///< number of planes, 4 … 200
  std::uint64_t seed = 1;
  double radius = 1.0;    ///< largest plane distance [m]
  double minRatio = 0.7;  ///< smallest plane distance / radius, in (0, 1]
};
std::vector<Plane> randomGrainPlanes(const RandomGrainParams& params);
ConvexPolyhedron randomGrain(const RandomGrainParams& params);

}  // namespace demsph::geometry::shapes
