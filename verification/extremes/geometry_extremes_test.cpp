// Geometry at its extremes (label `extremes`): bodies of 30 to 320 planes, faces a billionth of the body,
// and contacts exactly vertex-on-face and edge-on-edge from touching (d = 0) to a small positive depth,
// through every detector (kernels/detectors). Complements verification/geometry/degenerate_inputs_test.cpp
// (nearly parallel planes, slivers, duplicated planes, touching cubes), which is not repeated here.
//
// Independent values: closed forms derived in the comments; the brute-force oracles of
// verification/geometry/geometry_oracles.hpp (vertices from every triple of planes, moments by the
// divergence theorem with Radon's rule, Monte Carlo, a plane cut of its own); a re-implementation of the
// single-plane detector's documented algorithm on the oracle polyhedra.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/overlap.hpp"
#include "geometry/shapes.hpp"
#include "kernels/detectors/bounding_sphere.hpp"
#include "kernels/detectors/halfspace_overlap.hpp"
#include "kernels/detectors/single_plane.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
namespace k = demsph::kernels;
namespace cf = closed_form;
using g::ConvexPolyhedron;
using g::Mat3;
using g::Plane;
using g::Quat;
using g::Vec3;

const double kSqrt2 = std::sqrt(2.0);
const double kSqrt3 = std::sqrt(3.0);

g::Pose at(const Vec3& position, const Quat& q = Quat::Identity()) {
  g::Pose p;
  p.position = position;
  p.orientation = q;
  return p;
}

bool finite(const Vec3& v) {
  return v.allFinite();
}

/// The planes of a built body's faces (for bodies that come from a generator, e.g. the geodesic sphere).
std::vector<Plane> facePlanes(const ConvexPolyhedron& p) {
  std::vector<Plane> out;
  for (const g::Face& f : p.faces()) out.push_back(f.plane);
  return out;
}

/// Every number is finite, Euler's formula V − E + F = 2 holds, every edge has two distinct faces, and every
/// vertex lies on the planes of the faces whose loops hold it, within the merge tolerance kMergeRelTol·L
/// (a merged vertex is the mean of vertices each on its planes to kClipRelTol·L).
void expectValidBody(const ConvexPolyhedron& p, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(static_cast<long>(p.vertices().size()) - static_cast<long>(p.edges().size()) +
                static_cast<long>(p.faces().size()),
            2);
  for (const Vec3& v : p.vertices()) EXPECT_TRUE(finite(v));
  for (const g::Edge& e : p.edges()) EXPECT_NE(e.faces[0], e.faces[1]);
  double worst = 0.0;
  for (const g::Face& f : p.faces()) {
    EXPECT_GE(f.loop.size(), 3u);
    for (int i : f.loop)
      worst = std::max(worst, std::abs(f.plane.signedDistance(p.vertices()[std::size_t(i)])));
  }
  EXPECT_LE(worst, g::kMergeRelTol * p.lengthScale());
  EXPECT_TRUE(std::isfinite(p.volume()) && p.volume() > 0.0);
}

/// Library mass properties against the oracle polyhedron built from `planes`, relative tolerance `tol`
/// (volume; centroid in units of L; inertia in units of its trace).
void expectMassPropertiesMatchOracle(const ConvexPolyhedron& body, std::span<const Plane> planes, double tol,
                                     const std::string& what) {
  SCOPED_TRACE(what);
  const OraclePolyhedron o = bruteForcePolyhedron(planes);
  ASSERT_FALSE(o.empty());
  EXPECT_EQ(o.faces.size(), body.faces().size());
  EXPECT_EQ(o.vertices.size(), body.vertices().size());
  const OracleMoments m = divergenceMoments(o);
  const g::MassProperties mp = g::massProperties(body, 1.0);
  const Mat3 I = m.inertia(1.0);
  EXPECT_LE(std::abs(mp.volume / m.volume - 1.0), tol);
  EXPECT_LE(std::abs(mp.area / m.area - 1.0), tol);
  EXPECT_LE((mp.centroid - m.centroid).norm(), tol * body.lengthScale());
  EXPECT_LE((mp.inertia - I).norm(), tol * I.trace());
}

// ------------------------------------------------------------------------------------------ 30+ planes
// Tolerance of the mass-property comparisons, 1e-12 relative: both sides sum O(100–1000) closed-form
// contributions of O(1) with round-off ~1e-16 each, and the oracle's vertices (Cramer's rule on triples of
// planes at angles ≥ ~0.1 rad apart) carry ~1e-15 absolute error; 1e-12 is the geometry suite's own bound
// (mass_properties_test) and leaves a factor ≥ 100.
constexpr double kMassTol = 1e-12;

