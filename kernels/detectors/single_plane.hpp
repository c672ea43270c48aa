// Single-plane detector: a face-normal separating-axis search followed by one clip, instead of the exact
// overlap's clip by every plane of the other body (Nassauer, Liedke & Kuna 2016, §2; doi
// 10.1007/s40571-015-0097-9, use the exact overlap).
//
// For every face f of either body (outward unit normal n_f, plane n_f·x = d_f), the penetration of the other
// body past f's plane is p_f = d_f − min_v n_f·v over the other body's vertices. Some p_f ≤ 0: separated.
// Otherwise the face with the smallest p_f is the contact plane: the other body is clipped by that one plane,
// and the clipped cap gives the volume and its centroid the point; depth = p_f; the normal is n_f if f is A's
// face (it points from A into B), −n_f if it is B's.
//
// What it gives up: (1) the cap is the other body's part beyond one plane, so where the overlap is bounded by
// more than one face of the plane's body (an edge or a vertex of it pressing in) the volume is too large; for
// a face of one body on a vertex, edge or face of the other (grains on a wall, a face-down grain) it is
// exact. (2) Only face normals are tried, not edge × edge axes: two bodies separated only by an edge–edge
// plane are reported touching (with a small cap). (3) The depth assumes the bodies approach from outside (no
// pass-through). It costs one separating-axis sweep (faces × vertices, both ways) and one clip.
#pragma once

#include <algorithm>
#include <limits>

#include "geometry/mass_properties.hpp"
#include "kernels/concepts.hpp"

namespace demsph::kernels {

struct SinglePlane {
  static constexpr std::string_view name = "single_plane";

  static ContactGeometry detect(const geometry::ConvexPolyhedron& a, const geometry::ConvexPolyhedron& b) {
    if (a.empty() || b.empty()) return {};
    if ((a.centroid() - b.centroid()).norm() >= a.boundingRadius() + b.boundingRadius()) return {};
    double best = std::numeric_limits<double>::infinity();
    int bestFace = -1;
    bool onA = false;
    // Penetration of `other` past each face plane of `owner`; false if some face separates.
    auto sweep = [&](const geometry::ConvexPolyhedron& owner, const geometry::ConvexPolyhedron& other,
                     bool ownerIsA) {
      for (std::size_t f = 0; f < owner.faces().size(); ++f) {
        const geometry::Plane& pl = owner.faces()[f].plane;
        double lo = std::numeric_limits<double>::infinity();
        for (const geometry::Vec3& v : other.vertices()) lo = std::min(lo, pl.normal.dot(v));
        const double pen = pl.offset - lo;
        if (!(pen > 0.0)) return false;
        if (pen < best) {
          best = pen;
          bestFace = static_cast<int>(f);
          onA = ownerIsA;
        }
      }
      return true;
    };
    if (!sweep(a, b, true) || !sweep(b, a, false)) return {};
    const geometry::ConvexPolyhedron& planeBody = onA ? a : b;
    const geometry::ConvexPolyhedron& clippedBody = onA ? b : a;
    const geometry::Plane& plane = planeBody.faces()[static_cast<std::size_t>(bestFace)].plane;
    const std::optional<geometry::ConvexPolyhedron> cap = clippedBody.clipped(plane, onA ? 0 : 1, bestFace);
    if (!cap) return {};
    const geometry::VolumeCentroid vc = geometry::volumeAndCentroid(*cap);
    if (!(vc.volume > 0.0)) return {};
    ContactGeometry g;
    g.touching = true;
    g.volume = vc.volume;
    g.point = vc.centroid;
    g.normal = onA ? plane.normal : geometry::Vec3(-plane.normal);
    g.depth = best;
    return g;
  }
};
static_assert(ContactDetector<SinglePlane>);

}  // namespace demsph::kernels
