// Shape generators; see shapes.hpp.
#include "geometry/shapes.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace demsph::geometry::shapes {

namespace {

constexpr double kPhi = std::numbers::phi;
/// Inradius / circumradius of the icosahedron and of the dodecahedron (equal for the dual pair):
/// sqrt((5 + 2√5)/15).
const double kIcoDodecaInOverCircum = std::sqrt((5.0 + 2.0 * std::sqrt(5.0)) / 15.0);

void requirePositive(double value, const char* what, const char* shape) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw GeometryError(std::string("shape \"") + shape + "\": " + what +
                        " must be a positive finite number, got " + std::to_string(value));
  }
}

ConvexPolyhedron fromDirections(const std::vector<Vec3>& directions, double distance, const char* name) {
  std::vector<Plane> planes;
  planes.reserve(directions.size());
  for (const Vec3& d : directions) planes.push_back(Plane{d.normalized(), distance});
  return ConvexPolyhedron::fromPlanes(planes, name);
}

std::vector<Vec3> icosahedronVertices() {
  std::vector<Vec3> v;
  for (double a : {-1.0, 1.0})
    for (double b : {-kPhi, kPhi}) {
      v.emplace_back(0.0, a, b);
      v.emplace_back(a, b, 0.0);
      v.emplace_back(b, 0.0, a);
    }
  return v;
}

std::vector<Vec3> dodecahedronVertices() {
  std::vector<Vec3> v;
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0})
      for (double c : {-1.0, 1.0}) v.emplace_back(a, b, c);
  for (double a : {-1.0 / kPhi, 1.0 / kPhi})
    for (double b : {-kPhi, kPhi}) {
      v.emplace_back(0.0, a, b);
      v.emplace_back(a, b, 0.0);
      v.emplace_back(b, 0.0, a);
    }
  return v;
}

Vec3 uniformDirection(std::mt19937_64& rng) {
  const double z = 2.0 * uniform01(rng) - 1.0;
  const double phi = 2.0 * std::numbers::pi * uniform01(rng);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

/// Uniform random rotation (Shoemake 1992).
Quat uniformRotation(std::mt19937_64& rng) {
  const double u1 = uniform01(rng), u2 = 2.0 * std::numbers::pi * uniform01(rng),
               u3 = 2.0 * std::numbers::pi * uniform01(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Quat(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3)).normalized();
}

}  // namespace

ConvexPolyhedron box(const Vec3& size) {
  for (int i = 0; i < 3; ++i) requirePositive(size[i], "every box size", "box");
  std::vector<Plane> planes;
  for (int i = 0; i < 3; ++i) {
    planes.push_back(Plane{Vec3::Unit(i), 0.5 * size[i]});
    planes.push_back(Plane{-Vec3::Unit(i), 0.5 * size[i]});
  }
  return ConvexPolyhedron::fromPlanes(planes, "box");
}

ConvexPolyhedron cube(double edge) {
  requirePositive(edge, "edge", "cube");
  return box(Vec3::Constant(edge));
}

ConvexPolyhedron tetrahedron(double circumradius) {
  requirePositive(circumradius, "circumradius", "tetrahedron");
  return fromDirections({Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)},
                        circumradius / 3.0, "tetrahedron");
}

ConvexPolyhedron octahedron(double circumradius) {
  requirePositive(circumradius, "circumradius", "octahedron");
  std::vector<Vec3> dirs;
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0})
      for (double c : {-1.0, 1.0}) dirs.emplace_back(a, b, c);
  return fromDirections(dirs, circumradius / std::sqrt(3.0), "octahedron");
}

ConvexPolyhedron icosahedron(double circumradius) {
  requirePositive(circumradius, "circumradius", "icosahedron");
  // Face normals of the icosahedron point at the vertices of its dual, the dodecahedron.
  return fromDirections(dodecahedronVertices(), kIcoDodecaInOverCircum * circumradius, "icosahedron");
}

ConvexPolyhedron dodecahedron(double circumradius) {
  requirePositive(circumradius, "circumradius", "dodecahedron");
  return fromDirections(icosahedronVertices(), kIcoDodecaInOverCircum * circumradius, "dodecahedron");
}

ConvexPolyhedron geodesicSphere(double inradius, int level) {
  requirePositive(inradius, "inradius", "geodesic_sphere");
  if (level < 0 || level > 5) throw GeometryError("shape \"geodesic_sphere\": level must be in 0..5");
  const std::vector<Vec3> ico = icosahedronVertices();  // edge length 2
  using Tri = std::array<Vec3, 3>;
  std::vector<Tri> tris;
  for (std::size_t i = 0; i < ico.size(); ++i)
    for (std::size_t j = i + 1; j < ico.size(); ++j)
      for (std::size_t k = j + 1; k < ico.size(); ++k)
        if (std::abs((ico[i] - ico[j]).norm() - 2.0) < 1e-9 &&
            std::abs((ico[j] - ico[k]).norm() - 2.0) < 1e-9 &&
            std::abs((ico[i] - ico[k]).norm() - 2.0) < 1e-9)
          tris.push_back({ico[i].normalized(), ico[j].normalized(), ico[k].normalized()});
  for (int l = 0; l < level; ++l) {
    std::vector<Tri> next;
    next.reserve(4 * tris.size());
    for (const Tri& t : tris) {
      const Vec3 ab = (t[0] + t[1]).normalized(), bc = (t[1] + t[2]).normalized(),
                 ca = (t[2] + t[0]).normalized();
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    tris = std::move(next);
  }
  std::vector<Vec3> dirs;
  dirs.reserve(tris.size());
  for (const Tri& t : tris) dirs.push_back((t[0] + t[1] + t[2]).normalized());
  return fromDirections(dirs, inradius, "geodesic_sphere");
}

std::vector<Plane> randomGrainPlanes(const RandomGrainParams& p) {
  if (p.planes < 4 || p.planes > 200) {
    throw GeometryError("shape \"random\": planes must be in 4..200, got " + std::to_string(p.planes));
  }
  requirePositive(p.radius, "radius", "random");
  if (!(p.minRatio > 0.0 && p.minRatio <= 1.0)) {
    throw GeometryError("shape \"random\": min_ratio must be in (0, 1], got " + std::to_string(p.minRatio));
  }
  std::mt19937_64 rng(p.seed);
  const Quat q = uniformRotation(rng);
  std::vector<Plane> planes;
  planes.reserve(p.planes);
  auto distance = [&] { return p.radius * (p.minRatio + (1.0 - p.minRatio) * uniform01(rng)); };
  for (const Vec3& d : {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)})
    planes.push_back(Plane{q * d.normalized(), distance()});
  for (int i = 4; i < p.planes; ++i) {
    const Vec3 n = uniformDirection(rng);
    planes.push_back(Plane{n, distance()});
  }
  return planes;
}

ConvexPolyhedron randomGrain(const RandomGrainParams& p) {
  const std::vector<Plane> planes = randomGrainPlanes(p);
  return ConvexPolyhedron::fromPlanes(planes, "random(seed " + std::to_string(p.seed) + ")");
}

}  // namespace demsph::geometry::shapes