// Geodesic sphere, level 2: 320 planes tangent to the sphere of inradius r. Closed forms: every face plane is
// at distance r from the centre, so the body is the union of 320 pyramids of height r on the faces and
// V = r·A/3 exactly; its symmetry group is the icosahedral group, which acts irreducibly on R³, so the
// centroid is the centre and the inertia tensor is isotropic, I = (tr I / 3)·1. And the body lies between the
// inscribed sphere (V > 4/3 π r³) and the sphere through its vertices.
TEST(ManyPlanes, GeodesicSphereOf320PlanesMatchesOracleAndSymmetry) {
  const double r = 1.0;
  const ConvexPolyhedron s = g::shapes::geodesicSphere(r, 2);
  expectValidBody(s, "geodesic level 2");
  ASSERT_EQ(s.faces().size(), 320u);
  expectMassPropertiesMatchOracle(s, facePlanes(s), kMassTol, "geodesic level 2");
  const g::MassProperties mp = g::massProperties(s, 1.0);
  EXPECT_LE(std::abs(mp.volume / (r * mp.area / 3.0) - 1.0), kMassTol);
  EXPECT_LE(mp.centroid.norm(), kMassTol * s.lengthScale());
  EXPECT_LE((mp.inertia - mp.inertia.trace() / 3.0 * Mat3::Identity()).norm(), kMassTol * mp.inertia.trace());
  const double R = s.boundingRadius();
  EXPECT_GT(mp.volume, 4.0 / 3.0 * std::numbers::pi * r * r * r);
  EXPECT_LT(mp.volume, 4.0 / 3.0 * std::numbers::pi * R * R * R);
}

// A right prism on a regular 40-gon (42 planes) of circumradius Rc, height H, axis z. With α = 2π/n, the
// polygon is n triangles (centre, v_i, v_{i+1}) of area ½ Rc² sin α, so A = (n/2) Rc² sin α. The polar moment
// of a triangle about its vertex O, with the other vertices P, Q, is (A_t/6)(|P|² + |Q|² + P·Q)
// = (Rc² sin α / 12) Rc² (2 + cos α); summed, J = n Rc⁴ sin α (2 + cos α)/12 (a square, n = 4, Rc = a/√2:
// a⁴/6 ✓). By the n-fold symmetry (n ≥ 3) the in-plane second moments are J/2 each and the product zero.
// Density 1: V = A H, I_zz = H J, I_xx = I_yy = H J/2 + A H³/12, centroid 0.
TEST(ManyPlanes, FortySidedPrismMatchesClosedFormAndOracle) {
  const int n = 40;
  const double Rc = 0.8, H = 0.3;
  const double alpha = 2.0 * std::numbers::pi / n;
  std::vector<Plane> planes;
  for (int i = 0; i < n; ++i) {
    const double phi = (i + 0.5) * alpha;  // the side between vertices at angles i·α and (i+1)·α
    planes.push_back({Vec3(std::cos(phi), std::sin(phi), 0.0), Rc * std::cos(0.5 * alpha)});
  }
  planes.push_back({Vec3::UnitZ(), 0.5 * H});
  planes.push_back({-Vec3::UnitZ(), 0.5 * H});
  const ConvexPolyhedron p = ConvexPolyhedron::fromPlanes(planes, "prism-40");
  expectValidBody(p, "prism-40");
  ASSERT_EQ(p.faces().size(), 42u);
  ASSERT_EQ(p.vertices().size(), 80u);
  const double area = 0.5 * n * Rc * Rc * std::sin(alpha);
  const double J = n * std::pow(Rc, 4) * std::sin(alpha) * (2.0 + std::cos(alpha)) / 12.0;
  const Mat3 I =
      Vec3(H * J / 2 + area * H * H * H / 12, H * J / 2 + area * H * H * H / 12, H * J).asDiagonal();
  const g::MassProperties mp = g::massProperties(p, 1.0);
  EXPECT_LE(std::abs(mp.volume / (area * H) - 1.0), kMassTol);
  EXPECT_LE(mp.centroid.norm(), kMassTol * p.lengthScale());
  EXPECT_LE((mp.inertia - I).norm(), kMassTol * I.trace());
  expectMassPropertiesMatchOracle(p, planes, kMassTol, "prism-40");
}

