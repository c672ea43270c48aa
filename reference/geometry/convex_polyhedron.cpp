// Construction of convex polyhedra by repeated clipping, and their topology. See convex_polyhedron.hpp.
#include "geometry/convex_polyhedron.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "geometry/mass_properties.hpp"

namespace demsph::geometry {

namespace {

std::string shapeLabel(std::string_view name) {
  return "shape \"" + std::string(name) + "\"";
}

Vec3 vertexMean(const std::vector<Vec3>& v) {
  Vec3 m = Vec3::Zero();
  for (const Vec3& p : v) m += p;
  return v.empty() ? m : Vec3(m / static_cast<double>(v.size()));
}

/// 2 × the largest distance of a vertex from the vertex mean.
double sizeOf(const std::vector<Vec3>& v) {
  const Vec3 m = vertexMean(v);
  double r = 0.0;
  for (const Vec3& p : v) r = std::max(r, (p - m).norm());
  return 2.0 * r;
}

}  // namespace

/// Sutherland–Hodgman clipping of a closed face mesh by one plane, in place.
struct Clipper {
  /// An axis-aligned box centred on `c` with half-sizes `h`, faces CCW about their outward normals.
  static ConvexPolyhedron box(const Vec3& c, const Vec3& h, double lengthScale) {
    std::vector<Vec3> v;
    for (int i = 0; i < 8; ++i)
      v.push_back(c + h.cwiseProduct(Vec3((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1)));
    // Loops CCW seen from outside.
    const std::array<std::pair<Vec3, std::array<int, 4>>, 6> spec{{
        {Vec3(-1, 0, 0), {0, 4, 6, 2}},
        {Vec3(1, 0, 0), {1, 3, 7, 5}},
        {Vec3(0, -1, 0), {0, 1, 5, 4}},
        {Vec3(0, 1, 0), {2, 6, 7, 3}},
        {Vec3(0, 0, -1), {0, 2, 3, 1}},
        {Vec3(0, 0, 1), {4, 5, 7, 6}},
    }};
    std::vector<Face> faces;
    for (const auto& [n, loop] : spec)
      faces.push_back(
          Face{Plane{n, n.dot(c) + n.cwiseAbs().dot(h)}, std::vector<int>(loop.begin(), loop.end()), 0, -1});
    return ConvexPolyhedron(std::move(v), std::move(faces), lengthScale);
  }

  /// *this = the polyhedron of `mesh` (no merge, no edges, caches not refreshed), reusing p's storage.
  static void assign(ConvexPolyhedron& p, const ClipMesh& mesh) {
    p.vertices_.assign(mesh.vertices.begin(), mesh.vertices.end());
    p.faces_.resize(mesh.faces.size());
    for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
      const MeshFace& g = mesh.faces[i];
      Face& f = p.faces_[i];
      f.plane = g.plane;
      const std::span<const int> loop = mesh.loop(g);
      f.loop.assign(loop.begin(), loop.end());
      f.owner = g.owner;
      f.source = g.source;
    }
    p.edges_.clear();
  }

