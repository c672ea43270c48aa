// Reproducible sampling and the brute-force geometry helpers that build the benchmarks' scenes (never timed):
// shared by geometry_bench.cpp and yade_pairs_bench.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

#include "geometry/convex_polyhedron.hpp"

namespace demsph::benchmarks {

/// Reproducible sampling: mt19937_64 is fully specified by the standard, the mapping to [0, 1) is ours (the
/// standard's distributions are not), so a seed gives the same scene on every library.
class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : engine_(seed) {}

  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::size_t index(std::size_t n) {
    return std::min(n - 1, static_cast<std::size_t>(uniform() * static_cast<double>(n)));
  }

  /// Uniform on the unit sphere (Archimedes: z uniform in [-1, 1]).
  geometry::Vec3 unitVector() {
    const double z = uniform(-1.0, 1.0);
    const double phi = 2.0 * std::numbers::pi * uniform();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

  /// Uniform rotation (Shoemake 1992, "Uniform random rotations", Graphics Gems III).
  geometry::Quat rotation() {
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
    return geometry::Quat(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3))
        .normalized();
  }

 private:
  std::mt19937_64 engine_;
};

/// The vertex that attains the support function h(u) = max over vertices of u·v.
inline geometry::Vec3 supportVertex(const geometry::ConvexPolyhedron& poly, const geometry::Vec3& u) {
  const auto& vs = poly.vertices();
  return *std::max_element(vs.begin(), vs.end(), [&](const geometry::Vec3& p, const geometry::Vec3& q) {
    return u.dot(p) < u.dot(q);
  });
}

/// Distance t [m] at which the ray t·u from `origin` (inside the body) leaves it.
inline double rayExit(const geometry::ConvexPolyhedron& poly, const geometry::Vec3& origin,
                      const geometry::Vec3& u) {
  double t = std::numeric_limits<double>::infinity();
  for (const geometry::Face& f : poly.faces()) {
    const double nu = f.plane.normal.dot(u);
    if (nu > 0.0) t = std::min(t, -f.plane.signedDistance(origin) / nu);
  }
  return t;
}

}  // namespace demsph::benchmarks
