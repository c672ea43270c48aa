// Closest surface point of a convex polyhedron (the SPH–polyhedron contact search of Nassauer, Liedke & Kuna
// 2016, §4.2, Eqs. 20–33; conventions in geometry/closest_point.hpp), against
//   * a brute-force oracle (projection onto every face polygon and every edge segment, minimum over all; the
//     feature classified by how many face planes the nearest point lies on) for 5000 seeded points around 20
//     random grains in random poses;
//   * constructions with a known answer: points on faces / edges / vertices, and points pushed off a face,
//     an edge or a vertex inside its normal cone (whose nearest point is that feature by convexity);
//   * the unit cube by hand.
// Tolerance 1e-12 × the grain's length scale L for points and distances: both sides compute the same foot
// points and segment projections from vertices that agree to ~1e-15 L (see mass_properties_test), with
// O(10) rounded operations each.
#include "geometry/closest_point.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "geometry/convex_polyhedron.hpp"
#include "geometry/geometry_oracles.hpp"
#include "geometry/shapes.hpp"

namespace demsph::verification {
namespace {

namespace g = demsph::geometry;
using g::ConvexPolyhedron;
using g::Feature;
using g::SurfacePoint;
using g::Vec3;

constexpr double kRel = 1e-12;  // see the header comment

struct PosedGrain {
  ConvexPolyhedron body;
  OraclePolyhedron oracle;
};

std::vector<PosedGrain> grains(int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<PosedGrain> out;
  for (int i = 0; i < count; ++i) {
    const g::shapes::RandomGrainParams p{.planes = rng.uniformInt(6, 26),
                                         .seed = 3000u + static_cast<unsigned>(i),
                                         .radius = i % 3 == 0 ? 1.5e-6 : 1.0,
                                         .minRatio = rng.uniform(0.5, 0.9)};
    g::Pose pose;
    pose.orientation = rng.rotation();
    pose.position = rng.inBox(Vec3::Constant(-2 * p.radius), Vec3::Constant(2 * p.radius));
    PosedGrain pg{g::shapes::randomGrain(p).transformed(pose), {}};
    pg.oracle = bruteForcePolyhedron(
        movedPlanes(g::shapes::randomGrainPlanes(p), pose.orientation.toRotationMatrix(), pose.position));
    out.push_back(std::move(pg));
  }
  return out;
}

Feature featureOf(int activePlanes) {
  return activePlanes == 1 ? Feature::Face : activePlanes == 2 ? Feature::Edge : Feature::Vertex;
}

/// The reported index names a feature that holds the reported point (within `tol`).
void expectIndexHoldsPoint(const ConvexPolyhedron& poly, const SurfacePoint& sp, double tol) {
  switch (sp.feature) {
    case Feature::Face: {
      ASSERT_GE(sp.index, 0);
      ASSERT_LT(sp.index, static_cast<int>(poly.faces().size()));
      EXPECT_LE(std::abs(poly.faces()[sp.index].plane.signedDistance(sp.point)), tol);
      break;
    }
    case Feature::Edge: {
      ASSERT_GE(sp.index, 0);
      ASSERT_LT(sp.index, static_cast<int>(poly.edges().size()));
      const auto [a, b] = poly.edges()[sp.index].vertices;
      const Vec3& pa = poly.vertices()[a];
      const Vec3& pb = poly.vertices()[b];
      EXPECT_LE((closestOnSegment(pa, pb, sp.point) - sp.point).norm(), tol);
      break;
    }
    case Feature::Vertex: {
      ASSERT_GE(sp.index, 0);
      ASSERT_LT(sp.index, static_cast<int>(poly.vertices().size()));
      EXPECT_LE((poly.vertices()[sp.index] - sp.point).norm(), tol);
      break;
    }
  }
}

// Points outside: the exact nearest point (distance and point within 1e-12 L of the oracle's), signed
// distance = +distance, and the feature the oracle finds (face interior / edge / vertex) except where the
// oracle itself calls the point ambiguous (its nearest point within 1e-6 L of another plane: expected for
// ~1e-5 of the points; at most 1 % allowed). Representative: each kind of feature is the answer for >= 5 %
// of the points, and >= 30 % of the candidate points are outside.
TEST(ClosestPoint, OutsidePointsMatchBruteForce) {
  Rng rng(17);
  int outside = 0, candidates = 0, ambiguous = 0;
  int kinds[3] = {0, 0, 0};
  for (const PosedGrain& pg : grains(20, 5)) {
    const double L = pg.body.lengthScale();
    const double R = pg.body.boundingRadius();
    for (int k = 0; k < 250; ++k) {
      const Vec3 x = pg.body.centroid() + rng.uniform(0.3, 2.5) * R * rng.unitVector();
      ++candidates;
      const OracleClosest o = closestPointBruteForce(pg.oracle, x);
      if (o.inside) continue;
      ++outside;
      const SurfacePoint sp = g::closestPoint(pg.body, x);
      EXPECT_LE(std::abs(sp.distance - o.distance), kRel * L);
      EXPECT_EQ(sp.signedDistance, sp.distance);
      EXPECT_LE((sp.point - o.point).norm(), kRel * L);
      EXPECT_LE(std::abs((x - sp.point).norm() - sp.distance), kRel * L);
      expectIndexHoldsPoint(pg.body, sp, kRel * L);
      if (o.ambiguous) {
        ++ambiguous;
        continue;
      }
      EXPECT_EQ(sp.feature, featureOf(o.activePlanes))
          << g::featureName(sp.feature) << " vs " << o.activePlanes;
      ++kinds[static_cast<int>(featureOf(o.activePlanes))];
      if (HasFailure()) return;
    }
  }
  EXPECT_GE(outside, candidates * 3 / 10);
  EXPECT_LE(ambiguous, outside / 100);
  for (int k = 0; k < 3; ++k) EXPECT_GE(kinds[k], outside / 20) << "feature kind " << k;
  RecordProperty("outside", outside);
  RecordProperty("faces", kinds[0]);
  RecordProperty("edges", kinds[1]);
  RecordProperty("vertices", kinds[2]);
}

// Points inside (uniform in the grain's bounding box, kept when the oracle puts them inside): feature Face,
// signedDistance = −distance = −min over planes of (d − n·x), the point is the foot on that nearest plane,
// and the reported face lies on a nearest plane (its distance equal to the minimum within 1e-12 L).
TEST(ClosestPoint, InsidePointsReportNearestFacePlane) {
  Rng rng(23);
  int inside = 0, tried = 0;
  for (const PosedGrain& pg : grains(20, 6)) {
    const double L = pg.body.lengthScale();
    const auto [lo, hi] = boundingBox(pg.oracle.vertices);
    for (int k = 0; k < 200; ++k) {
      const Vec3 x = rng.inBox(lo, hi);
      ++tried;
      const OracleClosest o = closestPointBruteForce(pg.oracle, x);
      if (!o.inside || o.distance <= 1e-9 * L) continue;  // (points on the surface: next test)
      ++inside;
      const SurfacePoint sp = g::closestPoint(pg.body, x);
      EXPECT_EQ(sp.feature, Feature::Face);
      EXPECT_LE(std::abs(sp.signedDistance - o.signedDistance), kRel * L);
      EXPECT_EQ(sp.signedDistance, -sp.distance);
      EXPECT_LE((sp.point - o.point).norm(), kRel * L);
      ASSERT_GE(sp.index, 0);
      ASSERT_LT(sp.index, static_cast<int>(pg.body.faces().size()));
      EXPECT_LE(std::abs(pg.body.faces()[sp.index].plane.signedDistance(x) - o.signedDistance), kRel * L);
      if (HasFailure()) return;
    }
  }
  EXPECT_GE(inside, tried / 5);  // representative: grains fill 20–60 % of their boxes
  RecordProperty("inside", inside);
}

// Points exactly on the surface (built from the oracle's vertices: a convex combination of a face's
// vertices with every weight >= 0.1/m, a point of an edge at t in [0.1, 0.9], a vertex): the point is its own
// closest point, distance 0 (within 1e-12 L), and the feature follows the number of planes it lies on
// (closest_point.hpp): face interior → Face, edge → Edge, vertex → Vertex.
TEST(ClosestPoint, SurfacePointsAreTheirOwnClosestPoint) {
  Rng rng(29);
  int counts[3] = {0, 0, 0};
  for (const PosedGrain& pg : grains(20, 7)) {
    const double L = pg.body.lengthScale();
    auto check = [&](const Vec3& x, Feature expected) {
      const SurfacePoint sp = g::closestPoint(pg.body, x);
      EXPECT_LE(sp.distance, kRel * L);
      EXPECT_LE(std::abs(sp.signedDistance), kRel * L);
      EXPECT_LE((sp.point - x).norm(), kRel * L);
      EXPECT_EQ(sp.feature, expected) << g::featureName(sp.feature);
      expectIndexHoldsPoint(pg.body, sp, g::kClipRelTol * L);
      ++counts[static_cast<int>(expected)];
    };
    for (const OracleFace& f : pg.oracle.faces) {
      const std::size_t m = f.loop.size();
      std::vector<double> w(m);
      double sum = 0;
      for (double& wi : w) sum += (wi = rng.uniform(0.1, 1.0));
      Vec3 x = Vec3::Zero();
      for (std::size_t i = 0; i < m; ++i) x += (w[i] / sum) * f.loop[i];
      check(x, Feature::Face);
      for (std::size_t i = 0; i < m; ++i) {
        const double t = rng.uniform(0.1, 0.9);
        check((1 - t) * f.loop[i] + t * f.loop[(i + 1) % m], Feature::Edge);
      }
    }
    for (const Vec3& v : pg.oracle.vertices) check(v, Feature::Vertex);
    if (HasFailure()) return;
  }
  RecordProperty("faces", counts[0]);
  RecordProperty("edges", counts[1]);
  RecordProperty("vertices", counts[2]);
}

// Points pushed off the surface inside a feature's normal cone, at heights t from 1e-8 L to 2 L: off a face
// interior point q along the face normal; off an edge point along a positive combination of its two faces'
// normals; off a vertex along a positive combination (weights in [0.1, 1]) of the normals of all its faces.
// For a convex body the nearest point is then q (or the vertex) at distance t, on that feature.
TEST(ClosestPoint, FeatureIsFoundInsideItsNormalCone) {
  Rng rng(31);
  for (const PosedGrain& pg : grains(12, 8)) {
    const ConvexPolyhedron& P = pg.body;
    const double L = P.lengthScale();
    auto height = [&] { return L * std::pow(10.0, rng.uniform(-8.0, 0.3)); };
    auto check = [&](const Vec3& q, const Vec3& dir, Feature expected) {
      const double t = height();
      const Vec3 x = q + t * dir.normalized();
      const SurfacePoint sp = g::closestPoint(P, x);
      const double tol = kRel * (L + t);
      EXPECT_EQ(sp.feature, expected) << g::featureName(sp.feature) << " t/L = " << t / L;
      EXPECT_LE((sp.point - q).norm(), tol);
      EXPECT_LE(std::abs(sp.distance - t), tol);
      EXPECT_LE(std::abs(sp.signedDistance - t), tol);
      expectIndexHoldsPoint(P, sp, tol);
    };
    for (const g::Face& f : P.faces()) {
      Vec3 q = Vec3::Zero();
      double sum = 0;
      for (int v : f.loop) {
        const double w = rng.uniform(0.1, 1.0);
        q += w * P.vertices()[v];
        sum += w;
      }
      check(q / sum, f.plane.normal, Feature::Face);
    }
    for (const g::Edge& e : P.edges()) {
      const double s = rng.uniform(0.1, 0.9);
      const Vec3 q = (1 - s) * P.vertices()[e.vertices[0]] + s * P.vertices()[e.vertices[1]];
      const Vec3 dir = rng.uniform(0.1, 1.0) * P.faces()[e.faces[0]].plane.normal +
                       rng.uniform(0.1, 1.0) * P.faces()[e.faces[1]].plane.normal;
      check(q, dir, Feature::Edge);
    }
    for (std::size_t v = 0; v < P.vertices().size(); ++v) {
      Vec3 dir = Vec3::Zero();
      for (const g::Face& f : P.faces())
        for (int w : f.loop)
          if (w == static_cast<int>(v)) dir += rng.uniform(0.1, 1.0) * f.plane.normal;
      check(P.vertices()[v], dir, Feature::Vertex);
    }
    if (HasFailure()) return;
  }
}

// The unit cube by hand (exact: 1e-15): outside a face, an edge, a vertex; inside near a face and at the
// centre (signed distance −½ to every face); on a face, an edge and a vertex (distance 0).
TEST(ClosestPoint, UnitCubeByHand) {
  const ConvexPolyhedron cube = g::shapes::cube(1.0);
  struct Case {
    Vec3 x, point;
    double signedDistance;
    Feature feature;
  };
  const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0);
  const Case cases[] = {
      {{2, 0.1, 0.2}, {0.5, 0.1, 0.2}, 1.5, Feature::Face},
      {{2, 2, 0.1}, {0.5, 0.5, 0.1}, 1.5 * r2, Feature::Edge},
      {{-2, 2, -2}, {-0.5, 0.5, -0.5}, 1.5 * r3, Feature::Vertex},
      {{0.1, -0.45, 0.2}, {0.1, -0.5, 0.2}, -0.05, Feature::Face},
      {{0.5, 0.1, -0.3}, {0.5, 0.1, -0.3}, 0.0, Feature::Face},
      {{0.5, -0.5, 0.3}, {0.5, -0.5, 0.3}, 0.0, Feature::Edge},
      {{0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, 0.0, Feature::Vertex},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::to_string(c.x.x()) + " " + std::to_string(c.x.y()) + " " + std::to_string(c.x.z()));
    const SurfacePoint sp = g::closestPoint(cube, c.x);
    EXPECT_LE((sp.point - c.point).norm(), 1e-15);
    EXPECT_LE(std::abs(sp.signedDistance - c.signedDistance), 1e-15);
    EXPECT_LE(std::abs(sp.distance - std::abs(c.signedDistance)), 1e-15);
    EXPECT_EQ(sp.feature, c.feature);
    expectIndexHoldsPoint(cube, sp, 1e-15);
  }
  const SurfacePoint centre = g::closestPoint(cube, Vec3::Zero());
  EXPECT_LE(std::abs(centre.signedDistance + 0.5), 1e-15);
  EXPECT_EQ(centre.feature, Feature::Face);
  EXPECT_LE(std::abs(centre.point.cwiseAbs().maxCoeff() - 0.5), 1e-15);
}

// featureName gives three distinct non-empty names (used in reports and error messages).
TEST(ClosestPoint, FeatureNamesAreDistinct) {
  std::set<std::string> names;
  for (Feature f : {Feature::Face, Feature::Edge, Feature::Vertex}) {
    ASSERT_NE(g::featureName(f), nullptr);
    EXPECT_GT(std::strlen(g::featureName(f)), 0u);
    names.insert(g::featureName(f));
  }
  EXPECT_EQ(names.size(), 3u);
}

}  // namespace
}  // namespace demsph::verification