// A random convex hull of 200 planes (the paper's grain generator at its maximum, distances in [0.9, 1]):
// the library against the oracle built from the same input planes. The sample is representative: at least
// 30 of the 200 planes carry a face (the others are cut away by their neighbours).
TEST(ManyPlanes, RandomHullOf200PlanesMatchesOracle) {
  for (const std::uint64_t seed : {5u, 17u}) {
    const g::shapes::RandomGrainParams params{.planes = 200, .seed = seed, .radius = 1.0, .minRatio = 0.9};
    const std::vector<Plane> planes = g::shapes::randomGrainPlanes(params);
    const ConvexPolyhedron grain = g::shapes::randomGrain(params);
    const std::string name = "grain-200 seed " + std::to_string(seed);
    expectValidBody(grain, name);
    EXPECT_GE(grain.faces().size(), 30u);
    expectMassPropertiesMatchOracle(grain, planes, kMassTol, name);
  }
}

/// The oracle of an overlap: the polyhedron of both bodies' planes (tags 0 = A, 1 = B), its divergence
/// moments, the normal Σ A_i n_i over the faces on A's planes, normalised, and the extent along it.
/// A's planes whose half-space holds all of B are left out first (they cannot bound A ∩ B, so the result is
/// the same; it keeps the O(n³) oracle quick under the sanitizers): B's ball, centre c = the mean of B's
/// oracle vertices and radius ρ = the farthest of them, lies in n·x <= d iff n·c + ρ <= d.
struct OracleOverlap {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
  double depth = 0.0;
};
OracleOverlap oracleOverlap(std::span<const Plane> aIn, std::span<const Plane> b) {
  const OraclePolyhedron ob = bruteForcePolyhedron(b);
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : ob.vertices) c += v;
  c /= static_cast<double>(ob.vertices.size());
  double rho = 0.0;
  for (const Vec3& v : ob.vertices) rho = std::max(rho, (v - c).norm());
  std::vector<Plane> a;
  for (const Plane& p : aIn) {
    const Plane q = normalizedPlane(p);
    if (q.normal.dot(c) + rho > q.offset) a.push_back(q);
  }
  std::vector<Plane> all(a.begin(), a.end());
  all.insert(all.end(), b.begin(), b.end());
  std::vector<int> tags(a.size(), 0);
  tags.resize(all.size(), 1);
  const OraclePolyhedron o = bruteForcePolyhedron(all, tags);
  OracleOverlap r;
  if (o.empty()) return r;
  const OracleMoments m = divergenceMoments(o);
  r.volume = m.volume;
  r.centroid = m.centroid;
  Vec3 s = Vec3::Zero();
  for (const OracleFace& f : o.faces)
    if (f.tag == 0) s += f.area * f.support.normal;
  r.normal = s.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& v : o.vertices) {
    lo = std::min(lo, r.normal.dot(v));
    hi = std::max(hi, r.normal.dot(v));
  }
  r.depth = hi - lo;
  return r;
}