  /// Returns false when nothing of positive volume is left. `eps`: on-plane tolerance [m]. The clip of
  /// ClipWorkspace (clip_mesh.hpp) on this thread's meshes: one algorithm for the construction and the
  /// overlap.
  static bool clip(ConvexPolyhedron& p, const Plane& plane, int owner, int source, double eps) {
    thread_local ClipMesh in, out;
    thread_local ClipWorkspace workspace;
    in.assign(p);
    switch (workspace.clip(in, out, plane, owner, source, eps)) {
      case ClipOutcome::Unchanged:
        return true;
      case ClipOutcome::Empty:
        return false;
      case ClipOutcome::Clipped:
        break;
    }
    assign(p, out);
    return true;
  }
};

ConvexPolyhedron::ConvexPolyhedron(std::vector<Vec3> vertices, std::vector<Face> faces, std::string_view name)
    : vertices_(std::move(vertices)), faces_(std::move(faces)) {
  finalize(name);
}

ConvexPolyhedron ConvexPolyhedron::fromPlanes(std::span<const Plane> input, std::string_view name) {
  if (input.size() < 4) {
    throw GeometryError(shapeLabel(name) + ": " + std::to_string(input.size()) +
                        " planes given; a bounded convex polyhedron needs at least 4");
  }
  std::vector<Plane> planes;
  planes.reserve(input.size());
  double dmax = 0.0;
  for (std::size_t i = 0; i < input.size(); ++i) {
    const Plane& p = input[i];
    const double len = p.normal.norm();
    if (!std::isfinite(len) || !std::isfinite(p.offset) || !(len > 0.0)) {
      std::ostringstream os;
      os << shapeLabel(name) << ": plane " << i << " has a zero or non-finite normal or offset (n = ["
         << p.normal.transpose() << "], d = " << p.offset << ")";
      throw GeometryError(os.str());
    }
    planes.push_back(Plane{p.normal / len, p.offset / len});
    dmax = std::max(dmax, std::abs(p.offset / len));
  }
  if (!(dmax > 0.0)) {
    throw GeometryError(shapeLabel(name) +
                        ": every plane passes through the origin: the set is a cone (unbounded) or a point");
  }
  // Probe pass: emptiness, boundedness and extent.
  ConvexPolyhedron probe =
      Clipper::box(Vec3::Zero(), Vec3::Constant(kProbeBoxFactor * dmax), 2.0 * kProbeBoxFactor * dmax);
  const double probeEps = kProbeRelTol * dmax;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (!Clipper::clip(probe, planes[i], 0, static_cast<int>(i), probeEps)) {
      throw GeometryError(shapeLabel(name) +
                          ": the half-spaces have no common interior (empty set or zero volume; planes 0.." +
                          std::to_string(i) + " already leave nothing)");
    }
  }
  for (const Face& f : probe.faces_) {
    if (f.source < 0) {
      std::ostringstream os;
      os << shapeLabel(name) << ": unbounded: the half-spaces do not close (the set reaches the probe box at "
         << kProbeBoxFactor << " × the largest plane distance " << dmax << "); add planes whose normals "
         << "surround the origin";
      throw GeometryError(os.str());
    }
  }
  Vec3 lo = probe.vertices_.front(), hi = lo;
  for (const Vec3& v : probe.vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Exact pass from the probe's bounding box doubled about its centre (per axis, so that thin bodies are cut
  // from a thin box and keep their relative precision).
  const Vec3 halfExtent = (hi - lo).cwiseMax(Vec3::Constant(1e-3 * (hi - lo).maxCoeff()));
  ConvexPolyhedron poly = Clipper::box(0.5 * (lo + hi), halfExtent, 2.0 * halfExtent.norm());
  const double eps = kClipRelTol * sizeOf(probe.vertices_);
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (!Clipper::clip(poly, planes[i], 0, static_cast<int>(i), eps)) {
      throw GeometryError(shapeLabel(name) + ": the half-spaces leave no volume (zero-volume set)");
    }
  }
  for (const Face& f : poly.faces_) {
    if (f.source < 0)
      throw GeometryError(shapeLabel(name) + ": internal error: construction box face survived");
  }
  poly.finalize(name);
  return poly;
}

ConvexPolyhedron ConvexPolyhedron::fromMesh(const ClipMesh& mesh, std::string_view name) {
  ConvexPolyhedron p;
  Clipper::assign(p, mesh);
  p.finalize(name);
  return p;
}

ConvexPolyhedron ConvexPolyhedron::fromPlaneVectors(std::span<const Vec3> vectors, std::string_view name) {
  std::vector<Plane> planes;
  planes.reserve(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    const Vec3& a = vectors[i];
    const double len = a.norm();
    if (!std::isfinite(len) || !(len > 0.0)) {
      std::ostringstream os;
      os << shapeLabel(name) << ": plane vector " << i << " is zero or not finite ([" << a.transpose()
         << "]); Eq. 1 needs the plane off the centre";
      throw GeometryError(os.str());
    }
    planes.push_back(Plane{a / len, len});  // (x − a)·a <= 0  ⇔  (a/|a|)·x <= |a|
  }
  return fromPlanes(planes, name);
}

