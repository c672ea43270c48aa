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
    faces.push_back(MeshFace{f.plane, static_cast<int>(loops.size()), static_cast<int>(f.loop.size()), f.owner,
                             f.source});
    loops.insert(loops.end(), f.loop.begin(), f.loop.end());
  }
}

ClipOutcome ClipWorkspace::clip(const ClipMesh& in, ClipMesh& out, const Plane& plane, int owner, int source,
                                double eps) {
  const std::size_t nv = in.vertices.size();
  s_.resize(nv);
  double smin = std::numeric_limits<double>::infinity();
  double smax = -smin;
  for (std::size_t i = 0; i < nv; ++i) {
    s_[i] = plane.signedDistance(in.vertices[i]);
    smin = std::min(smin, s_[i]);
    smax = std::max(smax, s_[i]);
  }
  if (smax <= eps) return ClipOutcome::Unchanged;  // the plane cuts nothing: redundant (or touching)
  if (smin >= -eps) return ClipOutcome::Empty;     // everything outside or on the plane: no volume left

  // The kept vertices in their order, then the cut vertices in the order the faces meet them.
  verts_.clear();
  onCap_.clear();
  newIndex_.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    if (s_[i] <= eps) {
      newIndex_[i] = static_cast<int>(verts_.size());
      verts_.push_back(in.vertices[i]);
      onCap_.push_back(s_[i] >= -eps);
    } else {
      newIndex_[i] = -1;
    }
  }
  cuts_.clear();
  auto cutVertex = [&](int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 32) | static_cast<std::uint32_t>(hi);
    for (const auto& [k, idx] : cuts_)
      if (k == key) return idx;
    // Interpolate from the lower index so both faces sharing the edge get the same point bit for bit.
    const double t = s_[lo] / (s_[lo] - s_[hi]);
    const int idx = static_cast<int>(verts_.size());
    verts_.push_back(in.vertices[lo] + t * (in.vertices[hi] - in.vertices[lo]));
    onCap_.push_back(1);
    cuts_.emplace_back(key, idx);
    return idx;
  };

  // Each face keeps its vertices inside or on the plane and gains the cut points of its crossing edges.
  faces_.clear();
  loops_.clear();
  for (const MeshFace& f : in.faces) {
    const int start = static_cast<int>(loops_.size());
    const int* loop = in.loops.data() + f.first;
    const int n = f.count;
    for (int k = 0; k < n; ++k) {
      const int a = loop[k], b = loop[k + 1 == n ? 0 : k + 1];
      const double sa = s_[a], sb = s_[b];
      if (sa <= eps) loops_.push_back(newIndex_[a]);
      if ((sa < -eps && sb > eps) || (sa > eps && sb < -eps)) loops_.push_back(cutVertex(a, b));
    }
    const int count = static_cast<int>(loops_.size()) - start;
    if (count >= 3) {
      faces_.push_back(MeshFace{f.plane, start, count, f.owner, f.source});
    } else {
      loops_.resize(std::size_t(start));
    }
  }
  // The cap: every vertex of the kept faces that lies on the plane, ordered counter-clockwise about n.
  used_.assign(verts_.size(), 0);
  for (int v : loops_) used_[std::size_t(v)] = 1;
  Vec3 centre = Vec3::Zero();
  int capCount = 0;
  for (std::size_t i = 0; i < verts_.size(); ++i)
    if (used_[i] && onCap_[i]) {
      ++capCount;
      centre += verts_[i];
    }
  if (capCount >= 3) {
    centre /= static_cast<double>(capCount);
    const Vec3& n = plane.normal;
    int axis = 0;
    n.cwiseAbs().minCoeff(&axis);
    const Vec3 u = n.cross(Vec3::Unit(axis)).normalized();
    const Vec3 w = n.cross(u);
    byAngle_.clear();
    for (std::size_t i = 0; i < verts_.size(); ++i)
      if (used_[i] && onCap_[i]) {
        const Vec3 d = verts_[i] - centre;
        byAngle_.emplace_back(std::atan2(d.dot(w), d.dot(u)), static_cast<int>(i));
      }
    std::sort(byAngle_.begin(), byAngle_.end());
    faces_.push_back(MeshFace{plane, static_cast<int>(loops_.size()), capCount, owner, source});
    for (const auto& [angle, v] : byAngle_) loops_.push_back(v);
  }
  if (faces_.size() < 4) return ClipOutcome::Empty;
  // Drop vertices no face uses (on-plane vertices whose faces all vanished), numbering in order of first use.
  remap_.assign(verts_.size(), -1);
  out.vertices.clear();
  out.loops.clear();
  for (int v : loops_) {
    int& r = remap_[std::size_t(v)];
    if (r < 0) {
      r = static_cast<int>(out.vertices.size());
      out.vertices.push_back(verts_[std::size_t(v)]);
    }
    out.loops.push_back(r);
  }
  out.faces.assign(faces_.begin(), faces_.end());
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
