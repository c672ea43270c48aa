// Overlap of two convex polyhedra (Nassauer, Liedke & Kuna 2016, §2, Eq. 4); see overlap.hpp.
#include "geometry/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "geometry/mass_properties.hpp"

namespace demsph::geometry {

namespace {

/// True if some face plane of `p` has every vertex of `q` on or outside it (a separating plane; touching
/// counts as separated).
bool separatedByFaceOf(const ConvexPolyhedron& p, const ConvexPolyhedron& q, double eps) {
  for (const Face& f : p.faces()) {
    bool allOutside = true;
    for (const Vec3& v : q.vertices())
      if (f.plane.signedDistance(v) < -eps) {
        allOutside = false;
        break;
      }
    if (allOutside) return true;
  }
  return false;
}

/// A ∩ B as a clipped face mesh (faces tagged, no merge, no edges) in one of the workspace's meshes, or
/// nullptr.
const ClipMesh* clippedIntersection(const ConvexPolyhedron& a, const ConvexPolyhedron& b,
                                    OverlapWorkspace& ws) {
  if (a.empty() || b.empty()) return nullptr;
  if ((a.centroid() - b.centroid()).norm() >= a.boundingRadius() + b.boundingRadius()) return nullptr;
  const double eps = kClipRelTol * std::max(a.lengthScale(), b.lengthScale());
  if (separatedByFaceOf(a, b, eps) || separatedByFaceOf(b, a, eps)) return nullptr;
  // Clip by B's faces that face A first: they are the ones that cut, so an empty result shows early and
  // later clips work on a smaller mesh (3.4× faster on separated edge–edge pairs, 1.8× on overlapping ones).
  const Vec3 towardA = a.centroid() - b.centroid();
  const int nb = static_cast<int>(b.faces().size());
  ws.order.resize(std::size_t(nb));
  for (int i = 0; i < nb; ++i)
    ws.order[std::size_t(i)] = {-b.faces()[std::size_t(i)].plane.normal.dot(towardA), i};
  std::sort(ws.order.begin(), ws.order.end());
  // Every mesh on the way is a part of A, inside A's bounding sphere: a plane of B that the sphere lies
  // within (by a margin far above the rounding of the vertices' plane distances, 1e-12 of the coordinates'
  // size) leaves the mesh unchanged, as the clip would find vertex by vertex.
  const double margin = 1e-12 * (a.centroid().norm() + a.boundingRadius());
  int current = 0;
  ws.mesh[current].assign(a);
  for (const auto& [key, i] : ws.order) {
    const Plane& plane = b.faces()[std::size_t(i)].plane;
    if (plane.signedDistance(a.centroid()) + a.boundingRadius() + margin + 1e-12 * std::abs(plane.offset) <=
        eps)
      continue;
    switch (ws.clip.clip(ws.mesh[current], ws.mesh[1 - current], plane, 1, i, eps)) {
      case ClipOutcome::Unchanged:
        break;
      case ClipOutcome::Clipped:
        current = 1 - current;
        break;
      case ClipOutcome::Empty:
        return nullptr;
    }
  }
  return &ws.mesh[current];
}

}  // namespace

std::optional<ConvexPolyhedron> intersection(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  thread_local OverlapWorkspace workspace;
  const ClipMesh* mesh = clippedIntersection(a, b, workspace);
  if (!mesh) return std::nullopt;
  try {
    return ConvexPolyhedron::fromMesh(*mesh, "overlap");
  } catch (const GeometryError&) {
    return std::nullopt;  // an overlap too small for a valid topology (features below the merge tolerance)
  }
}

OverlapResult overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  thread_local OverlapWorkspace workspace;
  return overlap(a, b, workspace);
}

OverlapResult overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b, OverlapWorkspace& workspace) {
  OverlapResult r;
  const ClipMesh* o = clippedIntersection(a, b, workspace);
  if (!o) return r;
  const VolumeCentroid vc = volumeAndCentroid(*o);
  if (!(vc.volume > 0.0)) return r;
  r.overlapping = true;
  r.volume = vc.volume;
  r.centroid = vc.centroid;
  Vec3 sumA = Vec3::Zero();
  double areaScale = 0.0;
  for (const MeshFace& f : o->faces) {
    const Vec3 va = faceVectorArea(*o, f);
    areaScale += va.norm();
    if (f.owner == 0) sumA += va;
  }
  // A's faces of the overlap are A's surface inside B: their outward normals point from A into B.
  if (sumA.norm() > 1e-12 * areaScale) {
    r.normal = sumA.normalized();
  } else {
    r.normalFromFaces = false;
    const Vec3 d = b.centroid() - a.centroid();
    r.normal = d.norm() > kClipRelTol * a.lengthScale() ? Vec3(d.normalized()) : Vec3::Zero();
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& v : o->vertices) {
    const double t = r.normal.dot(v);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  r.depth = r.normal.squaredNorm() > 0.0 ? hi - lo : 0.0;
  return r;
}

}  // namespace demsph::geometry
