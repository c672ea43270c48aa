// Closest surface point of a convex polyhedron (Nassauer, Liedke & Kuna 2016, §4.2, Eqs. 20–33).
#include "geometry/closest_point.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace demsph::geometry {

const char* featureName(Feature f) {
  switch (f) {
    case Feature::Face:
      return "face";
    case Feature::Edge:
      return "edge";
    case Feature::Vertex:
      return "vertex";
  }
  return "unknown";
}

namespace {

/// Nearest vertex index to x.
int nearestVertex(const ConvexPolyhedron& poly, const Vec3& x) {
  int best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(poly.vertices().size()); ++i) {
    const double d = (poly.vertices()[i] - x).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

}  // namespace

SurfacePoint closestPoint(const ConvexPolyhedron& poly, const Vec3& x) {
  const auto& faces = poly.faces();
  const auto& edges = poly.edges();
  const auto& verts = poly.vertices();
  const double eps = kClipRelTol * poly.lengthScale();
  const int nf = static_cast<int>(faces.size());
  // Signed plane distances; on the stack for the usual grains, else in this thread's buffer, which keeps its
  // size (no allocation per query in steady state).
  std::array<double, 64> stackBuffer{};
  thread_local std::vector<double> heapBuffer;
  if (nf > static_cast<int>(stackBuffer.size()) && heapBuffer.size() < std::size_t(nf))
    heapBuffer.resize(std::size_t(nf));
  double* s = nf > static_cast<int>(stackBuffer.size()) ? heapBuffer.data() : stackBuffer.data();
  int imax = 0;
  for (int i = 0; i < nf; ++i) {
    s[i] = faces[i].plane.signedDistance(x);
    if (s[i] > s[imax]) imax = i;
  }
  SurfacePoint r;
  if (s[imax] <= eps) {
    // Inside or on the surface.
    int active = 0, first = -1, second = -1;
    for (int i = 0; i < nf; ++i)
      if (std::abs(s[i]) <= eps) {
        ++active;
        if (first < 0)
          first = i;
        else if (second < 0)
          second = i;
      }
    if (active == 0) {  // strictly inside: foot point on the nearest face plane lies on that face
      r.feature = Feature::Face;
      r.index = imax;
      r.point = x - s[imax] * faces[imax].plane.normal;
      r.distance = -s[imax];
      r.signedDistance = s[imax];
      return r;
    }
    r.point = x;
    r.distance = 0.0;
    r.signedDistance = 0.0;
    r.feature = Feature::Face;
    r.index = first;
    if (active == 2) {
      for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
        const auto& f = edges[e].faces;
        if ((f[0] == first && f[1] == second) || (f[0] == second && f[1] == first)) {
          r.feature = Feature::Edge;
          r.index = e;
          break;
        }
      }
    } else if (active >= 3) {
      r.feature = Feature::Vertex;
      r.index = nearestVertex(poly, x);
    }
    return r;
  }
  // Outside. Faces (Eqs. 20–24): the foot point on a plane x is outside of, if it lies in every half-space.
  for (int i = 0; i < nf; ++i) {
    if (s[i] <= eps) continue;
    const Vec3 foot = x - s[i] * faces[i].plane.normal;
    bool inside = true;
    for (int j = 0; j < nf && inside; ++j)
      if (j != i && faces[j].plane.signedDistance(foot) > eps) inside = false;
    if (inside) {
      r.feature = Feature::Face;
      r.index = i;
      r.point = foot;
      r.distance = s[i];
      r.signedDistance = s[i];
      return r;
    }
  }
  // Edges (Eqs. 25–29) and vertices (Eqs. 30–33): the nearest point on the edges of the faces x sees
  // (at least one face of the nearest edge or vertex has x outside its plane).
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    const Edge& ed = edges[e];
    if (s[ed.faces[0]] <= 0.0 && s[ed.faces[1]] <= 0.0) continue;
    const Vec3& p1 = verts[ed.vertices[0]];
    const Vec3 p12 = verts[ed.vertices[1]] - p1;
    const double t = std::clamp((x - p1).dot(p12) / p12.squaredNorm(), 0.0, 1.0);
    const Vec3 q = p1 + t * p12;
    const double d = (x - q).norm();
    if (d < best) {
      best = d;
      r.point = q;
      if (t <= 0.0) {
        r.feature = Feature::Vertex;
        r.index = ed.vertices[0];
      } else if (t >= 1.0) {
        r.feature = Feature::Vertex;
        r.index = ed.vertices[1];
      } else {
        r.feature = Feature::Edge;
        r.index = e;
      }
    }
  }
  if (r.feature == Feature::Vertex) r.point = verts[r.index];
  r.distance = best;
  r.signedDistance = best;
  return r;
}

}  // namespace demsph::geometry
