// Independent reference computations for the geometry tests. Nothing here calls the library under test
// (only the plain Plane / Vec3 types of geometry/types.hpp are shared), and every algorithm is deliberately a
// different one from the library's:
//   * bruteForcePolyhedron: vertices by solving EVERY triple of planes (Cramer's rule) and keeping the
//   solutions
//     inside all half-spaces; faces by collecting the vertices on each plane and sorting them by angle
//     (the library clips a box, Sutherland–Hodgman style);
//   * divergenceMoments: volume, centroid and second moments by the divergence theorem as surface integrals
//     over the faces, each triangle integrated with Radon's 7-point degree-5 rule (exact for the cubic
//     integrands needed), about the vertex mean (the library sums closed-form tetrahedra);
//   * monteCarloMoments: uniform sampling of a box with a seeded std::mt19937_64 and an explicit uniform
//   mapping
//     (top 53 bits × 2^-53), with binomial / sample-variance standard errors;
//   * closestPointBruteForce: projection onto every face polygon and every edge segment, minimum over all;
//     the feature is classified by how many face planes the nearest point lies on.
// Random numbers: Rng below uses only the bits of std::mt19937_64 (fully specified by the standard) and IEEE
// arithmetic (+ − × ÷ √, correctly rounded), so every sample is identical on every platform.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "geometry/types.hpp"

namespace demsph::verification {

using geometry::Mat3;
using geometry::Plane;
using geometry::Quat;
using geometry::Vec3;

// ------------------------------------------------------------------------------------------------ random
// numbers
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1): the top 53 bits of one 64-bit draw, times 2^-53.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [lo, hi] (modulo bias < 2^-50 for the small ranges used here).
  int uniformInt(int lo, int hi) {
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  /// Uniform point of the box [lo, hi] (components drawn in the order x, y, z).
  Vec3 inBox(const Vec3& lo, const Vec3& hi) {
    const double x = uniform(lo.x(), hi.x());
    const double y = uniform(lo.y(), hi.y());
    const double z = uniform(lo.z(), hi.z());
    return {x, y, z};
  }
  /// Uniform direction on the unit sphere: rejection from the cube [-1,1]^3 to the unit ball, normalised.
  Vec3 unitVector() {
    for (;;) {
      const Vec3 v = inBox(Vec3::Constant(-1.0), Vec3::Constant(1.0));
      const double n2 = v.squaredNorm();
      if (n2 > 1e-4 && n2 <= 1.0) return v / std::sqrt(n2);
    }
  }
  /// Uniform (Haar) rotation: a uniform point of the unit 3-sphere, by rejection from [-1,1]^4.
  Quat rotation() {
    for (;;) {
      const double w = uniform(-1.0, 1.0);
      const double x = uniform(-1.0, 1.0);
      const double y = uniform(-1.0, 1.0);
      const double z = uniform(-1.0, 1.0);
      const double n2 = w * w + x * x + y * y + z * z;
      if (n2 > 1e-4 && n2 <= 1.0) {
        const double s = 1.0 / std::sqrt(n2);
        return Quat(w * s, x * s, y * s, z * s);
      }
    }
  }

 private:
  std::mt19937_64 engine_;
};

// ------------------------------------------------------------------------------------------------ plane
// helpers
/// n·x <= d with |n| = 1 (input normals need not be unit).
inline Plane normalizedPlane(const Plane& p) {
  const double n = p.normal.norm();
  return Plane{p.normal / n, p.offset / n};
}

/// The half-space carried by the rigid motion x -> R x + t (written out here, not taken from Pose::toWorld).
inline Plane movedPlane(const Plane& p, const Mat3& rotation, const Vec3& shift) {
  const Vec3 n = rotation * p.normal;
  return Plane{n, p.offset + n.dot(shift)};
}

inline std::vector<Plane> movedPlanes(std::span<const Plane> planes, const Mat3& rotation,
                                      const Vec3& shift) {
  std::vector<Plane> out;
  out.reserve(planes.size());
  for (const Plane& p : planes) out.push_back(movedPlane(normalizedPlane(p), rotation, shift));
  return out;
}

