// The shell particles of a body: see shell_particles.hpp.
#include "geometry/shell_particles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/mass_properties.hpp"

namespace demsph::geometry {

double cubeVolumeInside(const ConvexPolyhedron& body, const Vec3& centre, double edge) {
  const double half = 0.5 * edge, reach = half * std::sqrt(3.0);
  double depth = std::numeric_limits<double>::infinity();  // of the centre under the surface (< 0: outside)
  for (const Face& f : body.faces()) depth = std::min(depth, -f.plane.signedDistance(centre));
  if (depth >= reach) return edge * edge * edge;
  if (depth <= -reach) return 0.0;
  const std::array<Plane, 6> planes{
      Plane{Vec3::UnitX(), centre.x() + half}, Plane{-Vec3::UnitX(), half - centre.x()},
      Plane{Vec3::UnitY(), centre.y() + half}, Plane{-Vec3::UnitY(), half - centre.y()},
      Plane{Vec3::UnitZ(), centre.z() + half}, Plane{-Vec3::UnitZ(), half - centre.z()}};
  ConvexPolyhedron cell = ConvexPolyhedron::fromPlanes(planes, "lattice cell");
  const double eps = kClipRelTol * std::max(edge, body.lengthScale());
  for (std::size_t f = 0; f < body.faces().size(); ++f) {
    const Plane& p = body.faces()[f].plane;
    if (p.signedDistance(centre) + half * p.normal.cwiseAbs().sum() <= 0.0)
      continue;  // the cube is inside it
    if (!cell.clipInPlace(p, 0, int(f), eps)) return 0.0;
  }
  return volumeAndCentroid(cell).volume;
}

ShellLattice shellLattice(const ConvexPolyhedron& body) {
  const std::vector<Face>& faces = body.faces();
  if (faces.empty()) throw std::invalid_argument("shellLattice: the body has no faces");
  // The largest face; a face within 1e-9 of the largest area counts as a tie, and the first such face wins,
  // so that round-off in the areas of equal faces does not decide.
  std::vector<double> area(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) area[f] = faceVectorArea(body, faces[f]).norm();
  const double largest = *std::max_element(area.begin(), area.end());
  std::size_t best = 0;
  while (area[best] < largest * (1.0 - 1e-9)) ++best;
  const Face& face = faces[best];
  const Vec3& p0 = body.vertices()[std::size_t(face.loop[0])];
  const Vec3& p1 = body.vertices()[std::size_t(face.loop[1])];
  const Vec3 n = face.plane.normal;
  Vec3 t = p1 - p0;
  t -= n * n.dot(t);  // in the face's plane (it is, up to round-off)
  t.normalize();
  ShellLattice lattice;
  lattice.origin = p0;
  lattice.axes.col(0) = t;
  lattice.axes.col(1) = n.cross(t);
  lattice.axes.col(2) = n;
  return lattice;
}

std::vector<ShellParticle> shellParticles(const ConvexPolyhedron& body, double spacing, double depth,
                                          std::size_t maxParticles) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw std::invalid_argument("shellParticles: spacing must be positive and finite, got " +
                                std::to_string(spacing));
  if (!(depth > 0.0))
    throw std::invalid_argument("shellParticles: depth must be positive, got " + std::to_string(depth));
  const double l = spacing;
  const ShellLattice lattice = shellLattice(body);
  const Mat3& A = lattice.axes;