std::optional<ConvexPolyhedron> ConvexPolyhedron::clipped(const Plane& plane, int owner, int source) const {
  ConvexPolyhedron copy = *this;
  if (!Clipper::clip(copy, plane, owner, source, kClipRelTol * lengthScale_)) return std::nullopt;
  return copy;
}

bool ConvexPolyhedron::clipInPlace(const Plane& plane, int owner, int source, double eps) {
  return Clipper::clip(*this, plane, owner, source, eps);
}

void ConvexPolyhedron::finalize(std::string_view name) {
  const double tol = kMergeRelTol * sizeOf(vertices_);
  // 1. Merge vertices closer than tol (union–find; the representative is the cluster mean).
  const int nv = static_cast<int>(vertices_.size());
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int i = 0; i < nv; ++i)
    for (int j = i + 1; j < nv; ++j)
      if ((vertices_[i] - vertices_[j]).squaredNorm() <= tol * tol) parent[find(j)] = find(i);
  std::vector<int> root(nv);
  for (int i = 0; i < nv; ++i) root[i] = find(i);
  // 2. Remap loops, drop repeated vertices and faces left with fewer than three.
  std::vector<Face> faces;
  for (Face& f : faces_) {
    std::vector<int> loop;
    for (int v : f.loop) {
      const int r = root[v];
      if (loop.empty() || loop.back() != r) loop.push_back(r);
    }
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    std::vector<int> sorted = loop;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() || loop.size() < 3) {
      if (std::unique(sorted.begin(), sorted.end()) - sorted.begin() < 3) continue;  // degenerate: dropped
      throw GeometryError(shapeLabel(name) +
                          ": a face folds onto itself after merging vertices closer than " +
                          std::to_string(tol) + " (features below the merge tolerance)");
    }
    f.loop = std::move(loop);
    faces.push_back(std::move(f));
  }
  // 3. Compact the vertex list (cluster means), in order of first use.
  std::vector<int> remap(nv, -1);
  std::vector<Vec3> sum;
  std::vector<int> count;
  std::vector<Vec3> verts;
  for (int i = 0; i < nv; ++i) {
    const int r = root[i];
    if (remap[r] < 0) {
      remap[r] = static_cast<int>(sum.size());
      sum.push_back(Vec3::Zero());
      count.push_back(0);
    }
    sum[remap[r]] += vertices_[i];
    ++count[remap[r]];
  }
  std::vector<int> finalIndex(sum.size(), -1);
  for (Face& f : faces)
    for (int& v : f.loop) {
      const int c = remap[v];
      if (finalIndex[c] < 0) {
        finalIndex[c] = static_cast<int>(verts.size());
        verts.push_back(sum[c] / count[c]);
      }
      v = finalIndex[c];
    }
  // 4. Refine every vertex to the least-squares intersection of the planes of its faces (exact to rounding,
  //    whatever the clipping history), unless the planes are so nearly dependent that the solution moves by
  //    more than the merge tolerance (then the clipped position is kept).
  std::vector<std::vector<int>> incident(verts.size());
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi)
    for (int v : faces[fi].loop) incident[v].push_back(fi);
  for (std::size_t v = 0; v < verts.size(); ++v) {
    const int k = static_cast<int>(incident[v].size());
    if (k < 3) continue;
    Eigen::MatrixX3d a(k, 3);
    Eigen::VectorXd b(k);
    for (int r = 0; r < k; ++r) {
      const Plane& pl = faces[incident[v][r]].plane;
      a.row(r) = pl.normal.transpose();
      b[r] = pl.signedDistance(verts[v]);  // solve for the correction, well scaled
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixX3d> qr(a);
    if (qr.rank() < 3) continue;
    const Vec3 correction = qr.solve(b);
    if (correction.allFinite() && correction.norm() <= tol) verts[v] -= correction;
  }
  vertices_ = std::move(verts);
  faces_ = std::move(faces);
  if (faces_.size() < 4) {
    throw GeometryError(shapeLabel(name) + ": only " + std::to_string(faces_.size()) +
                        " faces; a polyhedron needs at least 4");
  }
  // 5. Edges: each undirected edge must be traversed once in each direction (a closed, consistently
  //    oriented surface).
  std::map<std::pair<int, int>, Edge> edges;
  for (int fi = 0; fi < static_cast<int>(faces_.size()); ++fi) {
    const std::vector<int>& loop = faces_[fi].loop;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[(k + 1) % loop.size()];
      const auto key = std::minmax(a, b);
      auto [it, inserted] =
          edges.try_emplace({key.first, key.second}, Edge{{key.first, key.second}, {-1, -1}});
      int& slot = it->second.faces[a < b ? 0 : 1];
      if (slot >= 0) {
        throw GeometryError(shapeLabel(name) + ": the surface is not a closed convex polyhedron (edge " +
                            std::to_string(key.first) + "-" + std::to_string(key.second) +
                            " traversed twice in one direction)");
      }
      slot = fi;
    }
  }
  edges_.clear();
  edges_.reserve(edges.size());
  for (const auto& [key, e] : edges) {
    if (e.faces[0] < 0 || e.faces[1] < 0) {
      throw GeometryError(shapeLabel(name) + ": the surface is not closed (edge " +
                          std::to_string(key.first) + "-" + std::to_string(key.second) + " has one face)");
    }
    edges_.push_back(e);
  }
  const long euler = static_cast<long>(vertices_.size()) - static_cast<long>(edges_.size()) +
                     static_cast<long>(faces_.size());
  if (euler != 2) {
    throw GeometryError(shapeLabel(name) + ": V − E + F = " + std::to_string(euler) + ", not 2");
  }
  // 6. Cached mass-free properties.
  const VolumeCentroid vc = volumeAndCentroid(*this);
  if (!(vc.volume > 0.0) || !std::isfinite(vc.volume)) {
    throw GeometryError(shapeLabel(name) + ": zero or negative volume");
  }
  volume_ = vc.volume;
  centroid_ = vc.centroid;
  boundingRadius_ = 0.0;
  for (const Vec3& v : vertices_) boundingRadius_ = std::max(boundingRadius_, (v - centroid_).norm());
  lengthScale_ = sizeOf(vertices_);
}