// Overlaps of many-plane bodies: the geodesic sphere (320 planes) with the 40-prism (42), and a 200-plane
// random hull with the prism, turned and shifted so that the overlap is a sizeable, irregular part of both.
// Against the oracle overlap (tolerance 1e-11: the sums of the mass-property comparison above, over an
// overlap whose vertices come from planes of two bodies meeting at arbitrary angles, some nearly parallel —
// a factor 10 looser than kMassTol for those ill-conditioned triples) and, for the volume, a Monte Carlo
// estimate (4 standard errors, a two-sided 6e-5 probability of a false alarm).
TEST(ManyPlanes, OverlapOfManyPlaneBodiesMatchesOracleAndMonteCarlo) {
  const ConvexPolyhedron sphere = g::shapes::geodesicSphere(1.0, 2);
  std::vector<Plane> prismPlanes;
  for (int i = 0; i < 40; ++i) {
    const double phi = (i + 0.5) * 2.0 * std::numbers::pi / 40;
    prismPlanes.push_back({Vec3(std::cos(phi), std::sin(phi), 0.0), 0.6});
  }
  prismPlanes.push_back({Vec3::UnitZ(), 0.4});
  prismPlanes.push_back({-Vec3::UnitZ(), 0.4});
  const ConvexPolyhedron prism = ConvexPolyhedron::fromPlanes(prismPlanes, "prism-40");
  const std::vector<Plane> grainPlanes =
      g::shapes::randomGrainPlanes({.planes = 200, .seed = 23, .minRatio = 0.9});
  const ConvexPolyhedron grain = g::shapes::randomGrain({.planes = 200, .seed = 23, .minRatio = 0.9});

  const Quat q(Eigen::AngleAxisd(0.7, Vec3(1, 2, -0.5).normalized()));
  const Vec3 shift(0.9, 0.35, -0.2);
  struct Case {
    std::string name;
    const ConvexPolyhedron* a;
    std::vector<Plane> aPlanes;
  };
  const std::vector<Case> cases{{"geodesic x prism", &sphere, facePlanes(sphere)},
                                {"grain-200 x prism", &grain, grainPlanes}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const ConvexPolyhedron B = prism.transformed(at(shift, q));
    const std::vector<Plane> bPlanes = movedPlanes(prismPlanes, q.toRotationMatrix(), shift);
    const g::OverlapResult r = g::overlap(*c.a, B);
    const OracleOverlap o = oracleOverlap(c.aPlanes, bPlanes);
    ASSERT_TRUE(r.overlapping);
    ASSERT_GT(o.volume, 0.02 * prism.volume());  // a sizeable overlap, not a sliver
    ASSERT_LT(o.volume, 0.98 * prism.volume());  // and not all of the prism
    const double L = c.a->lengthScale();
    EXPECT_LE(std::abs(r.volume / o.volume - 1.0), 1e-11);
    EXPECT_LE((r.centroid - o.centroid).norm(), 1e-11 * L);
    EXPECT_LE((r.normal - o.normal).norm(), 1e-11);
    EXPECT_LE(std::abs(r.depth - o.depth), 1e-11 * L);
    EXPECT_TRUE(r.normalFromFaces);
    // Monte Carlo over the box of the prism's bounding sphere
    std::vector<Plane> all = c.aPlanes;
    for (Plane& p : all) p = normalizedPlane(p);
    all.insert(all.end(), bPlanes.begin(), bPlanes.end());
    const double rb = B.boundingRadius();
    const McMoments mc = monteCarloMoments(all, B.centroid() - Vec3::Constant(rb),
                                           B.centroid() + Vec3::Constant(rb), 200000, 99);
    EXPECT_LE(zScore(r.volume, mc.volume), 4.0);
  }
}

// ------------------------------------------------------------------------------------------ tiny faces
// The unit cube with its corner (½, ½, ½) chopped by x + y + z <= 3/2 − s: the corner tetrahedron of legs s
// (volume s³/6) is gone, V = 1 − s³/6. s from 0.1 down to 1e-12 of the edge, and s = 0 (the plane through the
// vertex, which only touches the cube). For s ≥ 1e-8 the new triangle's edges (√2 s) are longer than the
// merge tolerance kMergeRelTol·L (L = √3), so the face survives: 7 faces, 10 vertices; for s ≤ 1e-12 the
// corner is within the clipping tolerance kClipRelTol·L of the plane: nothing is cut, 6 faces, 8 vertices.
// In between (s = 1e-9, 1e-10: the triangle shorter than the merge tolerance) the library may keep or merge
// the face; either way the body must be valid. Volume tolerance 1e-14 absolute: round-off on O(1)
// coordinates (the deficit s³/6 ≤ 1.7e-4 is resolved to that).
//
// Continuity of the overlap with the unit cube B at (0.9, 0.9, 0.9): unchopped, A ∩ B = [0.4, 0.5]³
// (V0 = 1e-3, centroid 0.45·(1,1,1)); chopped (s ≤ 0.1, the tetrahedron lies in that box),
// V = 1e-3 − s³/6 and, the tetrahedron's centroid being (½ − s/4)(1,1,1),
// C = (V0·0.45 − (s³/6)(½ − s/4))/V · (1,1,1). As s → 0 both tend to the unchopped values.
TEST(TinyFaces, CornerChoppedCubeIsValidExactAndItsOverlapContinuous) {
  const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at(Vec3(0.9, 0.9, 0.9)));
  const g::OverlapResult unchopped = g::overlap(g::shapes::cube(1.0), B);
  ASSERT_TRUE(unchopped.overlapping);
  EXPECT_LE(std::abs(unchopped.volume - 1e-3), 1e-15);
  for (const double s : {1e-1, 1e-3, 1e-6, 1e-8, 1e-9, 1e-10, 1e-12, 0.0}) {
    const std::string name = "chop s=" + ::testing::PrintToString(s);
    SCOPED_TRACE(name);
    std::vector<Plane> planes = cf::cube(1.0).planes;
    planes.push_back({Vec3(1, 1, 1).normalized(), (1.5 - s) / kSqrt3});
    const ConvexPolyhedron A = ConvexPolyhedron::fromPlanes(planes, name);
    expectValidBody(A, name);
    EXPECT_LE(std::abs(A.volume() - (1.0 - s * s * s / 6.0)), 1e-14);
    if (s >= 1e-8) {
      EXPECT_EQ(A.faces().size(), 7u);
      EXPECT_EQ(A.vertices().size(), 10u);
    } else if (s <= 1e-12) {
      EXPECT_EQ(A.faces().size(), 6u);
      EXPECT_EQ(A.vertices().size(), 8u);
    } else {
      std::printf("[ info ] chop s = %g: %zu faces, %zu vertices\n", s, A.faces().size(),
                  A.vertices().size());
    }
    const g::OverlapResult r = g::overlap(A, B);
    ASSERT_TRUE(r.overlapping);
    const double vt = s * s * s / 6.0, V = 1e-3 - vt;
    const Vec3 C = (1e-3 * 0.45 - vt * (0.5 - 0.25 * s)) / V * Vec3::Ones();
    // 1e-15 absolute on a volume of 1e-3 and on O(1) coordinates: round-off of the clip.
    EXPECT_LE(std::abs(r.volume - V), 1e-15);
    EXPECT_LE((r.centroid - C).norm(), 1e-13);
    // the normal: A's faces in the overlap are x = ½, y = ½, z = ½ of equal area (1e-2 − s²/2 each, by
    // symmetry) and the tiny chop face, all with a normal along +(1,1,1): n_f = (1,1,1)/√3 for every s.
    EXPECT_LE((r.normal - Vec3(1, 1, 1).normalized()).norm(), 1e-13);
    // continuity with the unchopped overlap: the differences are the tetrahedron's, ≤ s³/6 (+ round-off)
    EXPECT_LE(std::abs(r.volume - unchopped.volume), vt + 2e-15);
    EXPECT_LE((r.centroid - unchopped.centroid).norm(), 1e3 * vt + 2e-13);
  }
}

