// Exact mass properties by tetrahedral decomposition; see mass_properties.hpp for the formulas.
#include "geometry/mass_properties.hpp"

#include <Eigen/Eigenvalues>
#include <numbers>
#include <vector>

namespace demsph::geometry {

namespace {

Vec3 apexOf(const std::vector<Vec3>& vertices) {
  Vec3 g = Vec3::Zero();
  for (const Vec3& v : vertices) g += v;
  return vertices.empty() ? g : Vec3(g / static_cast<double>(vertices.size()));
}
Vec3 apexOf(const ConvexPolyhedron& poly) {
  return apexOf(poly.vertices());
}

/// Calls f(a, b, c) with the three vertices of every fan triangle of every face, relative to `apex`.
template <class F>
void forEachTetrahedron(const ConvexPolyhedron& poly, const Vec3& apex, F&& f) {
  const auto& v = poly.vertices();
  for (const Face& face : poly.faces()) {
    const Vec3 a = v[face.loop[0]] - apex;
    for (std::size_t k = 1; k + 1 < face.loop.size(); ++k) {
      const Vec3 b = v[face.loop[k]] - apex;
      const Vec3 c = v[face.loop[k + 1]] - apex;
      f(a, b, c);
    }
  }
}

/// The same fan over a clip mesh (the same triangles in the same order as its polyhedron's).
template <class F>
void forEachTetrahedron(const ClipMesh& mesh, const Vec3& apex, F&& f) {
  const auto& v = mesh.vertices;
  for (const MeshFace& face : mesh.faces) {
    const int* loop = mesh.loops.data() + face.first;
    const Vec3 a = v[std::size_t(loop[0])] - apex;
    for (int k = 1; k + 1 < face.count; ++k) {
      const Vec3 b = v[std::size_t(loop[k])] - apex;
      const Vec3 c = v[std::size_t(loop[k + 1])] - apex;
      f(a, b, c);
    }
  }
}

/// Volume and centroid of a polyhedron or a clip mesh (one arithmetic for both: the same bits).
template <class Mesh>
VolumeCentroid volumeAndCentroidOf(const Mesh& mesh, const std::vector<Vec3>& vertices) {
  const Vec3 apex = apexOf(vertices);
  double vol6 = 0.0;          // 6 × volume
  Vec3 first = Vec3::Zero();  // 24 × ∫(x − apex) dV
  forEachTetrahedron(mesh, apex, [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double d = a.dot(b.cross(c));
    vol6 += d;
    first += d * (a + b + c);
  });
  VolumeCentroid out;
  out.volume = vol6 / 6.0;
  out.centroid = vol6 != 0.0 ? Vec3(apex + first / (4.0 * vol6)) : apex;
  return out;
}

}  // namespace

VolumeCentroid volumeAndCentroid(const ConvexPolyhedron& poly) {
  return volumeAndCentroidOf(poly, poly.vertices());
}

VolumeCentroid volumeAndCentroid(const ClipMesh& mesh) {
  return volumeAndCentroidOf(mesh, mesh.vertices);
}

double surfaceArea(const ConvexPolyhedron& poly) {
  double area = 0.0;
  for (const Face& f : poly.faces()) area += faceVectorArea(poly, f).norm();
  return area;
}

MassProperties massProperties(const ConvexPolyhedron& poly, double density) {
  const Vec3 apex = apexOf(poly);
  double vol6 = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();  // 120 × ∫(x − apex)(x − apex)ᵀ dV
  forEachTetrahedron(poly, apex, [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double d = a.dot(b.cross(c));
    const Vec3 s = a + b + c;
    vol6 += d;
    first += d * s;
    second += d * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  });
  MassProperties m;
  m.volume = vol6 / 6.0;
  m.area = surfaceArea(poly);
  m.mass = density * m.volume;
  const Vec3 offset = vol6 != 0.0 ? Vec3(first / (4.0 * vol6)) : Vec3::Zero();  // centroid − apex
  m.centroid = apex + offset;
  // ∫ x xᵀ about the apex: Σ V_t/20 (Σ v vᵀ + s sᵀ) = Σ d/120 (...); shift to the centroid (parallel axes).
  const Mat3 covariance = second / 120.0 - m.volume * offset * offset.transpose();
  m.inertia = density * (covariance.trace() * Mat3::Identity() - covariance);
  m.inertia = 0.5 * (m.inertia + m.inertia.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(m.inertia);
  m.principalMoments = eig.eigenvalues();
  m.principalAxes = eig.eigenvectors();
  for (const Vec3& v : poly.vertices())
    m.boundingRadius = std::max(m.boundingRadius, (v - m.centroid).norm());
  return m;
}

MassProperties sphereMassProperties(double radius, double density) {
  MassProperties mp;
  mp.volume = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  mp.area = 4.0 * std::numbers::pi * radius * radius;
  mp.mass = density * mp.volume;
  const double i = 0.4 * mp.mass * radius * radius;
  mp.inertia = i * Mat3::Identity();
  mp.principalMoments = Vec3::Constant(i);
  mp.boundingRadius = radius;
  return mp;
}

}  // namespace demsph::geometry