inline bool insideAll(std::span<const Plane> planes, const Vec3& x) {
  for (const Plane& p : planes)
    if (p.normal.dot(x) > p.offset) return false;
  return true;
}

// ------------------------------------------------------------------------- brute-force vertex / face
// structure
struct OracleFace {
  int plane = -1;          ///< index into OraclePolyhedron::planes
  int tag = 0;             ///< caller's tag of that plane (0 = A, 1 = B for an overlap)
  Plane support;           ///< the (unit) plane
  std::vector<Vec3> loop;  ///< vertices, counter-clockwise about the outward normal
  double area = 0.0;
  double perimeter = 0.0;
};

struct OraclePolyhedron {
  std::vector<Plane> planes;  ///< normalised input planes (duplicates removed)
  std::vector<int> tags;
  std::vector<Vec3> vertices;
  std::vector<OracleFace> faces;
  double scale = 1.0;  ///< length scale for tolerances: the largest |offset| (>= 1e-300)
  bool empty() const { return faces.size() < 4; }
};

/// All vertices of {x : n_α·x <= d_α ∀α} by solving every triple of planes. `relTol` (× scale) is the
/// distance by which a vertex may violate a plane, and the distance below which two solutions are the same
/// vertex. Only meaningful for bounded sets (the tests only call it on bodies and overlaps of bodies).
inline OraclePolyhedron bruteForcePolyhedron(std::span<const Plane> input, std::span<const int> tags = {},
                                             double relTol = 1e-10) {
  OraclePolyhedron out;
  double scale = 1e-300;
  for (std::size_t i = 0; i < input.size(); ++i) {
    const Plane p = normalizedPlane(input[i]);
    bool duplicate = false;
    for (const Plane& q : out.planes)
      if ((q.normal - p.normal).norm() < 1e-13 &&
          std::abs(q.offset - p.offset) < 1e-13 * (1 + std::abs(p.offset)))
        duplicate = true;
    if (duplicate) continue;
    out.planes.push_back(p);
    out.tags.push_back(tags.empty() ? 0 : tags[i]);
    scale = std::max(scale, std::abs(p.offset));
  }
  out.scale = scale;
  const double tol = relTol * scale;
  const std::size_t n = out.planes.size();
  const auto& P = out.planes;
  // plain arrays and hand-written cross products: the triple loop also has to be quick in unoptimised
  // (sanitizer) builds
  std::vector<std::array<double, 4>> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = {P[i].normal.x(), P[i].normal.y(), P[i].normal.z(), P[i].offset};
  auto cross = [](const std::array<double, 4>& a, const std::array<double, 4>& b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                 a[0] * b[1] - a[1] * b[0]};
  };
  std::vector<std::array<double, 3>> found;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::array<double, 3> nij = cross(h[i], h[j]);
      if (nij[0] * nij[0] + nij[1] * nij[1] + nij[2] * nij[2] < 1e-24) continue;
      for (std::size_t k = j + 1; k < n; ++k) {
        const double det = h[k][0] * nij[0] + h[k][1] * nij[1] + h[k][2] * nij[2];
        if (std::abs(det) < 1e-12) continue;
        const std::array<double, 3> njk = cross(h[j], h[k]), nki = cross(h[k], h[i]);
        std::array<double, 3> x;
        for (int c = 0; c < 3; ++c) x[c] = (h[i][3] * njk[c] + h[j][3] * nki[c] + h[k][3] * nij[c]) / det;
        bool inside = true;
        for (std::size_t m = 0; m < n && inside; ++m)
          inside = h[m][0] * x[0] + h[m][1] * x[1] + h[m][2] * x[2] - h[m][3] <= tol;
        if (!inside) continue;
        bool known = false;
        for (const auto& v : found)
          if ((v[0] - x[0]) * (v[0] - x[0]) + (v[1] - x[1]) * (v[1] - x[1]) + (v[2] - x[2]) * (v[2] - x[2]) <=
              100 * tol * tol)
            known = true;
        if (!known) found.push_back(x);
      }
    }
  for (const auto& v : found) out.vertices.emplace_back(v[0], v[1], v[2]);
  // Faces: the vertices on each plane, sorted by angle about their mean in the plane's own basis.
  for (std::size_t a = 0; a < n; ++a) {
    std::vector<Vec3> on;
    for (const Vec3& v : out.vertices)
      if (std::abs(P[a].signedDistance(v)) <= 10 * tol) on.push_back(v);
    if (on.size() < 3) continue;
    Vec3 mean = Vec3::Zero();
    for (const Vec3& v : on) mean += v;
    mean /= static_cast<double>(on.size());
    const Vec3 nrm = P[a].normal;
    const Vec3 u = nrm.unitOrthogonal();
    const Vec3 w = nrm.cross(u);  // (u, w, n) right-handed: increasing angle = CCW about n
    std::sort(on.begin(), on.end(), [&](const Vec3& p, const Vec3& q) {
      return std::atan2((p - mean).dot(w), (p - mean).dot(u)) <
             std::atan2((q - mean).dot(w), (q - mean).dot(u));
    });
    OracleFace f;
    f.plane = static_cast<int>(a);
    f.tag = out.tags[a];
    f.support = P[a];
    f.loop = on;
    Vec3 va = Vec3::Zero();
    for (std::size_t i = 0; i < on.size(); ++i) {
      const Vec3& p = on[i];
      const Vec3& q = on[(i + 1) % on.size()];
      va += (p - mean).cross(q - mean);
      f.perimeter += (q - p).norm();
    }
    f.area = 0.5 * va.dot(nrm);
    if (f.area <= 1e-14 * scale * scale) continue;  // the plane only touches a vertex or an edge
    out.faces.push_back(std::move(f));
  }
  return out;
}

