// The clipping of a convex face mesh by a plane without heap allocation in steady state: the hot path of the
// DEM overlap (Nassauer, Liedke & Kuna 2016, §2; doi 10.1007/s40571-015-0097-9) and of the construction from
// planes (Eq. 1).
//
// ClipMesh holds a polyhedron's face mesh in flat arrays (vertices, faces, and every face loop concatenated
// in one index array), so that a mesh reused from call to call keeps its capacity. ClipWorkspace::clip is the
// Sutherland–Hodgman clip of ConvexPolyhedron (convex_polyhedron.hpp) on such meshes: it keeps the same
// vertex, face and loop order, so a polyhedron clipped either way is the same bit for bit. A workspace is not
// shared between threads (one per thread: overlap() keeps a thread_local one).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "geometry/types.hpp"

namespace demsph::geometry {

class ConvexPolyhedron;

/// A face of a ClipMesh: its plane, its loop as a range of ClipMesh::loops, and its tags (see Face).
struct MeshFace {
  Plane plane;
  int first = 0;    ///< start of the loop in ClipMesh::loops
  int count = 0;    ///< vertices in the loop
  int owner = 0;    ///< which body the plane came from (0 = A, 1 = B in an overlap)
  int source = -1;  ///< index of the input plane the face lies on (-1 for construction-box planes)
};

/// A closed face mesh in flat arrays, loops counter-clockwise about the outward normals.
struct ClipMesh {
  std::vector<Vec3> vertices;  ///< [m]
  std::vector<MeshFace> faces;
  std::vector<int> loops;  ///< every face's loop, concatenated; indices into vertices

  std::span<const int> loop(const MeshFace& f) const {
    return {loops.data() + f.first, std::size_t(f.count)};
  }
  bool empty() const { return faces.empty(); }

  /// The mesh of `p` (its vertices, faces and loops in their order), reusing this mesh's storage.
  void assign(const ConvexPolyhedron& p);
};

enum class ClipOutcome {
  Unchanged,  ///< the plane cuts nothing (redundant or touching): `out` is not written
  Clipped,    ///< `out` holds the clipped mesh
  Empty,      ///< nothing of positive volume is left: `out` is unspecified
};

/// Scratch storage of the clip, kept between calls (no allocation once it has grown to the meshes' sizes; the
/// arrays only grow, and each call uses a prefix of them).
class ClipWorkspace {
 public:
  /// in ∩ {plane} into out (a different mesh than in). The face created by the cut gets (owner, source);
  /// `eps` [m]: a vertex within eps of the plane counts as on it.
  ClipOutcome clip(const ClipMesh& in, ClipMesh& out, const Plane& plane, int owner, int source, double eps);

 private:
  std::vector<double> s_;                            // signed distances of in's vertices [m]
  std::vector<int> newIndex_;                        // in's vertex → kept index, or -1
  std::vector<Vec3> verts_;                          // the kept vertices, then the cut vertices [m]
  std::vector<char> onCap_;                          // per verts_: within eps of the plane
  std::vector<std::pair<std::uint64_t, int>> cuts_;  // cut edge (lo << 32 | hi) → verts_ index
  std::vector<MeshFace> faces_;                      // the clipped faces, loops into loops_ (verts_ indices)
  std::vector<int> loops_;
  std::vector<char> used_;                       // per verts_: in some kept face
  std::vector<std::pair<double, int>> byAngle_;  // the cap's vertices by angle about the normal
  std::vector<int> remap_;                       // verts_ index → out's vertex index, or -1
};

/// Vector area ½ Σ (v_k − v_0) × (v_k+1 − v_0) of a face loop (faceVectorArea's arithmetic) [m²].
Vec3 faceVectorArea(const ClipMesh& mesh, const MeshFace& face);

}  // namespace demsph::geometry
