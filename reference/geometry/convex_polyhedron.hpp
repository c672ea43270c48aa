// Convex polyhedron as an intersection of half-spaces, with its vertex / edge / face structure.
//
// Model: Nassauer, Liedke & Kuna, "Development of a coupled DEM-SPH simulation method for polyhedral
// particles", Comp. Part. Mech. (2016), doi 10.1007/s40571-015-0097-9, §2, Eq. 1: a body is the set of points
// x with (x − a_α)·a_α <= 0 for every plane vector a_α, i.e. n_α·x <= d_α with n_α = a_α/|a_α|, d_α = |a_α|.
//
// Construction clips a box by every plane (Sutherland–Hodgman in 3D on the face loops), twice: a probe pass
// from a cube of half-size kProbeBoxFactor × D (D = largest |plane distance|, on-plane tolerance
// kProbeRelTol·D) finds the extent and detects empty and unbounded sets (a face of the probe cube survives);
// the exact pass clips a cube of twice that extent, so no intermediate vertex is far from the result.
// Tolerances, relative to the body's length scale L = 2 × (largest distance of a vertex from the vertex
// mean):
//   kClipRelTol  = 1e-11: a vertex within kClipRelTol·L of a clipping plane counts as on the plane;
//   kMergeRelTol = 1e-9 : vertices closer than kMergeRelTol·L are merged into one (their mean).
// Planes that end up with no face (fewer than three distinct vertices on them) are redundant and dropped.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "geometry/clip_mesh.hpp"
#include "geometry/types.hpp"

namespace demsph::geometry {

inline constexpr double kClipRelTol = 1e-11;
inline constexpr double kMergeRelTol = 1e-9;
inline constexpr double kProbeBoxFactor = 1e6;
inline constexpr double kProbeRelTol = 1e-9;

/// A planar convex face: its plane and its vertex loop, counter-clockwise seen from outside (right-hand rule
/// about the outward normal).
struct Face {
  Plane plane;
  std::vector<int> loop;  ///< indices into ConvexPolyhedron::vertices()
  int owner = 0;          ///< which body the plane came from (0 for a body; 0 = A, 1 = B in an overlap)
  int source = -1;        ///< index of the input plane the face lies on (-1 for construction-box planes)
};

/// An edge between two vertices, shared by exactly two faces.
struct Edge {
  std::array<int, 2> vertices;  ///< vertex indices, vertices[0] < vertices[1]
  std::array<int, 2> faces;     ///< the two adjacent face indices
};

class ConvexPolyhedron {
 public:
  ConvexPolyhedron() = default;

  /// From general half-spaces n·x <= d (n need not be unit; it is normalised). Throws GeometryError naming
  /// `name` when the set is empty, unbounded, of zero volume, has fewer than 4 faces, or an input is not
  /// finite.
  static ConvexPolyhedron fromPlanes(std::span<const Plane> planes, std::string_view name = "polyhedron");

  /// From the paper's plane vectors a_α (Eq. 1): (x − a_α)·a_α <= 0. Each a_α must be non-zero.
  static ConvexPolyhedron fromPlaneVectors(std::span<const Vec3> vectors,
                                           std::string_view name = "polyhedron");

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Face>& faces() const { return faces_; }
  const std::vector<Edge>& edges() const { return edges_; }

  /// Volume-weighted centroid [m] and the radius of the smallest centroid-centred sphere holding every vertex
  /// (the paper's spherical dummy) [m]; cached at construction, carried along by transformed().
  const Vec3& centroid() const { return centroid_; }
  double boundingRadius() const { return boundingRadius_; }
  double volume() const { return volume_; }
  /// L = 2 × largest distance of a vertex from the vertex mean [m] (rotation invariant): the scale of the
  /// relative tolerances.
  double lengthScale() const { return lengthScale_; }
  bool empty() const { return faces_.empty(); }

  /// The same body placed by `pose` (world-frame vertices and planes; topology unchanged).
  ConvexPolyhedron transformed(const Pose& pose) const;
  /// *this = src.transformed(pose), reusing this body's storage (no allocation when the topology sizes fit:
  /// the DEM re-places every body every step).
  void assignTransformed(const ConvexPolyhedron& src, const Pose& pose);

  /// This ∩ {plane}: the face created by the cut gets (owner, source). Returns std::nullopt when nothing of
  /// positive volume is left (touching counts as empty). Does not merge vertices or rebuild edges: the result
  /// is for volume, centroid and face areas (call finalize() for full topology).
  std::optional<ConvexPolyhedron> clipped(const Plane& plane, int owner, int source) const;

  /// The same clip in place, with an explicit on-plane tolerance `eps` [m] (the hot path of the overlap).
  /// Returns false when no volume is left; *this is then unspecified.
  bool clipInPlace(const Plane& plane, int owner, int source, double eps);

  /// Merge vertices within kMergeRelTol, drop degenerate faces, build edges, check closure, cache the
  /// centroid, volume and bounding radius. Throws GeometryError naming `name` if the surface is not closed.
  void finalize(std::string_view name);

  /// The polyhedron of a clip mesh, finalized (throws GeometryError naming `name` like finalize()).
  static ConvexPolyhedron fromMesh(const ClipMesh& mesh, std::string_view name);

  /// Low-level constructor for already consistent data (closed surface, CCW loops); finalize() is called.
  ConvexPolyhedron(std::vector<Vec3> vertices, std::vector<Face> faces, std::string_view name);

 private:
  friend struct Clipper;
  ConvexPolyhedron(std::vector<Vec3> vertices, std::vector<Face> faces, double lengthScale)
      : vertices_(std::move(vertices)), faces_(std::move(faces)), lengthScale_(lengthScale) {}
  std::vector<Vec3> vertices_;
  std::vector<Face> faces_;
  std::vector<Edge> edges_;
  Vec3 centroid_ = Vec3::Zero();
  double boundingRadius_ = 0.0;
  double volume_ = 0.0;
  double lengthScale_ = 0.0;
};

/// Vector area ½ Σ v_i × v_{i+1} of a face loop: its norm is the face area, its direction the outward normal.
Vec3 faceVectorArea(const ConvexPolyhedron& poly, const Face& face);

}  // namespace demsph::geometry