// ------------------------------------------------------------------------- divergence-theorem mass
// properties
struct OracleMoments {
  double volume = 0.0;
  double area = 0.0;
  Vec3 centroid = Vec3::Zero();
  Mat3 secondMoment = Mat3::Zero();  ///< ∫ (x − c)(x − c)ᵀ dV about the centroid [m^5]
  Mat3 inertia(double density) const {
    return density * (secondMoment.trace() * Mat3::Identity() - secondMoment);
  }
};

/// Radon's 7-point rule on a triangle (degree 5): barycentric points and weights (fractions of the area).
struct TriangleRule {
  std::array<std::array<double, 3>, 7> point;
  std::array<double, 7> weight;
};
inline TriangleRule radon7() {
  const double s = std::sqrt(15.0);
  const double a1 = (6.0 - s) / 21.0, b1 = (9.0 + 2.0 * s) / 21.0, w1 = (155.0 - s) / 1200.0;
  const double a2 = (6.0 + s) / 21.0, b2 = (9.0 - 2.0 * s) / 21.0, w2 = (155.0 + s) / 1200.0;
  TriangleRule r;
  r.point = {{{1.0 / 3, 1.0 / 3, 1.0 / 3},
              {a1, a1, b1},
              {a1, b1, a1},
              {b1, a1, a1},
              {a2, a2, b2},
              {a2, b2, a2},
              {b2, a2, a2}}};
  r.weight = {9.0 / 40.0, w1, w1, w1, w2, w2, w2};
  return r;
}