ConvexPolyhedron ConvexPolyhedron::transformed(const Pose& pose) const {
  ConvexPolyhedron out;
  out.assignTransformed(*this, pose);
  return out;
}

void ConvexPolyhedron::assignTransformed(const ConvexPolyhedron& src, const Pose& pose) {
  *this = src;  // copy assignment: reuses this body's vectors (and the faces' loops) when the sizes allow
  const Mat3 r = pose.orientation.normalized().toRotationMatrix();
  // A pure translation (a prescribed body's shift, every DEM step): r is the identity exactly, and r v is v
  // but for the sign of a zero, which adding a position without a −0 component does not keep (+0 + ±0 = +0;
  // p + ±0 = p): the same bits without the products.
  const auto negativeZero = [](double x) { return x == 0.0 && std::signbit(x); };
  const bool noNegativeZero = !negativeZero(pose.position.x()) && !negativeZero(pose.position.y()) &&
                              !negativeZero(pose.position.z());
  if (noNegativeZero && r == Mat3::Identity())
    for (Vec3& v : vertices_) v = pose.position + v;
  else
    for (Vec3& v : vertices_) v = pose.position + r * v;
  for (Face& f : faces_) {
    f.plane.normal = r * f.plane.normal;
    f.plane.offset += f.plane.normal.dot(pose.position);
  }
  centroid_ = pose.position + r * src.centroid_;
}

Vec3 faceVectorArea(const ConvexPolyhedron& poly, const Face& face) {
  const std::vector<Vec3>& v = poly.vertices();
  const Vec3& o = v[face.loop[0]];
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 1; k + 1 < face.loop.size(); ++k)
    sum += (v[face.loop[k]] - o).cross(v[face.loop[k + 1]] - o);
  return 0.5 * sum;
}

}  // namespace demsph::geometry
