// The particles a solid body carries for the dummy-particle wall coupling
// (kernels/coupling/dummy_particles.hpp; Adami, Hu & Adams, J. Comput. Phys. 231 (2012) 7057,
// doi 10.1016/j.jcp.2012.05.005): a shell of particles under the body's surface, generated once per shape in
// its own frame and moved rigidly with it.
//
// Construction: a cubic lattice of spacing l in the body frame (shellLattice: one axis along the normal of
// the body's largest face, one along that face's first edge, the origin at that edge's first vertex, so that
// a box whose edges are multiples of l, a tile of edge l among them, is cut into whole cells). Every lattice
// cell is intersected with the body; each non-empty piece whose centroid lies less than `depth` under the
// surface is one particle, at the piece's centroid, carrying the piece's volume. The pieces tile the body
// (minus its core deeper than `depth`), so:
//   Σ V_i = V (core excluded) and Σ V_i x_i = V c exactly (c the centroid; the first moment of each piece is
//   its volume times its centroid);
// a face that falls on a lattice plane has its first layer of particles at exactly l/2 beneath it, with
// V_i = l³; elsewhere the cut cells carry their cut volume at their centroid. A fluid on the cubic lattice of
// spacing l outside the body and these particles inside it then represent space without gap or overlap in the
// mean, at any orientation and position of the body relative to the fluid's lattice (the case builder keeps
// the fluid's lattice sites that lie outside the body: scene.cpp).
#pragma once

#include <vector>

#include "geometry/convex_polyhedron.hpp"

namespace demsph::geometry {

/// One particle of a body's shell, in the frame of the shape it was made from.
struct ShellParticle {
  Vec3 position = Vec3::Zero();  ///< centroid of its piece of the body [m]
  double volume = 0.0;           ///< volume of its piece [m³]
};

/// The lattice the shell is cut on: x_body = origin + axes · (i, j, k) l for the cell corners [m].
struct ShellLattice {
  Vec3 origin = Vec3::Zero();
  Mat3 axes = Mat3::Identity();  ///< orthonormal columns, right-handed
};

/// The volume of the axis-aligned cube of edge `edge` [m] centred at `centre` [m] that lies inside `body`
/// [m³] (both in the same frame): the cell of a fluid lattice site, for the case builder's count of the fluid
/// that fits outside the bodies.
double cubeVolumeInside(const ConvexPolyhedron& body, const Vec3& centre, double edge);

/// The lattice of a body (see the header comment): deterministic for a given shape.
ShellLattice shellLattice(const ConvexPolyhedron& body);

/// The shell of `body` on its lattice of spacing `spacing` [m], to `depth` [m] under the surface (infinite:
/// the whole body). Throws std::invalid_argument for a spacing or depth that is not positive, or more than
/// `maxParticles` particles.
std::vector<ShellParticle> shellParticles(const ConvexPolyhedron& body, double spacing, double depth,
                                          std::size_t maxParticles = 50'000'000);

}  // namespace demsph::geometry