  // The body's planes and vertices in lattice coordinates u = Aᵀ (x − origin).
  struct LatticePlane {
    Vec3 n;            // normal in lattice coordinates [-]
    double offset;     // [m]
    double halfWidth;  // (l/2) Σ|n_k|: the reach of a cell's corners from its centre along n [m]
  };
  std::vector<LatticePlane> planes;
  for (const Face& f : body.faces()) {
    const Vec3 n = A.transpose() * f.plane.normal;
    planes.push_back({n, f.plane.offset - f.plane.normal.dot(lattice.origin), 0.5 * l * n.cwiseAbs().sum()});
  }
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& v : body.vertices()) {
    const Vec3 u = A.transpose() * (v - lattice.origin);
    lo = lo.cwiseMin(u);
    hi = hi.cwiseMax(u);
  }
  std::array<long, 3> first{}, last{};
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) {
    // A vertex within 1e-9 l of a lattice plane counts as on it (a box of edge n l is n cells, not n + 1).
    first[k] = static_cast<long>(std::floor(lo[k] / l + 1e-9));
    last[k] = static_cast<long>(std::ceil(hi[k] / l - 1e-9));  // one past the last cell
    cells *= double(last[k] - first[k]);
  }
  if (cells > 64.0 * double(maxParticles))
    throw std::invalid_argument("shellParticles: the body's lattice box has " + std::to_string(cells) +
                                " cells of spacing " + std::to_string(l) + " m, more than the limit of " +
                                std::to_string(64.0 * double(maxParticles)));

  const double tol = 1e-9 * l;
  const double eps = kClipRelTol * std::max(l, body.lengthScale());
  const Vec3 half = Vec3::Constant(0.5 * l);
  const std::array<Plane, 6> cellPlanes{Plane{Vec3::UnitX(), half.x()}, Plane{-Vec3::UnitX(), half.x()},
                                        Plane{Vec3::UnitY(), half.y()}, Plane{-Vec3::UnitY(), half.y()},
                                        Plane{Vec3::UnitZ(), half.z()}, Plane{-Vec3::UnitZ(), half.z()}};
  const ConvexPolyhedron unitCell = ConvexPolyhedron::fromPlanes(cellPlanes, "shell cell");
  const Quat rotation = Quat(A).normalized();
  auto insideDepth = [&](const Vec3& x) {  // distance under the surface of a body-frame point (< 0: outside)
    double d = std::numeric_limits<double>::infinity();
    for (const Face& f : body.faces()) d = std::min(d, -f.plane.signedDistance(x));
    return d;
  };

  std::vector<ShellParticle> out;
  ConvexPolyhedron cell;
  for (long k = first[2]; k < last[2]; ++k)
    for (long j = first[1]; j < last[1]; ++j)
      for (long i = first[0]; i < last[0]; ++i) {
        const Vec3 u((double(i) + 0.5) * l, (double(j) + 0.5) * l, (double(k) + 0.5) * l);  // cell centre
        bool full = true, empty = false;
        for (const LatticePlane& p : planes) {
          const double s = p.n.dot(u) - p.offset;
          if (s - p.halfWidth >= -tol) {
            empty = true;
            break;
          }
          if (s + p.halfWidth > tol) full = false;
        }
        if (empty) continue;
        const Vec3 centre = lattice.origin + A * u;
        ShellParticle particle;
        if (full) {
          particle = ShellParticle{centre, l * l * l};
        } else {
          cell.assignTransformed(unitCell, Pose{centre, rotation});
          bool left = true;
          for (std::size_t f = 0; f < body.faces().size() && left; ++f) {
            const LatticePlane& p = planes[f];
            if (p.n.dot(u) - p.offset + p.halfWidth <= tol) continue;  // the whole cell is inside this plane
            left = cell.clipInPlace(body.faces()[f].plane, 0, int(f), eps);
          }
          if (!left) continue;
          const VolumeCentroid vc = volumeAndCentroid(cell);
          if (!(vc.volume > 0.0)) continue;
          particle = ShellParticle{vc.centroid, vc.volume};
        }
        if (insideDepth(particle.position) >= depth) continue;
        if (out.size() >= maxParticles)
          throw std::invalid_argument("shellParticles: more than " + std::to_string(maxParticles) +
                                      " particles in the shell of spacing " + std::to_string(l) + " m");
        out.push_back(particle);
      }
  return out;
}

}  // namespace demsph::geometry
