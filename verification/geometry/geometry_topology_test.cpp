// Topology of the polyhedra built from half-spaces (Nassauer, Liedke & Kuna 2016, §2, Eq. 1): closed
// two-manifold surfaces of a convex body. For every shape, including 1000 seeded random grains:
//   Euler's formula V − E + F = 2; every edge has exactly two faces and is traversed once in each direction
//   (consistent orientation); every face loop is planar, strictly convex and counter-clockwise about its
//   outward normal (own vector area · normal > 0); every vertex satisfies every face plane and lies on at
//   least three of them; a face per plane at most, on the plane it claims to come from.
// Geometric tolerance: the library merges vertices closer than kMergeRelTol × lengthScale (= 1e-9 L) into
// their mean, which may move a vertex off its planes by up to that distance; that is the documented accuracy
// of the vertex positions, used below for "on the plane" / "inside the plane" checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/shapes.hpp"
#include "slow_mode.hpp"

// The suites TopologySlow (label `slow`, verification/slow_mode.hpp) repeat the sampled statements with
// 10 000 grains instead of 1000 and geodesic spheres up to level 4.
namespace demsph::verification {
namespace {

/// The number of samples relative to the default test: 10 in the slow one.
int scale() {
  return slowRun() ? 10 : 1;
}

namespace g = demsph::geometry;
using g::ConvexPolyhedron;
using g::shapes::RandomGrainParams;

/// All the invariants of the header comment. `planes` are the input planes (face.source indexes into them);
/// empty for the generators whose planes are not exposed.
void expectClosedConvexManifold(const ConvexPolyhedron& poly, std::span<const g::Plane> planes,
                                const std::string& what) {
  SCOPED_TRACE(what);
  const auto& V = poly.vertices();
  const auto& E = poly.edges();
  const auto& F = poly.faces();
  const double tol = g::kMergeRelTol * poly.lengthScale();
  ASSERT_GT(poly.lengthScale(), 0.0);
  ASSERT_GE(F.size(), 4u);
  EXPECT_EQ(static_cast<long>(V.size()) - static_cast<long>(E.size()) + static_cast<long>(F.size()), 2);
  if (!planes.empty()) {
    EXPECT_LE(F.size(), planes.size());
  }

  // directed loop edges: each must occur exactly once, and its reverse exactly once
  std::map<std::pair<int, int>, int> directed;  // (from, to) -> face
  std::set<int> sources;
  std::vector<int> used(V.size(), 0);
  for (std::size_t f = 0; f < F.size(); ++f) {
    const g::Face& face = F[f];
    const std::size_t m = face.loop.size();
    ASSERT_GE(m, 3u) << "face " << f;
    EXPECT_EQ(face.owner, 0);
    EXPECT_LE(std::abs(face.plane.normal.norm() - 1.0), 1e-14) << "face " << f;
    if (!planes.empty()) {
      ASSERT_GE(face.source, 0);
      ASSERT_LT(face.source, static_cast<int>(planes.size()));
      EXPECT_TRUE(sources.insert(face.source).second) << "two faces on plane " << face.source;
      const g::Plane in = normalizedPlane(planes[face.source]);
      EXPECT_LE((face.plane.normal - in.normal).norm(), 1e-14);
      EXPECT_LE(std::abs(face.plane.offset - in.offset), 1e-14 * (1 + std::abs(in.offset)));
    }
    g::Vec3 area = g::Vec3::Zero();  // own vector area, not the library's faceVectorArea
    const g::Vec3 v0 = V[face.loop[0]];
    for (std::size_t i = 0; i < m; ++i) {
      const int a = face.loop[i], b = face.loop[(i + 1) % m], c = face.loop[(i + 2) % m];
      ASSERT_GE(a, 0);
      ASSERT_LT(a, static_cast<int>(V.size()));
      ++used[a];
      EXPECT_TRUE(directed.emplace(std::make_pair(a, b), static_cast<int>(f)).second)
          << "directed edge " << a << "->" << b << " twice";
      area += (V[a] - v0).cross(V[b] - v0);
      EXPECT_LE(std::abs(face.plane.signedDistance(V[a])), tol) << "face " << f << " not planar";
      // strictly convex turn at b, counter-clockwise about the outward normal
      EXPECT_GT((V[b] - V[a]).cross(V[c] - V[b]).dot(face.plane.normal), 0.0) << "face " << f << " at " << b;
    }
    area *= 0.5;
    EXPECT_GT(area.dot(face.plane.normal), 0.0) << "face " << f << " is clockwise";
    EXPECT_LE(area.cross(face.plane.normal).norm(), 1e-9 * area.norm()) << "face " << f;
    // the library's own vector area agrees with this one (rounding of O(m) cross products)
    EXPECT_LE((g::faceVectorArea(poly, face) - area).norm(), 1e-12 * area.norm());
  }
  for (const auto& [ab, f] : directed) EXPECT_EQ(directed.count({ab.second, ab.first}), 1u);
  EXPECT_EQ(directed.size(), 2 * E.size());
  for (std::size_t e = 0; e < E.size(); ++e) {
    const auto [a, b] = E[e].vertices;
    EXPECT_LT(a, b);
    const auto ab = directed.find({a, b}), ba = directed.find({b, a});
    ASSERT_TRUE(ab != directed.end() && ba != directed.end()) << "edge " << e << " is not on two faces";
    EXPECT_EQ(std::set<int>({ab->second, ba->second}), std::set<int>({E[e].faces[0], E[e].faces[1]}));
    EXPECT_NE(E[e].faces[0], E[e].faces[1]);
  }
  for (std::size_t v = 0; v < V.size(); ++v) {
    EXPECT_TRUE(std::isfinite(V[v].x()) && std::isfinite(V[v].y()) && std::isfinite(V[v].z()));
    EXPECT_GE(used[v], 3) << "vertex " << v << " on fewer than three faces";
    int on = 0;
    for (const g::Face& face : F) {
      const double sd = face.plane.signedDistance(V[v]);
      EXPECT_LE(sd, tol) << "vertex " << v << " outside a face plane";
      if (std::abs(sd) <= tol) ++on;
    }
    EXPECT_GE(on, 3) << "vertex " << v;
  }
}

TEST(Topology, RegularSolidsAndBoxesAreClosedConvexManifolds) {
  expectClosedConvexManifold(g::shapes::tetrahedron(1.0), {}, "tetrahedron");
  expectClosedConvexManifold(g::shapes::cube(1.0), {}, "cube");
  expectClosedConvexManifold(g::shapes::box({3.0, 0.2, 1.0}), {}, "box");
  expectClosedConvexManifold(g::shapes::octahedron(1.0), {}, "octahedron");
  expectClosedConvexManifold(g::shapes::icosahedron(1.0), {}, "icosahedron");
  expectClosedConvexManifold(g::shapes::dodecahedron(1.0), {}, "dodecahedron");
}

// Geodesic spheres: 20·4^level faces, every plane tangent to the sphere of radius r (offset r), so every
// vertex lies outside that sphere; the circumradius decreases towards r as the sphere is refined. Their
// vertices where 5 or 6 planes meet are a test of degenerate (more than 3 planes) vertices. Levels 0–2 here
// (level 3 takes ~10 s to build under the sanitizers; it is built in overlap_test); 0–4 in the slow variant.
DEMSPH_TEST_AND_SLOW(Topology, GeodesicSpheresAreClosedAndCircumscribeTheirSphere) {
  const double r = 0.8;
  double previousGap = 1e300;
  for (int level = 0; level <= (slowRun() ? 4 : 2); ++level) {
    const ConvexPolyhedron s = g::shapes::geodesicSphere(r, level);
    expectClosedConvexManifold(s, {}, "geodesic level " + std::to_string(level));
    EXPECT_EQ(s.faces().size(), 20u << (2 * level));
    for (const g::Face& f : s.faces()) EXPECT_LE(std::abs(f.plane.offset - r), 1e-14 * r);
    double rmax = 0;
    for (const g::Vec3& v : s.vertices()) {
      EXPECT_GE(v.norm(), r * (1 - 1e-14));
      rmax = std::max(rmax, v.norm());
    }
    EXPECT_LE(std::abs(s.boundingRadius() - rmax), 1e-12 * r);  // centred on the origin
    EXPECT_LT(rmax - r, previousGap);
    previousGap = rmax - r;
  }
}

// The grains of the suite: 1000 grains with 4 … 30 planes (27 plane counts × 37 seeds, + 1 more), and 12 with
// 50 planes, over four distance ratios.
std::vector<RandomGrainParams> grainSample() {
  std::vector<RandomGrainParams> out;
  const double ratios[] = {0.7, 0.4, 0.9, 0.55};
  for (int i = 0; i < 1000 * scale(); ++i)
    out.push_back({.planes = 4 + i % 27,
                   .seed = 1000u + 7u * static_cast<unsigned>(i),
                   .radius = 1.0,
                   .minRatio = ratios[i % 4]});
  for (int i = 0; i < 12 * scale(); ++i)
    out.push_back(
        {.planes = 50, .seed = 90000u + static_cast<unsigned>(i), .radius = 2.5, .minRatio = ratios[i % 4]});
  return out;
}

DEMSPH_TEST_AND_SLOW(Topology, EulerFormulaHoldsForThousandRandomGrains) {
  int withDroppedPlanes = 0, checked = 0;
  for (const RandomGrainParams& p : grainSample()) {
    const std::vector<g::Plane> planes = g::shapes::randomGrainPlanes(p);
    ASSERT_EQ(static_cast<int>(planes.size()), p.planes);
    const ConvexPolyhedron grain = g::shapes::randomGrain(p);
    expectClosedConvexManifold(
        grain, planes, "grain planes=" + std::to_string(p.planes) + " seed=" + std::to_string(p.seed));
    if (p.planes == 4) {
      EXPECT_EQ(grain.faces().size(), 4u);  // a bounded body needs at least four faces
    }
    if (grain.faces().size() < planes.size()) ++withDroppedPlanes;
    ++checked;
    if (::testing::Test::HasFailure()) break;  // one grain's report is enough
  }
  RecordProperty("grainsWithDroppedPlanes", withDroppedPlanes);
  RecordProperty("grainsChecked", checked);
  // representative sample: both grains that keep every plane and grains where some planes cut nothing
  EXPECT_GE(withDroppedPlanes, checked / 10);
  EXPECT_LE(withDroppedPlanes, checked * 9 / 10);
}

// With every plane at the same distance (minRatio = 1) each plane is tangent to a common sphere, whose
// tangent point lies inside every other half-space: no plane is redundant, so faces == planes.
TEST(Topology, GrainsOfTangentPlanesKeepEveryFace) {
  for (int i = 0; i < 100; ++i) {
    const RandomGrainParams p{
        .planes = 4 + i % 40, .seed = 5000u + static_cast<unsigned>(i), .radius = 1.0, .minRatio = 1.0};
    const ConvexPolyhedron grain = g::shapes::randomGrain(p);
    EXPECT_EQ(static_cast<int>(grain.faces().size()), p.planes) << "seed " << p.seed;
  }
}

// The clipped vertex set equals the brute-force one (all plane triples solved by Cramer's rule, kept if
// inside every half-space), vertex for vertex within kMergeRelTol·L, and the faces sit on the same planes.
DEMSPH_TEST_AND_SLOW(Topology, RandomGrainVerticesMatchBruteForceEnumeration) {
  const std::vector<RandomGrainParams> sample = grainSample();
  for (std::size_t i = 0; i < sample.size(); i += 3) {
    const RandomGrainParams& p = sample[i];
    const std::vector<g::Plane> planes = g::shapes::randomGrainPlanes(p);
    const ConvexPolyhedron grain = g::shapes::randomGrain(p);
    const OraclePolyhedron oracle = bruteForcePolyhedron(planes);
    const double tol = g::kMergeRelTol * grain.lengthScale();
    ASSERT_EQ(grain.vertices().size(), oracle.vertices.size()) << "seed " << p.seed;
    for (const g::Vec3& v : grain.vertices()) EXPECT_LE(nearestDistance(oracle.vertices, v), tol);
    for (const g::Vec3& v : oracle.vertices) EXPECT_LE(nearestDistance(grain.vertices(), v), tol);
    std::set<int> lib, ref;
    for (const g::Face& f : grain.faces()) lib.insert(f.source);
    for (const OracleFace& f : oracle.faces) ref.insert(f.plane);
    EXPECT_EQ(lib, ref) << "seed " << p.seed;
    if (::testing::Test::HasFailure()) break;
  }
}

bool bitIdentical(const g::Vec3& a, const g::Vec3& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

// Reproducibility (the seed fully determines the grain): the same parameters twice give bit-identical planes
// and vertices; different seeds give different planes.
TEST(RandomGrain, SameSeedGivesBitIdenticalPlanesAndVertices) {
  for (const RandomGrainParams& p :
       {RandomGrainParams{}, RandomGrainParams{.planes = 30, .seed = 77},
        RandomGrainParams{.planes = 50, .seed = 123456789, .radius = 1e-5, .minRatio = 0.3}}) {
    const auto a = g::shapes::randomGrainPlanes(p), b = g::shapes::randomGrainPlanes(p);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(bitIdentical(a[i].normal, b[i].normal));
      EXPECT_EQ(std::memcmp(&a[i].offset, &b[i].offset, sizeof(double)), 0);
    }
    const ConvexPolyhedron ga = g::shapes::randomGrain(p), gb = g::shapes::randomGrain(p);
    ASSERT_EQ(ga.vertices().size(), gb.vertices().size());
    for (std::size_t i = 0; i < ga.vertices().size(); ++i)
      EXPECT_TRUE(bitIdentical(ga.vertices()[i], gb.vertices()[i]));
    ASSERT_EQ(ga.faces().size(), gb.faces().size());
    for (std::size_t f = 0; f < ga.faces().size(); ++f) EXPECT_EQ(ga.faces()[f].loop, gb.faces()[f].loop);
  }
}

TEST(RandomGrain, DifferentSeedsGiveDifferentGrains) {
  std::set<std::array<double, 4>> firstPlanes;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const auto planes = g::shapes::randomGrainPlanes({.planes = 18, .seed = seed});
    const auto next = g::shapes::randomGrainPlanes({.planes = 18, .seed = seed + 1});
    int differing = 0;
    for (std::size_t i = 0; i < planes.size(); ++i)
      if (!bitIdentical(planes[i].normal, next[i].normal) || planes[i].offset != next[i].offset) ++differing;
    EXPECT_EQ(differing, 18) << "seeds " << seed << " and " << seed + 1 << " share planes";
    firstPlanes.insert({planes[0].normal.x(), planes[0].normal.y(), planes[0].normal.z(), planes[0].offset});
  }
  EXPECT_EQ(firstPlanes.size(), 200u);
}

// The documented distribution of the planes (shapes.hpp): unit normals; the first four those of a regular
// tetrahedron (pairwise n_i·n_j = −1/3), the others and the tetrahedron's orientation uniform on the sphere;
// offsets uniform in [minRatio·radius, radius]. Over 2000 grains × 18 planes (N = 36 000):
//   mean normal component within 4σ = 4/sqrt(3N) of 0, mean n_z² within 4·sqrt(4/45/N) of 1/3;
//   mean offset within 4σ = 4·(1 − minRatio)·radius/sqrt(12 N) of (1 + minRatio)·radius/2;
//   the first normals alone (N = 2000) are uniform by the same statistics.
TEST(RandomGrain, PlanesFollowTheDocumentedDistribution) {
  const double radius = 2.0, minRatio = 0.6;
  const int grains = 2000, perGrain = 18;
  g::Vec3 sumAll = g::Vec3::Zero(), sumFirst = g::Vec3::Zero();
  double z2All = 0, z2First = 0, offsets = 0;
  for (int i = 0; i < grains; ++i) {
    const auto planes = g::shapes::randomGrainPlanes({.planes = perGrain,
                                                      .seed = 31337u + static_cast<unsigned>(i),
                                                      .radius = radius,
                                                      .minRatio = minRatio});
    ASSERT_EQ(static_cast<int>(planes.size()), perGrain);
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        EXPECT_LE(std::abs(planes[a].normal.dot(planes[b].normal) + 1.0 / 3.0), 1e-14);
    for (const g::Plane& p : planes) {
      EXPECT_LE(std::abs(p.normal.norm() - 1.0), 1e-15);
      EXPECT_GE(p.offset, minRatio * radius);
      EXPECT_LE(p.offset, radius);
      sumAll += p.normal;
      z2All += p.normal.z() * p.normal.z();
      offsets += p.offset;
    }
    sumFirst += planes[0].normal;
    z2First += planes[0].normal.z() * planes[0].normal.z();
  }
  const double n = grains * perGrain;
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(std::abs(sumAll[k] / n), 4.0 / std::sqrt(3.0 * n));
    EXPECT_LE(std::abs(sumFirst[k] / grains), 4.0 / std::sqrt(3.0 * grains));
  }
  EXPECT_LE(std::abs(z2All / n - 1.0 / 3.0), 4.0 * std::sqrt(4.0 / 45.0 / n));
  EXPECT_LE(std::abs(z2First / grains - 1.0 / 3.0), 4.0 * std::sqrt(4.0 / 45.0 / grains));
  EXPECT_LE(std::abs(offsets / n - 0.5 * (1 + minRatio) * radius),
            4.0 * (1 - minRatio) * radius / std::sqrt(12.0 * n));
}

}  // namespace
}  // namespace demsph::verification