// The unit cube with its edge x = y = ½ bevelled by x + y <= 1 − s: a triangular prism of legs s and length 1
// is gone, V = 1 − s²/2 (1e-14 absolute, as above). Its overlap with the box B = [0.4, 0.6] × [0.4, 0.6] ×
// [−0.3, 0.3] around that edge: unbevelled 0.1 × 0.1 × 0.6 = 6e-3, bevelled 6e-3 − 0.6 s²/2 (s ≤ 0.1).
TEST(TinyFaces, BevelledEdgeIsValidExactAndItsOverlapContinuous) {
  const ConvexPolyhedron B = g::shapes::box(Vec3(0.2, 0.2, 0.6)).transformed(at(Vec3(0.5, 0.5, 0.0)));
  for (const double s : {1e-1, 1e-4, 1e-7, 1e-9, 1e-12, 0.0}) {
    const std::string name = "bevel s=" + ::testing::PrintToString(s);
    SCOPED_TRACE(name);
    std::vector<Plane> planes = cf::cube(1.0).planes;
    planes.push_back({Vec3(1, 1, 0).normalized(), (1.0 - s) / kSqrt2});
    const ConvexPolyhedron A = ConvexPolyhedron::fromPlanes(planes, name);
    expectValidBody(A, name);
    EXPECT_LE(std::abs(A.volume() - (1.0 - 0.5 * s * s)), 1e-14);
    if (s >= 1e-7) {
      EXPECT_EQ(A.faces().size(), 7u);
    } else if (s <= 1e-12) {
      EXPECT_EQ(A.faces().size(), 6u);
    }
    const g::OverlapResult r = g::overlap(A, B);
    ASSERT_TRUE(r.overlapping);
    EXPECT_LE(std::abs(r.volume - (6e-3 - 0.3 * s * s)), 1e-15);
    // centroid z = 0 and x = y by symmetry; n_f along (1,1,0)/√2 (A's faces x = ½, y = ½ and the bevel)
    EXPECT_LE(std::abs(r.centroid.z()) + std::abs(r.centroid.x() - r.centroid.y()), 1e-13);
    EXPECT_LE((r.normal - Vec3(1, 1, 0).normalized()).norm(), 1e-13);
  }
}

