// Overlap of two convex polyhedra (Nassauer, Liedke & Kuna 2016, §2, Eq. 4); see overlap.hpp.
#include "geometry/overlap.hpp"

#include <algorithm>
#include <limits>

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

}  // namespace

std::optional<ConvexPolyhedron> intersection(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  if (a.empty() || b.empty()) return std::nullopt;
  if ((a.centroid() - b.centroid()).norm() >= a.boundingRadius() + b.boundingRadius()) return std::nullopt;
  const double eps = kClipRelTol * std::max(a.lengthScale(), b.lengthScale());
  if (separatedByFaceOf(a, b, eps) || separatedByFaceOf(b, a, eps)) return std::nullopt;
  ConvexPolyhedron out = a;
  for (std::size_t i = 0; i < b.faces().size(); ++i) {
    if (!out.clipInPlace(b.faces()[i].plane, 1, static_cast<int>(i), eps)) return std::nullopt;
  }
  return out;
}

OverlapResult overlap(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  OverlapResult r;
  const std::optional<ConvexPolyhedron> o = intersection(a, b);
  if (!o) return r;
  const VolumeCentroid vc = volumeAndCentroid(*o);
  if (!(vc.volume > 0.0)) return r;
  r.overlapping = true;
  r.volume = vc.volume;
  r.centroid = vc.centroid;
  Vec3 sumA = Vec3::Zero();
  double areaScale = 0.0;
  for (const Face& f : o->faces()) {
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
  for (const Vec3& v : o->vertices()) {
    const double t = r.normal.dot(v);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  r.depth = r.normal.squaredNorm() > 0.0 ? hi - lo : 0.0;
  return r;
}

}  // namespace demsph::geometry
