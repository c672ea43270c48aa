// Overlap of two convex polyhedra: the DEM contact geometry of Nassauer, Liedke & Kuna (2016), §2
// (doi 10.1007/s40571-015-0097-9). The overlap is the polyhedron bounded by the half-spaces of both bodies.
//
// Conventions (both bodies in one frame, normally the world frame):
//   volume   Vo: volume of A ∩ B [m³];
//   centroid Co: its centroid [m], the point where the contact force acts;
//   normal  n_f: Eq. 4 over the overlap faces that lie on A's planes, n_f = Σ A_i n_i / |Σ A_i n_i| with n_i
//               the outward normals of A: it points from A into B. The force of A on B is +Fn·n_f and the
//               force on A is −Fn·n_f. The faces on B's planes sum to exactly −Σ A_i n_i (a closed surface),
//               so swapping A and B flips n_f.
//               If the overlap's faces all lie on one body (B inside A, or A inside B) the sum is zero; n_f
//               is then the unit vector from A's centroid to B's centroid, or zero if they coincide (flag
//               normalFromFaces = false).
//   depth     d: extent of the overlap along n_f, max_v n_f·v − min_v n_f·v over its vertices [m]. For a
//               body with a spherical surface of radius R pressed into a plane this is the cap height, and
//               Vo = π d² (R − d/3).
// A touching contact (zero volume) and separated bodies give the empty result: overlapping = false, zeros.
#pragma once

#include <utility>
#include <vector>

#include "geometry/clip_mesh.hpp"
#include "geometry/convex_polyhedron.hpp"

namespace demsph::geometry {

struct OverlapResult {
  bool overlapping = false;
  double volume = 0.0;           ///< Vo [m³]
  Vec3 centroid = Vec3::Zero();  ///< Co [m]
  Vec3 normal = Vec3::Zero();    ///< n_f, unit, from A into B [-]
  double depth = 0.0;            ///< d [m]
  bool normalFromFaces = true;   ///< false when n_f came from the centroid fallback
};

/// Scratch storage of overlap(): the two meshes the clip alternates between, the clip's own scratch and the
/// order of B's planes. Its contents carry no meaning from one call to the next (the result does not depend
/// on them); once grown to the sizes of the bodies it meets, a call allocates nothing. One per thread.
struct OverlapWorkspace {
  ClipMesh mesh[2];
  ClipWorkspace clip;
  std::vector<std::pair<double, int>> order;
};

/// The intersection polyhedron A ∩ B (faces tagged owner 0 = A, 1 = B, finalized: merged vertices, edges,
/// its own volume, centroid and bounding radius), or nullopt if it has no volume. Early-outs: bounding
/// spheres apart, or a face plane of either body with the other body wholly outside. overlap() skips the
/// finalize step (it needs only volume, centroid, face areas and vertices).
std::optional<ConvexPolyhedron> intersection(const ConvexPolyhedron& a, const ConvexPolyhedron& b);

/// Vo, Co, n_f and d of A ∩ B (see the conventions above), with the caller's workspace.
OverlapResult overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, OverlapWorkspace& workspace);

/// The same with this thread's own workspace (thread_local: no allocation per call in steady state).
OverlapResult overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b);

}  // namespace demsph::geometry
