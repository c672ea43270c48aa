// Exact mass properties of a convex polyhedron by tetrahedral decomposition: every face is fanned into
// triangles, each joined to an apex (the vertex mean, inside a convex body) to a tetrahedron whose volume,
// first and second moments are closed-form:
//   V_t = det[a b c]/6,  ∫x dV = V_t (a+b+c)/4,  ∫x xᵀ dV = V_t/20 · (Σ_i v_i v_iᵀ + s sᵀ), s = Σ_i v_i
// (v_0 = 0 at the apex). The inertia tensor about the centroid is ρ (tr C · 1 − C) with C the centroidal
// second-moment tensor. All quantities are in the frame the vertices are written in.
#pragma once

#include "geometry/clip_mesh.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace demsph::geometry {

struct MassProperties {
  double volume = 0.0;                    ///< [m³]
  double area = 0.0;                      ///< surface area [m²]
  double mass = 0.0;                      ///< density × volume [kg]
  Vec3 centroid = Vec3::Zero();           ///< [m]
  Mat3 inertia = Mat3::Zero();            ///< about the centroid, frame axes [kg m²]
  Vec3 principalMoments = Vec3::Zero();   ///< eigenvalues of `inertia`, ascending [kg m²]
  Mat3 principalAxes = Mat3::Identity();  ///< columns: unit principal axes matching principalMoments
  double boundingRadius = 0.0;            ///< farthest vertex from the centroid [m]
};

/// Mass properties for a uniform `density` [kg/m³] (1 gives the geometric moments).
MassProperties massProperties(const ConvexPolyhedron& poly, double density = 1.0);

/// The exact mass properties of a solid sphere of `radius` [m] centred on the origin: V = 4/3 π R³,
/// A = 4 π R², I = 2/5 m R² about every axis (principal axes: the frame's).
MassProperties sphereMassProperties(double radius, double density = 1.0);

/// Volume [m³] and volume centroid [m] only (the cheap part, used by the overlap).
struct VolumeCentroid {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
};
VolumeCentroid volumeAndCentroid(const ConvexPolyhedron& poly);
/// The same of a clip mesh, with the same arithmetic in the same order of vertices and faces (the same bits
/// as the polyhedron of that mesh).
VolumeCentroid volumeAndCentroid(const ClipMesh& mesh);

double surfaceArea(const ConvexPolyhedron& poly);

}  // namespace demsph::geometry