// ------------------------------------------------------------------------ vertex-on-face, edge-on-edge
/// The documented single-plane algorithm (single_plane.hpp) re-implemented on oracle polyhedra: the face with
/// the smallest penetration p_f = d_f − min_v n_f·v of the other body (A's faces first, ties to the first),
/// separated if any p_f ≤ 0, else the other body cut by that plane (the oracle's own cut).
struct SinglePlaneOracle {
  bool touching = false;
  double volume = 0.0, depth = 0.0;
  Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
};
SinglePlaneOracle singlePlaneOracle(const OraclePolyhedron& a, const OraclePolyhedron& b) {
  SinglePlaneOracle r;
  double best = std::numeric_limits<double>::infinity();
  const OracleFace* face = nullptr;
  bool onA = true;
  for (const bool ownerIsA : {true, false}) {
    const OraclePolyhedron& owner = ownerIsA ? a : b;
    const OraclePolyhedron& other = ownerIsA ? b : a;
    for (const OracleFace& f : owner.faces) {
      double lo = std::numeric_limits<double>::infinity();
      for (const Vec3& v : other.vertices) lo = std::min(lo, f.support.normal.dot(v));
      const double pen = f.support.offset - lo;
      if (!(pen > 0.0)) return r;
      if (pen < best) best = pen, face = &f, onA = ownerIsA;
    }
  }
  const OraclePolyhedron cap = cutByPlane(onA ? b : a, face->support);
  if (cap.empty()) return r;
  const OracleMoments m = divergenceMoments(cap);
  r.touching = true;
  r.volume = m.volume;
  r.point = m.centroid;
  r.depth = best;
  r.normal = onA ? face->support.normal : Vec3(-face->support.normal);
  return r;
}

void expectNoContact(const k::ContactGeometry& c, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_FALSE(c.touching);
  EXPECT_EQ(c.volume, 0.0);
  EXPECT_EQ(c.depth, 0.0);
  EXPECT_EQ(c.normal, Vec3::Zero());
  EXPECT_EQ(c.point, Vec3::Zero());
}

/// The bounding-sphere detector's contact of two unit cubes (dummy radius R = √3/2) with centroids cA, cB:
/// δ = 2R − D; the lens of two equal spheres is two caps of height δ/2, V = 2 π (δ/2)² (R − δ/6); normal
/// (cB − cA)/D; point cA + n (R − δ/2). Tolerance 1e-12 relative: round-off of a distance and a few products.
void expectBoundingSpherePair(const ConvexPolyhedron& A, const ConvexPolyhedron& B, const Vec3& cA,
                              const Vec3& cB) {
  const double R = kSqrt3 / 2.0;
  const double D = (cB - cA).norm(), delta = 2.0 * R - D;
  const k::ContactGeometry c = k::BoundingSphere::detect(A, B);
  ASSERT_TRUE(c.touching);
  EXPECT_LE(std::abs(c.depth - delta), 1e-12);
  EXPECT_LE(std::abs(c.volume / (2.0 * cf::capVolume(R, 0.5 * delta)) - 1.0), 1e-12);
  const Vec3 n = (cB - cA) / D;
  EXPECT_LE((c.normal - n).norm(), 1e-12);
  EXPECT_LE((c.point - (cA + n * (R - 0.5 * delta))).norm(), 1e-12);
}

/// Relative tolerance on an overlap volume ∝ d³ at depth d: the three lengths ∝ d of the small polyhedron
/// are differences of O(1) coordinates each carrying a few ulps (rotation, translation, plane offsets; ≲
/// 1e-15 absolute), i.e. 1e-15/d relative each, 3e-15/d in the volume; doubled, plus 1e-13 for the sums.
double smallVolumeTol(double d) {
  return 1e-13 + 6e-15 / d;
}