/// V = ⅓∮ y·n, ∫y_i = ½∮ y_i² n_i, ∫y_i² = ⅓∮ y_i³ n_i, ∫y_i y_j = ½∮ y_i² y_j n_i (i≠j), y = x − vertex
/// mean.
inline OracleMoments divergenceMoments(const OraclePolyhedron& poly) {
  OracleMoments m;
  Vec3 p0 = Vec3::Zero();
  for (const Vec3& v : poly.vertices) p0 += v;
  p0 /= static_cast<double>(poly.vertices.size());
  const TriangleRule rule = radon7();
  double vol = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const OracleFace& f : poly.faces) {
    const Vec3 n = f.support.normal;
    m.area += f.area;
    for (std::size_t k = 1; k + 1 < f.loop.size(); ++k) {
      const Vec3 a = f.loop[0] - p0, b = f.loop[k] - p0, c = f.loop[k + 1] - p0;
      const double at = 0.5 * (b - a).cross(c - a).dot(n);  // signed area (positive for a CCW loop)
      for (int q = 0; q < 7; ++q) {
        const Vec3 y = rule.point[q][0] * a + rule.point[q][1] * b + rule.point[q][2] * c;
        const double w = rule.weight[q] * at;
        vol += w * y.dot(n) / 3.0;
        for (int i = 0; i < 3; ++i) {
          first[i] += w * 0.5 * y[i] * y[i] * n[i];
          second(i, i) += w * y[i] * y[i] * y[i] * n[i] / 3.0;
          for (int j = i + 1; j < 3; ++j) second(i, j) += w * 0.5 * y[i] * y[i] * y[j] * n[i];
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) second(j, i) = second(i, j);
  m.volume = vol;
  const Vec3 dc = first / vol;
  m.centroid = p0 + dc;
  m.secondMoment = second - vol * dc * dc.transpose();
  return m;
}

// ------------------------------------------------------------------------------------------------ Monte
// Carlo
struct McEstimate {
  double value = 0.0;
  double sigma = 0.0;  ///< one standard error
};

struct McMoments {
  McEstimate volume;
  std::array<McEstimate, 3> centroid;
  /// Geometric inertia tensor (density 1) about `about`: xx, yy, zz, xy, yz, zx.
  std::array<McEstimate, 6> inertia;
  long samples = 0;
  long inside = 0;
};

/// Uniform samples of the box [lo, hi]; a sample is inside when it satisfies every plane in `planes` (for an
/// overlap: the planes of both bodies). Standard errors: volume Vbox·sqrt(p(1−p)/N) (binomial, floored at
/// Vbox/N so that an empty sample does not claim certainty), centroid sqrt(var(x | inside)/N_in), inertia
/// Vbox·sqrt(var(f·1_in)/N).
inline McMoments monteCarloMoments(std::span<const Plane> planes, const Vec3& lo, const Vec3& hi,
                                   long samples, std::uint64_t seed, const Vec3& about = Vec3::Zero()) {
  Rng rng(seed);
  const double vbox = (hi - lo).prod();
  // plain arrays: the inner loop also has to be quick in unoptimised (sanitizer) builds
  std::vector<std::array<double, 4>> hs;
  for (const Plane& p : planes) hs.push_back({p.normal.x(), p.normal.y(), p.normal.z(), p.offset});
  double s1 = 0;
  std::array<double, 3> sx{}, sxx{};
  std::array<double, 6> sf{}, sff{};
  for (long s = 0; s < samples; ++s) {
    const Vec3 xv = rng.inBox(lo, hi);
    const double x[3] = {xv.x(), xv.y(), xv.z()};
    bool inside = true;
    for (const auto& h : hs)
      if (h[0] * x[0] + h[1] * x[1] + h[2] * x[2] > h[3]) {
        inside = false;
        break;
      }
    if (!inside) continue;
    s1 += 1;
    const double r[3] = {x[0] - about.x(), x[1] - about.y(), x[2] - about.z()};
    for (int i = 0; i < 3; ++i) {
      sx[i] += x[i];
      sxx[i] += x[i] * x[i];
    }
    const std::array<double, 6> f = {r[1] * r[1] + r[2] * r[2],
                                     r[2] * r[2] + r[0] * r[0],
                                     r[0] * r[0] + r[1] * r[1],
                                     -r[0] * r[1],
                                     -r[1] * r[2],
                                     -r[2] * r[0]};
    for (int k = 0; k < 6; ++k) {
      sf[k] += f[k];
      sff[k] += f[k] * f[k];
    }
  }
  McMoments m;
  const double N = static_cast<double>(samples);
  m.samples = samples;
  m.inside = static_cast<long>(s1);
  const double p = s1 / N;
  m.volume = {vbox * p, std::max(vbox * std::sqrt(p * (1 - p) / N), vbox / N)};
  for (int i = 0; i < 3; ++i) {
    if (s1 < 2) {
      m.centroid[i] = {0.0, std::numeric_limits<double>::infinity()};
      continue;
    }
    const double mean = sx[i] / s1;
    const double var = std::max(sxx[i] / s1 - mean * mean, 0.0);
    m.centroid[i] = {mean, std::sqrt(var / s1)};
  }
  for (int k = 0; k < 6; ++k) {
    const double mean = sf[k] / N;
    const double var = std::max(sff[k] / N - mean * mean, 0.0);
    m.inertia[k] = {vbox * mean, vbox * std::sqrt(var / N)};
  }
  return m;
}

// ------------------------------------------------------------------------------------ brute-force closest
// point
struct OracleClosest {
  Vec3 point = Vec3::Zero();
  double distance = 0.0;
  double signedDistance = 0.0;
  bool inside = false;
  int nearestFace = -1;  ///< inside: the face of the nearest plane
  int activePlanes = 0;  ///< number of face planes within 1e-10·scale of `point` (1 face, 2 edge, >=3 vertex)
  bool ambiguous =
      false;  ///< some plane is within (1e-10, 1e-6]·scale of `point`: classification not clear-cut
};

inline Vec3 closestOnSegment(const Vec3& p, const Vec3& q, const Vec3& x) {
  const Vec3 d = q - p;
  const double t = std::clamp((x - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return p + t * d;
}

inline OracleClosest closestPointBruteForce(const OraclePolyhedron& poly, const Vec3& x) {
  OracleClosest r;
  double maxSd = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < poly.faces.size(); ++f) {
    const double sd = poly.faces[f].support.signedDistance(x);
    if (sd > maxSd) {
      maxSd = sd;
      r.nearestFace = static_cast<int>(f);
    }
  }
  if (maxSd <= 0.0) {  // inside (or on): the foot point on the nearest plane
    r.inside = true;
    r.point = x - maxSd * poly.faces[r.nearestFace].support.normal;
    r.distance = -maxSd;
    r.signedDistance = maxSd;
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (const OracleFace& f : poly.faces) {
      const Vec3 n = f.support.normal;
      const Vec3 foot = x - f.support.signedDistance(x) * n;
      bool inPolygon = true;
      const std::size_t m = f.loop.size();
      for (std::size_t i = 0; i < m && inPolygon; ++i)
        inPolygon = (f.loop[(i + 1) % m] - f.loop[i]).cross(foot - f.loop[i]).dot(n) >= 0.0;
      if (inPolygon) {
        const double d = (x - foot).norm();
        if (d < best) best = d, r.point = foot;
        continue;
      }
      for (std::size_t i = 0; i < m; ++i) {
        const Vec3 c = closestOnSegment(f.loop[i], f.loop[(i + 1) % m], x);
        const double d = (x - c).norm();
        if (d < best) best = d, r.point = c;
      }
    }
    r.distance = best;
    r.signedDistance = best;
  }
  for (const OracleFace& f : poly.faces) {
    const double sd = std::abs(f.support.signedDistance(r.point));
    if (sd <= 1e-10 * poly.scale)
      ++r.activePlanes;
    else if (sd <= 1e-6 * poly.scale)
      r.ambiguous = true;
  }
  return r;
}

// ------------------------------------------------------------------------ cutting a polyhedron by one plane
/// P ∩ {n·x <= d} by clipping every face polygon (keep the part with signed distance <= 0) and closing the
/// cut with the polygon of all crossing points sorted by angle. Written independently of the library's
/// clipper.
inline OraclePolyhedron cutByPlane(const OraclePolyhedron& poly, const Plane& planeIn, int tag = 1) {
  const Plane cut = normalizedPlane(planeIn);
  OraclePolyhedron out;
  out.planes = poly.planes;
  out.tags = poly.tags;
  out.planes.push_back(cut);
  out.tags.push_back(tag);
  out.scale = std::max(poly.scale, std::abs(cut.offset));
  const double tol = 1e-12 * out.scale;
  std::vector<Vec3> section;
  auto addUnique = [&](std::vector<Vec3>& pts, const Vec3& x) {
    for (const Vec3& p : pts)
      if ((p - x).norm() <= 1e-10 * out.scale) return;
    pts.push_back(x);
  };
  for (const OracleFace& f : poly.faces) {
    std::vector<Vec3> loop;
    const std::size_t m = f.loop.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3& p = f.loop[i];
      const Vec3& q = f.loop[(i + 1) % m];
      const double sp = cut.signedDistance(p), sq = cut.signedDistance(q);
      if (sp <= tol) loop.push_back(p);
      if (std::abs(sp) <= tol) addUnique(section, p);
      if ((sp < -tol && sq > tol) || (sp > tol && sq < -tol)) {
        const Vec3 x = p + (sp / (sp - sq)) * (q - p);
        loop.push_back(x);
        addUnique(section, x);
      }
    }
    if (loop.size() < 3) continue;
    OracleFace g = f;
    g.loop = loop;
    Vec3 va = Vec3::Zero();
    g.perimeter = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      va += loop[i].cross(loop[(i + 1) % loop.size()]);
      g.perimeter += (loop[(i + 1) % loop.size()] - loop[i]).norm();
    }
    g.area = 0.5 * va.dot(f.support.normal);
    if (g.area <= 1e-14 * out.scale * out.scale) continue;
    out.faces.push_back(std::move(g));
  }
  if (section.size() >= 3) {
    Vec3 mean = Vec3::Zero();
    for (const Vec3& v : section) mean += v;
    mean /= static_cast<double>(section.size());
    const Vec3 u = cut.normal.unitOrthogonal();
    const Vec3 w = cut.normal.cross(u);
    std::sort(section.begin(), section.end(), [&](const Vec3& p, const Vec3& q) {
      return std::atan2((p - mean).dot(w), (p - mean).dot(u)) <
             std::atan2((q - mean).dot(w), (q - mean).dot(u));
    });
    OracleFace g;
    g.plane = static_cast<int>(out.planes.size()) - 1;
    g.tag = tag;
    g.support = cut;
    g.loop = section;
    Vec3 va = Vec3::Zero();
    for (std::size_t i = 0; i < section.size(); ++i) {
      va += (section[i] - mean).cross(section[(i + 1) % section.size()] - mean);
      g.perimeter += (section[(i + 1) % section.size()] - section[i]).norm();
    }
    g.area = 0.5 * va.dot(cut.normal);
    if (g.area > 1e-14 * out.scale * out.scale) out.faces.push_back(std::move(g));
  }
  for (const OracleFace& f : out.faces)
    for (const Vec3& v : f.loop) addUnique(out.vertices, v);
  return out;
}

// ------------------------------------------------------------------------------- textbook closed forms
// Regular solids by circumradius R, edge a (Coxeter, "Regular Polytopes", Table I; the moments of inertia of
// the solid bodies about any axis through the centroid, isotropic for the Platonic solids, as listed e.g. in
// Wikipedia's "List of moments of inertia" and Harris & Stocker, "Handbook of Mathematics", §4.5):
//   tetrahedron  a = R·sqrt(8/3)      V = a³/(6√2)          A = √3 a²             I = m a²/20
//   cube         a = 2R/√3            V = a³                A = 6 a²              I = m a²/6
//   octahedron   a = R√2              V = √2 a³/3           A = 2√3 a²            I = m a²/10
//   icosahedron  a = R/sin(2π/5)      V = 5(3+√5) a³/12     A = 5√3 a²            I = (φ²/10) m a²
//   dodecahedron a = 4R/(√3(1+√5))    V = (15+7√5) a³/4     A = 3√(25+10√5) a²    I = (39φ+28)/150 m a²
// and their inradii r (the distance of every face plane from the centre):
//   R/3, a/2, R/√3, φ² a/(2√3), (a/20)·sqrt(250 + 110√5).
namespace closed_form {

inline const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;

struct Solid {
  int vertices = 0, edges = 0, faces = 0;
  int faceSides = 0, vertexDegree = 0;
  double edge = 0, volume = 0, area = 0, inertiaPerMassArea2 = 0, inradius = 0, circumradius = 0;
  double inertia(double density) const { return density * volume * inertiaPerMassArea2 * edge * edge; }
  /// Face planes n·x <= r written from the dual solid's vertex directions (not from any library shape).
  std::vector<Plane> planes;
};

inline std::vector<Plane> planesFromDirections(const std::vector<Vec3>& dirs, double inradius) {
  std::vector<Plane> out;
  for (const Vec3& d : dirs) out.push_back(Plane{d.normalized(), inradius});
  return out;
}

inline Solid tetrahedron(double R) {
  Solid s;
  s.vertices = 4, s.edges = 6, s.faces = 4, s.faceSides = 3, s.vertexDegree = 3;
  s.circumradius = R;
  s.edge = R * std::sqrt(8.0 / 3.0);
  const double a = s.edge;
  s.volume = a * a * a / (6.0 * std::sqrt(2.0));
  s.area = std::sqrt(3.0) * a * a;
  s.inertiaPerMassArea2 = 1.0 / 20.0;
  s.inradius = R / 3.0;
  // vertices along (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1); each face is opposite a vertex
  s.planes = planesFromDirections({{-1, -1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}}, s.inradius);
  return s;
}

inline Solid cube(double a) {
  Solid s;
  s.vertices = 8, s.edges = 12, s.faces = 6, s.faceSides = 4, s.vertexDegree = 3;
  s.edge = a;
  s.circumradius = a * std::sqrt(3.0) / 2.0;
  s.volume = a * a * a;
  s.area = 6.0 * a * a;
  s.inertiaPerMassArea2 = 1.0 / 6.0;
  s.inradius = a / 2.0;
  s.planes =
      planesFromDirections({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, a / 2.0);
  return s;
}

inline Solid octahedron(double R) {
  Solid s;
  s.vertices = 6, s.edges = 12, s.faces = 8, s.faceSides = 3, s.vertexDegree = 4;
  s.circumradius = R;
  s.edge = R * std::sqrt(2.0);
  const double a = s.edge;
  s.volume = std::sqrt(2.0) * a * a * a / 3.0;
  s.area = 2.0 * std::sqrt(3.0) * a * a;
  s.inertiaPerMassArea2 = 1.0 / 10.0;
  s.inradius = R / std::sqrt(3.0);
  std::vector<Vec3> d;
  for (int i = 0; i < 8; ++i) d.emplace_back(i & 1 ? -1 : 1, i & 2 ? -1 : 1, i & 4 ? -1 : 1);
  s.planes = planesFromDirections(d, s.inradius);
  return s;
}

inline Solid icosahedron(double R) {
  Solid s;
  s.vertices = 12, s.edges = 30, s.faces = 20, s.faceSides = 3, s.vertexDegree = 5;
  s.circumradius = R;
  s.edge = R / std::sin(2.0 * std::numbers::pi / 5.0);
  const double a = s.edge;
  s.volume = 5.0 * (3.0 + std::sqrt(5.0)) * a * a * a / 12.0;
  s.area = 5.0 * std::sqrt(3.0) * a * a;
  s.inertiaPerMassArea2 = kPhi * kPhi / 10.0;
  s.inradius = kPhi * kPhi * a / (2.0 * std::sqrt(3.0));
  // face normals = vertex directions of the dual dodecahedron: (±1,±1,±1), (0,±1/φ,±φ) and cyclic
  std::vector<Vec3> d;
  for (int i = 0; i < 8; ++i) d.emplace_back(i & 1 ? -1 : 1, i & 2 ? -1 : 1, i & 4 ? -1 : 1);
  for (int i = 0; i < 4; ++i) {
    const double p = (i & 1 ? -1 : 1) / kPhi, q = (i & 2 ? -1 : 1) * kPhi;
    d.emplace_back(0, p, q);
    d.emplace_back(p, q, 0);
    d.emplace_back(q, 0, p);
  }
  s.planes = planesFromDirections(d, s.inradius);
  return s;
}

inline Solid dodecahedron(double R) {
  Solid s;
  s.vertices = 20, s.edges = 30, s.faces = 12, s.faceSides = 5, s.vertexDegree = 3;
  s.circumradius = R;
  s.edge = 4.0 * R / (std::sqrt(3.0) * (1.0 + std::sqrt(5.0)));
  const double a = s.edge;
  s.volume = (15.0 + 7.0 * std::sqrt(5.0)) * a * a * a / 4.0;
  s.area = 3.0 * std::sqrt(25.0 + 10.0 * std::sqrt(5.0)) * a * a;
  s.inertiaPerMassArea2 = (39.0 * kPhi + 28.0) / 150.0;
  s.inradius = a / 20.0 * std::sqrt(250.0 + 110.0 * std::sqrt(5.0));
  // face normals = vertex directions of the dual icosahedron: (0,±1,±φ) and cyclic
  std::vector<Vec3> d;
  for (int i = 0; i < 4; ++i) {
    const double p = (i & 1 ? -1 : 1), q = (i & 2 ? -1 : 1) * kPhi;
    d.emplace_back(0, p, q);
    d.emplace_back(p, q, 0);
    d.emplace_back(q, 0, p);
  }
  s.planes = planesFromDirections(d, s.inradius);
  return s;
}

/// Rectangular box with edges (a, b, c) along x, y, z: V = abc, A = 2(ab+bc+ca),
/// I = m/12 · diag(b²+c², c²+a², a²+b²), circumradius ½·sqrt(a²+b²+c²).
struct Box {
  Vec3 size;
  double volume() const { return size.prod(); }
  double area() const { return 2.0 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x()); }
  Mat3 inertia(double density) const {
    const double m = density * volume();
    const Vec3 s2 = size.cwiseProduct(size);
    return (m / 12.0 * Vec3(s2.y() + s2.z(), s2.z() + s2.x(), s2.x() + s2.y())).asDiagonal();
  }
  double circumradius() const { return 0.5 * size.norm(); }
  std::vector<Plane> planes() const {
    const Vec3 h = 0.5 * size;
    return {{Vec3::UnitX(), h.x()},  {-Vec3::UnitX(), h.x()}, {Vec3::UnitY(), h.y()},
            {-Vec3::UnitY(), h.y()}, {Vec3::UnitZ(), h.z()},  {-Vec3::UnitZ(), h.z()}};
  }
};

/// Spherical cap of height h on a sphere of radius R: V = π h² (R − h/3).
inline double capVolume(double R, double h) {
  return std::numbers::pi * h * h * (R - h / 3.0);
}

}  // namespace closed_form

// ------------------------------------------------------------------------------------------------ small
// helpers
/// Smallest distance from x to any point of `pts`.
inline double nearestDistance(std::span<const Vec3> pts, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : pts) best = std::min(best, (p - x).norm());
  return best;
}

/// Axis-aligned box of a point set.
inline std::pair<Vec3, Vec3> boundingBox(std::span<const Vec3> pts) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

/// Number of standard errors between a value and an estimate (the statistic the Monte Carlo tests bound).
inline double zScore(double value, const McEstimate& e) {
  return std::abs(value - e.value) / e.sigma;
}

}  // namespace demsph::verification
