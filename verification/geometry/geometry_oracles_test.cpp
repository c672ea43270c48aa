// The oracles of geometry_oracles.hpp checked against closed forms, so that the library tests that lean on
// them compare with something known to be right.
#include "geometry/geometry_oracles.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace demsph::verification {
namespace {

namespace cf = closed_form;

// Radon's 7-point rule is of degree 5: on the triangle (0,0), (1,0), (0,1) it reproduces
// ∫ x^p y^q dA = p! q! / (p + q + 2)! for p + q <= 5 up to rounding (terms O(1), 7 points: 1e-15).
TEST(OracleSelfCheck, RadonRuleIntegratesQuinticsExactly) {
  const TriangleRule rule = radon7();
  auto fact = [](int n) { return std::tgamma(n + 1.0); };
  for (int p = 0; p <= 5; ++p)
    for (int q = 0; p + q <= 5; ++q) {
      double sum = 0.0;
      for (int k = 0; k < 7; ++k) {
        const double x = rule.point[k][1], y = rule.point[k][2];  // (x, y) = λ1 (1,0) + λ2 (0,1)
        sum += 0.5 * rule.weight[k] * std::pow(x, p) * std::pow(y, q);
      }
      const double exact = fact(p) * fact(q) / fact(p + q + 2);
      EXPECT_LE(std::abs(sum - exact), 1e-15) << "p=" << p << " q=" << q;
    }
}

// Brute-force vertices + divergence-theorem moments reproduce the textbook values of the regular solids
// (written from the dual solids' vertex directions) to 1e-12 relative: O(10^3) rounded operations on O(1)
// data.
TEST(OracleSelfCheck, BruteForceDivergenceMomentsReproduceRegularSolids) {
  const double rho = 3.0;
  for (const cf::Solid& s : {cf::tetrahedron(1.3), cf::cube(0.7), cf::octahedron(2.0), cf::icosahedron(2.0),
                             cf::dodecahedron(0.9)}) {
    const OraclePolyhedron p = bruteForcePolyhedron(s.planes);
    ASSERT_EQ(static_cast<int>(p.vertices.size()), s.vertices);
    ASSERT_EQ(static_cast<int>(p.faces.size()), s.faces);
    for (const OracleFace& f : p.faces) EXPECT_EQ(static_cast<int>(f.loop.size()), s.faceSides);
    for (const Vec3& v : p.vertices) EXPECT_LE(std::abs(v.norm() - s.circumradius), 1e-12 * s.circumradius);
    const OracleMoments m = divergenceMoments(p);
    EXPECT_LE(std::abs(m.volume / s.volume - 1.0), 1e-12);
    EXPECT_LE(std::abs(m.area / s.area - 1.0), 1e-12);
    EXPECT_LE(m.centroid.norm(), 1e-12 * s.circumradius);
    const Mat3 I = m.inertia(rho);
    const double I0 = s.inertia(rho);
    EXPECT_LE((I - I0 * Mat3::Identity()).norm(), 1e-12 * I0);
  }
}

// The same for an off-centre box (centroid and the full tensor, not only isotropic ones).
TEST(OracleSelfCheck, DivergenceMomentsReproduceShiftedBox) {
  const cf::Box box{Vec3(0.3, 1.1, 2.0)};
  const Vec3 shift(5.0, -2.0, 0.7);
  const std::vector<Plane> planes = movedPlanes(box.planes(), Mat3::Identity(), shift);
  const OracleMoments m = divergenceMoments(bruteForcePolyhedron(planes));
  EXPECT_LE(std::abs(m.volume / box.volume() - 1.0), 1e-12);
  EXPECT_LE(std::abs(m.area / box.area() - 1.0), 1e-12);
  EXPECT_LE((m.centroid - shift).norm(), 1e-12 * shift.norm());
  EXPECT_LE((m.inertia(2.0) - box.inertia(2.0)).norm(), 1e-12 * box.inertia(2.0).norm());
}

// Monte Carlo with N = 200 000 samples brackets the box's exact volume, centroid and inertia (about a
// point off the centroid) within 4 standard errors (two-sided probability 6e-5 each, 10 checks).
TEST(OracleSelfCheck, MonteCarloBracketsBoxMoments) {
  const cf::Box box{Vec3(1.0, 0.5, 0.8)};
  const Vec3 about(0.1, -0.2, 0.3);
  const Vec3 lo(-0.7, -0.3, -0.5), hi(0.6, 0.4, 0.45);  // larger than the box
  const McMoments mc = monteCarloMoments(box.planes(), lo, hi, 200000, 42, about);
  EXPECT_LE(zScore(box.volume(), mc.volume), 4.0);
  for (int i = 0; i < 3; ++i) EXPECT_LE(zScore(0.0, mc.centroid[i]), 4.0);
  // parallel-axis theorem about `about`: I_p = I_c + V (|r|² 1 − r rᵀ), r = c − p
  const Vec3 r = -about;
  const Mat3 Ip = box.inertia(1.0) + box.volume() * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  const std::array<double, 6> ref = {Ip(0, 0), Ip(1, 1), Ip(2, 2), Ip(0, 1), Ip(1, 2), Ip(2, 0)};
  for (int k = 0; k < 6; ++k) EXPECT_LE(zScore(ref[k], mc.inertia[k]), 4.0) << k;
  // the reported standard error is the binomial one, Vbox·sqrt(p(1−p)/N) with p = V/Vbox = 0.4627
  // (σ/V = 2.41e-3); with p estimated from the sample it agrees to well within 2 %
  const double pTrue = box.volume() / (hi - lo).prod();
  const double sigmaTrue = (hi - lo).prod() * std::sqrt(pTrue * (1 - pTrue) / 200000.0);
  EXPECT_LE(std::abs(mc.volume.sigma / sigmaTrue - 1.0), 0.02);
}

// Cutting the unit cube by x + y <= 0 leaves the prism over the triangle (−½,−½), (½,−½), (−½,½): volume ½,
// centroid (−1/6, −1/6, 0), area 2·½ + 1 + 1 + √2 (exact geometry; tolerance 1e-14 for rounding).
TEST(OracleSelfCheck, CutByPlaneHalvesCube) {
  const OraclePolyhedron cube = bruteForcePolyhedron(cf::cube(1.0).planes);
  const OraclePolyhedron half = cutByPlane(cube, Plane{Vec3(1, 1, 0), 0.0});
  EXPECT_EQ(half.faces.size(), 5u);
  const OracleMoments m = divergenceMoments(half);
  EXPECT_LE(std::abs(m.volume - 0.5), 1e-14);
  EXPECT_LE((m.centroid - Vec3(-1.0 / 6, -1.0 / 6, 0)).norm(), 1e-14);
  EXPECT_LE(std::abs(m.area - (2 * 0.5 + 1 + 1 + std::sqrt(2.0))), 1e-14);
}

// Brute-force closest point on the unit cube: face, edge, vertex and inside, all by hand (exact to 1e-15).
TEST(OracleSelfCheck, ClosestPointOnCubeByHand) {
  const OraclePolyhedron cube = bruteForcePolyhedron(cf::cube(1.0).planes);
  struct Case {
    Vec3 x, point;
    double signedDistance;
    int active;
  };
  const Case cases[] = {{{2, 0.1, 0.2}, {0.5, 0.1, 0.2}, 1.5, 1},
                        {{2, 2, 0.1}, {0.5, 0.5, 0.1}, 1.5 * std::sqrt(2.0), 2},
                        {{2, -2, 2}, {0.5, -0.5, 0.5}, 1.5 * std::sqrt(3.0), 3},
                        {{0.4, 0, 0.1}, {0.5, 0, 0.1}, -0.1, 1}};
  for (const Case& c : cases) {
    const OracleClosest r = closestPointBruteForce(cube, c.x);
    EXPECT_LE((r.point - c.point).norm(), 1e-15);
    EXPECT_LE(std::abs(r.signedDistance - c.signedDistance), 1e-15);
    EXPECT_EQ(r.activePlanes, c.active);
    EXPECT_FALSE(r.ambiguous);
  }
}

// The random stream is reproducible and its directions are uniform: the mean of 100 000 unit vectors is
// within 4σ = 4/sqrt(3N) of zero per component and the mean of x² is 1/3 within 4σ (σ = sqrt(4/45/N)).
TEST(OracleSelfCheck, RngIsReproducibleAndIsotropic) {
  Rng a(7), b(7);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.uniform(), b.uniform());
  Rng r(2024);
  const int n = 100000;
  Vec3 mean = Vec3::Zero();
  double x2 = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 u = r.unitVector();
    mean += u;
    x2 += u.x() * u.x();
  }
  mean /= n;
  x2 /= n;
  for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(mean[i]), 4.0 / std::sqrt(3.0 * n));
  EXPECT_LE(std::abs(x2 - 1.0 / 3.0), 4.0 * std::sqrt(4.0 / 45.0 / n));
}

}  // namespace
}  // namespace demsph::verification