// A unit cube B turned so that its corner (−½,−½,−½) points straight down (−z) onto the top face z = ½ of the
// unit cube A, pressed in by d. Closed form: the overlap is the corner of B below z = ½, cut off by a plane
// perpendicular to the body diagonal at distance d from the vertex. The three edges from the vertex make
// the angle acos(1/√3) with the diagonal, so the plane meets them at t = √3 d; the corner tetrahedron of
// three orthogonal legs t has V = t³/6 = (√3 d)³/6 = (√3/2) d³. Its centroid is the mean of its four
// vertices: the apex (x0, y0, ½ − d) and the base triangle centred on the diagonal at z = ½, so
// C = (x0, y0, ½ − d/4). The only overlap face on A's planes is A's top: n_f = +z, and the depth (extent
// along n_f) is d. Valid while the base triangle (circumradius t·√(2/3) = √2 d) stays inside A's top face:
// d ≤ 0.05 with (x0, y0) = (0.1, −0.15).
//   halfspace_overlap: exactly that; nothing at d = 0 (touching is no contact) and, by the documented clip
//     tolerance, for d below kClipRelTol·L ≈ 2e-11 either nothing or the closed form;
//   single_plane: A's top face has the least penetration (d; B's faces see A's bulk, ≥ 0.3), B's cap beyond
//     it is the tetrahedron: exact too (its documented exact case, a face on a vertex), checked against the
//     re-implemented algorithm as well;
//   bounding_sphere: the dummies (R = √3/2) overlap by δ = √3 − D ≈ 0.37 + d, already at d = 0 and below:
//     it reports a contact of volume ≈ 0.05, three orders above the true one at d = 0.05 (its documented
//     shape error), asserted against the lens closed form.
TEST(FeatureContacts, VertexOnFaceThroughEveryDetector) {
  const ConvexPolyhedron A = g::shapes::cube(1.0);
  const Quat q = Quat::FromTwoVectors(Vec3(-1, -1, -1).normalized(), -Vec3::UnitZ());
  const ConvexPolyhedron B0 = g::shapes::cube(1.0).transformed(at(Vec3::Zero(), q));
  double zmin = 1e300;
  for (const Vec3& v : B0.vertices()) zmin = std::min(zmin, v.z());
  ASSERT_LE(std::abs(zmin + kSqrt3 / 2.0), 1e-15);
  const double x0 = 0.1, y0 = -0.15;
  const OraclePolyhedron oA = bruteForcePolyhedron(cf::cube(1.0).planes);
  for (const double d : {0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 0.05}) {
    SCOPED_TRACE(::testing::Message() << "d = " << d);
    const Vec3 pos(x0, y0, 0.5 - zmin - d);
    const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at(pos, q));
    const k::ContactGeometry h = k::HalfspaceOverlap::detect(A, B);
    const k::ContactGeometry sp = k::SinglePlane::detect(A, B);
    expectBoundingSpherePair(A, B, Vec3::Zero(), pos);
    if (d == 0.0) {
      expectNoContact(h, "halfspace_overlap touching");
      expectNoContact(sp, "single_plane touching");
      continue;
    }
    const double V = kSqrt3 / 2.0 * d * d * d;
    const Vec3 C(x0, y0, 0.5 - 0.25 * d);
    for (const auto& [name, c] :
         {std::pair<std::string, k::ContactGeometry>{"halfspace_overlap", h}, {"single_plane", sp}}) {
      SCOPED_TRACE(name);
      if (d < 2e-11 && !c.touching) {  // below the documented clipping tolerance: "no contact" is allowed
        expectNoContact(c, name + " below the clip tolerance");
        continue;
      }
      ASSERT_TRUE(c.touching);
      EXPECT_LE(std::abs(c.volume / V - 1.0), smallVolumeTol(d)) << "V = " << c.volume << " vs " << V;
      // the centroid: coordinates O(1), the tetrahedron's offset from the apex ∝ d: ~1e-15 absolute
      EXPECT_LE((c.point - C).norm(), 1e-14 + 1e-12 * d);
      EXPECT_TRUE(finite(c.normal));
      EXPECT_LE((c.normal - Vec3::UnitZ()).norm(), 1e-12);
      EXPECT_LE(std::abs(c.depth / d - 1.0), smallVolumeTol(d));
    }
    if (d >= 1e-6) {  // the re-implemented single-plane algorithm agrees (its cut is not reliable below)
      const SinglePlaneOracle o = singlePlaneOracle(
          oA, bruteForcePolyhedron(movedPlanes(cf::cube(1.0).planes, q.toRotationMatrix(), pos)));
      ASSERT_TRUE(o.touching);
      EXPECT_LE(std::abs(sp.volume / o.volume - 1.0), smallVolumeTol(d));
      EXPECT_LE((sp.normal - o.normal).norm(), 1e-12);
    }
  }
}

