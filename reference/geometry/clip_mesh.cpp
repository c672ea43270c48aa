// The clip of a flat face mesh by one plane, reusing its storage (see clip_mesh.hpp).
#include "geometry/clip_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/convex_polyhedron.hpp"

namespace demsph::geometry {

void ClipMesh::assign(const ConvexPolyhedron& p) {
  vertices.assign(p.vertices().begin(), p.vertices().end());
  faces.clear();
  loops.clear();
  for (const Face& f : p.faces()) {
    faces.push_back(MeshFace{f.plane, static_cast<int>(loops.size()), static_cast<int>(f.loop.size()),
                             f.owner, f.source});
    loops.insert(loops.end(), f.loop.begin(), f.loop.end());
  }
}

namespace {

/// The storage of `v`, grown to at least n elements (never shrunk: the scratch keeps its size).
template <class T>
T* atLeast(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
  return v.data();
}

}  // namespace

ClipOutcome ClipWorkspace::clip(const ClipMesh& in, ClipMesh& out, const Plane& plane, int owner, int source,
                                double eps) {
  const std::size_t nv = in.vertices.size();
  const Vec3* inVerts = in.vertices.data();
  double* s = atLeast(s_, nv);
  double smin = std::numeric_limits<double>::infinity();
  double smax = -smin;
  for (std::size_t i = 0; i < nv; ++i) {
    s[i] = plane.signedDistance(inVerts[i]);
    smin = std::min(smin, s[i]);
    smax = std::max(smax, s[i]);
  }
  if (smax <= eps) return ClipOutcome::Unchanged;  // the plane cuts nothing: redundant (or touching)
  if (smin >= -eps) return ClipOutcome::Empty;     // everything outside or on the plane: no volume left

  // Bounds: a cut vertex per undirected edge at most (fewer than the loop entries), up to two loop entries
  // per loop entry (the vertex and a cut), one face more (the cap).
  const std::size_t nl = in.loops.size();
  const std::size_t maxVerts = nv + nl;
  Vec3* verts = atLeast(verts_, maxVerts);
  char* onCap = atLeast(onCap_, maxVerts);
  int* newIndex = atLeast(newIndex_, nv);
  std::pair<std::uint64_t, int>* cuts = atLeast(cuts_, nl);
  int* loops = atLeast(loops_, 2 * nl + maxVerts);
  MeshFace* faces = atLeast(faces_, in.faces.size() + 1);

  // The kept vertices in their order, then the cut vertices in the order the faces meet them.
  int nVerts = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    if (s[i] <= eps) {
      newIndex[i] = nVerts;
      verts[nVerts] = inVerts[i];
      onCap[nVerts] = s[i] >= -eps;
      ++nVerts;
    } else {
      newIndex[i] = -1;
    }
  }
  int nCuts = 0;
  auto cutVertex = [&](int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 32) | static_cast<std::uint32_t>(hi);
    for (int c = 0; c < nCuts; ++c)
      if (cuts[c].first == key) return cuts[c].second;
    // Interpolate from the lower index so both faces sharing the edge get the same point bit for bit.
    const double t = s[lo] / (s[lo] - s[hi]);
    const int idx = nVerts++;
    verts[idx] = inVerts[lo] + t * (inVerts[hi] - inVerts[lo]);
    onCap[idx] = 1;
    cuts[nCuts++] = {key, idx};
    return idx;
  };

  // Each face keeps its vertices inside or on the plane and gains the cut points of its crossing edges.
  int nLoops = 0, nFaces = 0;
  for (const MeshFace& f : in.faces) {
    const int start = nLoops;
    const int* loop = in.loops.data() + f.first;
    const int n = f.count;
    for (int k = 0; k < n; ++k) {
      const int a = loop[k], b = loop[k + 1 == n ? 0 : k + 1];
      const double sa = s[a], sb = s[b];
      if (sa <= eps) loops[nLoops++] = newIndex[a];
      if ((sa < -eps && sb > eps) || (sa > eps && sb < -eps)) loops[nLoops++] = cutVertex(a, b);
    }
    const int count = nLoops - start;
    if (count >= 3) {
      faces[nFaces++] = MeshFace{f.plane, start, count, f.owner, f.source};
    } else {
      nLoops = start;
    }
  }
  // The cap: every vertex of the kept faces that lies on the plane, ordered counter-clockwise about n.
  char* used = atLeast(used_, std::size_t(nVerts));
  std::fill(used, used + nVerts, 0);
  for (int k = 0; k < nLoops; ++k) used[loops[k]] = 1;
  Vec3 centre = Vec3::Zero();
  int capCount = 0;
  for (int i = 0; i < nVerts; ++i)
    if (used[i] && onCap[i]) {
      ++capCount;
      centre += verts[i];
    }
  if (capCount >= 3) {
    centre /= static_cast<double>(capCount);
    const Vec3& n = plane.normal;
    int axis = 0;
    n.cwiseAbs().minCoeff(&axis);
    const Vec3 u = n.cross(Vec3::Unit(axis)).normalized();
    const Vec3 w = n.cross(u);
    std::pair<double, int>* byAngle = atLeast(byAngle_, std::size_t(capCount));
    int c = 0;
    for (int i = 0; i < nVerts; ++i)
      if (used[i] && onCap[i]) {
        const Vec3 d = verts[i] - centre;
        byAngle[c++] = {std::atan2(d.dot(w), d.dot(u)), i};
      }
    std::sort(byAngle, byAngle + capCount);
    faces[nFaces++] = MeshFace{plane, nLoops, capCount, owner, source};
    for (int k = 0; k < capCount; ++k) loops[nLoops++] = byAngle[k].second;
  }
  if (nFaces < 4) return ClipOutcome::Empty;
  // Drop vertices no face uses (on-plane vertices whose faces all vanished), numbering in order of first use.
  int* remap = atLeast(remap_, std::size_t(nVerts));
  std::fill(remap, remap + nVerts, -1);
  out.vertices.resize(std::size_t(nVerts));  // at most; trimmed below
  out.loops.resize(std::size_t(nLoops));
  Vec3* outVerts = out.vertices.data();
  int* outLoops = out.loops.data();
  int nOut = 0;
  for (int k = 0; k < nLoops; ++k) {
    int& r = remap[loops[k]];
    if (r < 0) {
      r = nOut;
      outVerts[nOut++] = verts[loops[k]];
    }
    outLoops[k] = r;
  }
  out.vertices.resize(std::size_t(nOut));
  out.faces.assign(faces, faces + nFaces);
  return ClipOutcome::Clipped;
}

Vec3 faceVectorArea(const ClipMesh& mesh, const MeshFace& face) {
  const std::vector<Vec3>& v = mesh.vertices;
  const int* loop = mesh.loops.data() + face.first;
  const Vec3& o = v[std::size_t(loop[0])];
  Vec3 sum = Vec3::Zero();
  for (int k = 1; k + 1 < face.count; ++k)
    sum += (v[std::size_t(loop[k])] - o).cross(v[std::size_t(loop[k + 1])] - o);
  return 0.5 * sum;
}

}  // namespace demsph::geometry