// Unit cube A turned 45° about x (its top is an edge along x at z = z_A = √2/2, y = 0) and unit cube B
// turned 45° about y (its bottom an edge along y), the edges crossed at right angles at x = xB = 0.1, B
// pressed down by d. Closed form: near the edges A is z <= z_A − |y| (its two faces (0, ±1, 1)/√2) and B is
// z >= z_A − d + |x − xB| (its faces (±1, 0, −1)/√2). With w = z − (z_A − d) ∈ [0, d], the section at w is
// the rectangle |x − xB| <= w, |y| <= d − w of area 4 w (d − w), so V = ∫_0^d 4w(d − w) dw = (2/3) d³, and
// ∫ w·4w(d − w) dw / V = (d⁴/3)/(2d³/3) = d/2: the centroid is (xB, 0, z_A − d/2). A's overlap faces are
// its two ridge faces, each of area √2 d² (projected on the xz-plane the face is the triangle |x − xB| <= w,
// area d², tilted by 45°): Σ A_i n_i = √2 d² [(0,1,1) + (0,−1,1)]/√2 = 2d² ẑ, so n_f = +z and the depth is d.
// Valid while the rectangles stay inside the faces: d ≤ 0.05.
//   halfspace_overlap: exactly that (and nothing at d = 0);
//   single_plane: only face normals are tried, and none separates crossed edges: A's ridge faces see B's
//     edge end at penetration (1 + 2d)/(2√2), B's ridge face (−1, 0, −1)/√2 sees A's edge end at
//     (1 + 2d − 2xB)/(2√2), the smallest (the offset xB breaks the tie). So it reports a contact even when
//     touching (d = 0) and when 0.2 apart (d = −0.2; its documented limitation (2)): depth (0.8 + 2d)/(2√2),
//     normal (1, 0, 1)/√2, and the volume of A beyond that plane of B (0.021 at d = 0, 2 % of a cube),
//     checked against the re-implemented algorithm;
//   bounding_sphere: δ = √3 − |cB − cA|, the lens closed form.
TEST(FeatureContacts, EdgeOnEdgeThroughEveryDetector) {
  const Quat qA(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()));
  const Quat qB(Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitY()));
  const ConvexPolyhedron A = g::shapes::cube(1.0).transformed(at(Vec3::Zero(), qA));
  const ConvexPolyhedron B0 = g::shapes::cube(1.0).transformed(at(Vec3::Zero(), qB));
  double zA = -1e300, zB0 = 1e300;
  for (const Vec3& v : A.vertices()) zA = std::max(zA, v.z());
  for (const Vec3& v : B0.vertices()) zB0 = std::min(zB0, v.z());
  ASSERT_LE(std::abs(zA - kSqrt2 / 2), 1e-15);
  ASSERT_LE(std::abs(zB0 + kSqrt2 / 2), 1e-15);
  const double xB = 0.1;
  const OraclePolyhedron oA =
      bruteForcePolyhedron(movedPlanes(cf::cube(1.0).planes, qA.toRotationMatrix(), Vec3::Zero()));
  for (const double d : {-0.2, 0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 0.05}) {
    SCOPED_TRACE(::testing::Message() << "d = " << d);
    const Vec3 pos(xB, 0.0, zA - zB0 - d);
    const ConvexPolyhedron B = g::shapes::cube(1.0).transformed(at(pos, qB));
    expectBoundingSpherePair(A, B, Vec3::Zero(), pos);

    const k::ContactGeometry h = k::HalfspaceOverlap::detect(A, B);
    if (d <= 0.0) {
      expectNoContact(h, "halfspace_overlap touching or apart");
    } else if (d < 2e-11 && !h.touching) {
      expectNoContact(h, "halfspace_overlap below the clip tolerance");
    } else {
      ASSERT_TRUE(h.touching);
      const double V = 2.0 / 3.0 * d * d * d;
      EXPECT_LE(std::abs(h.volume / V - 1.0), smallVolumeTol(d)) << "V = " << h.volume << " vs " << V;
      EXPECT_LE((h.point - Vec3(xB, 0.0, zA - 0.5 * d)).norm(), 1e-14 + 1e-12 * d);
      EXPECT_TRUE(finite(h.normal));
      EXPECT_LE((h.normal - Vec3::UnitZ()).norm(), 1e-12);
      EXPECT_LE(std::abs(h.depth / d - 1.0), smallVolumeTol(d));
    }

    const k::ContactGeometry sp = k::SinglePlane::detect(A, B);
    ASSERT_TRUE(sp.touching);  // also at d = 0 and 0.2 apart: no face normal separates crossed edges
    EXPECT_LE(std::abs(sp.depth - (0.8 + 2.0 * d) / (2.0 * kSqrt2)), 1e-14);
    EXPECT_LE((sp.normal - Vec3(1, 0, 1).normalized()).norm(), 1e-14);
    const SinglePlaneOracle o = singlePlaneOracle(
        oA, bruteForcePolyhedron(movedPlanes(cf::cube(1.0).planes, qB.toRotationMatrix(), pos)));
    ASSERT_TRUE(o.touching);
    // an O(1) cap: the mass-property tolerance
    EXPECT_LE(std::abs(sp.volume / o.volume - 1.0), kMassTol);
    EXPECT_LE((sp.point - o.point).norm(), kMassTol);
    EXPECT_LE((sp.normal - o.normal).norm(), 1e-14);
    EXPECT_LE(std::abs(sp.depth - o.depth), 1e-14);
  }
}

}  // namespace
}  // namespace demsph::verification
